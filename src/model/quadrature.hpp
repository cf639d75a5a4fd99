#pragma once
/// Spherical quadrature for the contact-plane directions (spec section 1): octahedrally
/// symmetric rules of Bazant & Oh (1986) on the hemisphere, weights summing to 1, so that
/// sum_a w_a f(n_a) approximates the mean of an even function f over the unit sphere.
#include "core/math.hpp"

#include <string>
#include <vector>

namespace pendular::model {
using namespace pendular::core;

/// A hemisphere rule: directions n_a (unit vectors) and weights w_a (sum 1).
struct SphereRule {
    std::string name;            ///< e.g. "bazant-oh-2x37"
    int degree = 0;              ///< polynomial degree integrated exactly (even integrands)
    std::vector<Vec3> normals;   ///< unit directions, one per antipodal pair
    std::vector<double> weights; ///< weights, sum 1
};

/// The Bazant-Oh rule with `points` hemisphere directions: 21 (degree 9, published digits),
/// 33 (degree 11, published digits) or 37 (degree 11, our derivation: see
/// scripts/derive_quadrature.py and docs/model.md). Throws InputError for other counts.
SphereRule bazant_oh(int points);

/// Exact mean over the unit sphere of x^(2a) y^(2b) z^(2c):
/// (2a-1)!! (2b-1)!! (2c-1)!! / (2(a+b+c)+1)!!.
double sphere_mean_even_monomial(int a, int b, int c);

/// Quadrature value sum_a w_a x^(2a) y^(2b) z^(2c) of the rule.
double rule_even_monomial(const SphereRule& rule, int a, int b, int c);

} // namespace pendular::model
