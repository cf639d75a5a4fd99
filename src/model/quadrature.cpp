#include "model/quadrature.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace pendular::model {
using namespace pendular::core;

namespace {

/// Adds the hemisphere orbit of v under the octahedral group (all coordinate permutations
/// and sign changes, one direction per antipodal pair) with weight w.
void add_orbit(SphereRule& rule, const Vec3& v, double w) {
    std::array<int, 3> perm{0, 1, 2};
    std::vector<Vec3> found;
    do {
        for (int s = 0; s < 8; ++s) {
            Vec3 p(v[perm[0]] * ((s & 1) ? -1.0 : 1.0), v[perm[1]] * ((s & 2) ? -1.0 : 1.0),
                   v[perm[2]] * ((s & 4) ? -1.0 : 1.0));
            auto same = [&](const Vec3& q) {
                return (q - p).norm() < 1e-12 || (q + p).norm() < 1e-12;
            };
            if (std::none_of(found.begin(), found.end(), same)) found.push_back(p);
        }
    } while (std::next_permutation(perm.begin(), perm.end()));
    for (const Vec3& p : found) {
        rule.normals.push_back(p);
        rule.weights.push_back(w);
    }
}

double double_factorial(int n) {
    double r = 1.0;
    for (int k = n; k > 1; k -= 2) r *= k;
    return r;
}

} // namespace

SphereRule bazant_oh(int points) {
    const double r2 = std::sqrt(0.5);
    const double r3 = std::sqrt(1.0 / 3.0);
    auto llm = [](double l) { return Vec3(l, l, std::sqrt(1.0 - 2.0 * l * l)); };
    auto pq0 = [](double p) { return Vec3(p, std::sqrt(1.0 - p * p), 0.0); };
    SphereRule rule;
    if (points == 21) {
        // Bazant & Oh (1986) table 1, 2x21 points, degree 9: the printed half-sphere weights
        // 0.0265214244093, 0.0199301476312, 0.0250712367487 (doubled here) and direction
        // 0.387907304067; these solve the four octahedral moment equations of degree <= 8.
        rule.name = "bazant-oh-2x21";
        rule.degree = 9;
        add_orbit(rule, Vec3(1, 0, 0), 0.05304284881863745);
        add_orbit(rule, Vec3(r2, r2, 0), 0.03986029526239832);
        add_orbit(rule, llm(0.38790730406680757), 0.0501424734974748);
    } else if (points == 33) {
        // Bazant & Oh (1986), 2x33 points, degree 11: printed weights 0.00985353993433,
        // 0.0162969685886, 0.0134788844008, 0.0175759129880 (full sphere, doubled here for
        // the hemisphere), directions p = 0.357537045978, l = 0.437263676092; the weights and
        // l are re-solved to double precision at the printed p.
        rule.name = "bazant-oh-2x33";
        rule.degree = 11;
        add_orbit(rule, Vec3(1, 0, 0), 0.01970707986861091);
        add_orbit(rule, Vec3(r2, r2, 0), 0.03259393717712874);
        add_orbit(rule, pq0(0.357537045978), 0.026957768801621377);
        add_orbit(rule, llm(0.4372636760921132), 0.035151825975994824);
    } else if (points == 37) {
        // 2x37 points with the orbit structure of Bazant & Oh's rule (axes, face and body
        // diagonals, (p,q,0), (l,l,m)). The degree-13 solution of this structure has a
        // negative weight, and the printed digits are exact only to degree ~11; we solve the
        // degree-11 equations and choose the member with the largest smallest weight (ours,
        // scripts/derive_quadrature.py). Degree-12 error 2.4e-4 (tested).
        rule.name = "bazant-oh-2x37";
        rule.degree = 11;
        add_orbit(rule, Vec3(1, 0, 0), 0.03952146779036002);
        add_orbit(rule, Vec3(r2, r2, 0), 0.023478067400331315);
        add_orbit(rule, Vec3(r3, r3, r3), 0.02347806740032802);
        add_orbit(rule, pq0(0.45785570430495814), 0.023478067400326406);
        add_orbit(rule, llm(0.3936214517845023), 0.030409842818475266);
    } else {
        throw InputError("model.quadrature_points",
                         "must be 21, 33 or 37 (Bazant-Oh rules), got " + std::to_string(points));
    }
    return rule;
}

double sphere_mean_even_monomial(int a, int b, int c) {
    return double_factorial(2 * a - 1) * double_factorial(2 * b - 1) * double_factorial(2 * c - 1) /
           double_factorial(2 * (a + b + c) + 1);
}

double rule_even_monomial(const SphereRule& rule, int a, int b, int c) {
    double s = 0.0;
    for (std::size_t i = 0; i < rule.normals.size(); ++i) {
        const Vec3& n = rule.normals[i];
        s += rule.weights[i] * std::pow(n.x(), 2 * a) * std::pow(n.y(), 2 * b) *
             std::pow(n.z(), 2 * c);
    }
    return s;
}

} // namespace pendular::model
