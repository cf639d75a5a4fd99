// The particle-impact benchmarks of Chung and Ooi, "Benchmark tests for verifying discrete
// element modelling codes at particle impact level", Granular Matter 13, 643-656 (2011), with
// their materials, against analytic results computed here:
// - Hertz's elastic normal impact (Johnson, Contact Mechanics, 1985, section 11.4): with the
//   reduced mass m*, radius R* and modulus E*, the largest overlap
//   delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) (the kinetic energy m* v^2 / 2 equals the
//   stored 8/15 E* sqrt(R*) delta^(5/2)), the contact duration t_c = 2.9432 delta_max / v
//   (4/5 B(2/5, 1/2) = 2.94328 exactly; = 2.868 (m*^2 / (R* E*^2 v))^(1/5)), the largest force 4/3
//   E* sqrt(R*) delta_max^(3/2) and restitution 1; and the whole force-time curve, from an RK4
//   solution of m* delta'' = -4/3 E* sqrt(R*) delta^(3/2) with 20 000 steps per impact
//   (`HertzCurve`, an independent reference: it gives back delta_max and t_c to 1e-6).
// - Rigid-body impulse theory of an oblique impact in gross sliding (Chung and Ooi's test 4
//   line; Maw, Barber and Fawcett, Wear 38, 1976): see ObliqueTheory.
// The engine runs without Cundall damping. Each impact runs at dt = t_c / 2000: the kick-drift
// leapfrog is second order, and the only first-order error, the contact detection (touch and
// release fall between steps, up to dt = 0.05 % of t_c each), is removed by interpolating the
// gap linearly between the two steps around each (exact for the discrete trajectory: no force
// acts in those drifts). The measured errors of the normal impacts are below 1e-6 (printed,
// "[ measured ]" lines), so the 1 % tolerances are a wide margin, and still tight: a wrong
// constant (4/3, a factor 2 in E*, a 1 - nu for a 1 - nu^2) moves delta_max, t_c and F_max by
// 7 % or more (such edits of the law, tried, failed these tests by 11 to 32 %).
//
// With PENDULAR_IMPACT_CSV_DIR set, the tests also write the CSV files of
// python/pendular_figures/impact_benchmarks.py there (force-time curves, oblique rebounds over
// a sweep of angles); docs/testing.md says how the figures are made.
#include "core/math.hpp"
#include "support/dem_fixtures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <optional>
#include <string>
#include <vector>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::contact;
using namespace pendular::drivers;

namespace {

/// Chung and Ooi's materials (their tables of input parameters): E (Pa), nu, rho (kg/m^3).
struct Material {
    const char* name;
    double young, poisson, density;
};
constexpr Material glass{"glass", 4.8e10, 0.20, 2800.0};         // test 1
constexpr Material limestone{"limestone", 2.0e10, 0.25, 2500.0}; // test 1
constexpr Material al_alloy{"al-alloy", 7.0e10, 0.33, 2700.0};   // test 2
constexpr Material mg_alloy{"mg-alloy", 4.0e10, 0.35, 1800.0};   // test 2
constexpr Material alumina{"alumina", 3.8e11, 0.23, 4000.0};     // test 4 (aluminium oxide)
constexpr double alumina_friction = 0.092;                       // test 4's mu

double sphere_mass(double r, double rho) {
    return 4.0 / 3.0 * pi * r * r * r * rho;
}

/// Hertz's normal impact at closing speed v: E* (Pa), R* (m), m* (kg).
struct HertzImpact {
    double e_star, r_star, m_star, v;
    double k() const { return 4.0 / 3.0 * e_star * std::sqrt(r_star); } ///< F = k delta^1.5
    double overlap_max() const {
        return std::pow(15.0 * m_star * v * v / (16.0 * e_star * std::sqrt(r_star)), 0.4);
    }
    /// t_c = 2 delta_max / v int_0^1 (1 - x^(5/2))^(-1/2) dx = 4/5 B(2/5, 1/2) delta_max / v
    /// = 2.9432752 delta_max / v (2.9432 in the literature).
    double duration() const {
        const double b = std::tgamma(0.4) * std::sqrt(pi) / std::tgamma(0.9);
        return 0.8 * b * overlap_max() / v;
    }
    /// Johnson's other form of t_c, 2.868 (m*^2 / (R* E*^2 v))^(1/5).
    double duration_johnson() const {
        return 2.868 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2);
    }
    double force_max() const { return k() * std::pow(overlap_max(), 1.5); }
};

/// The Hertz impact's overlap against time, by RK4 on m* delta'' = -k delta^1.5 from
/// delta = 0, delta' = v (n steps over the closed-form duration), until the overlap is back to
/// zero; between nodes, cubic Hermite interpolation of (delta, delta').
class HertzCurve {
public:
    HertzCurve(const HertzImpact& h, int n = 20000) : k_(h.k()), h_(h.duration() / n) {
        const double c = h.k() / h.m_star;
        const auto acc = [c](double d) { return -c * std::pow(std::max(d, 0.0), 1.5); };
        double d = 0.0, u = h.v;
        d_.push_back(d);
        u_.push_back(u);
        for (int s = 0; s < 2 * n; ++s) {
            const double k1d = u, k1u = acc(d);
            const double k2d = u + 0.5 * h_ * k1u, k2u = acc(d + 0.5 * h_ * k1d);
            const double k3d = u + 0.5 * h_ * k2u, k3u = acc(d + 0.5 * h_ * k2d);
            const double k4d = u + h_ * k3u, k4u = acc(d + h_ * k3d);
            const double d_next = d + h_ / 6.0 * (k1d + 2.0 * k2d + 2.0 * k3d + k4d);
            u += h_ / 6.0 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u);
            if (d_next <= 0.0 && u < 0.0) { // released: no force near zero, linear is exact
                duration_ = (double(d_.size()) - 1.0 + d / (d - d_next)) * h_;
                break;
            }
            d = d_next;
            d_.push_back(d);
            u_.push_back(u);
            overlap_max_ = std::max(overlap_max_, d);
        }
    }
    double duration() const { return duration_; }
    double overlap_max() const { return overlap_max_; }
    double overlap(double t) const {
        if (t <= 0.0 || t >= duration_) return 0.0;
        const std::size_t i = std::min(std::size_t(t / h_), d_.size() - 2);
        const double s = t / h_ - double(i), s2 = s * s, s3 = s2 * s;
        return (2 * s3 - 3 * s2 + 1) * d_[i] + (s3 - 2 * s2 + s) * h_ * u_[i] +
               (-2 * s3 + 3 * s2) * d_[i + 1] + (s3 - s2) * h_ * u_[i + 1];
    }
    double force(double t) const { return k_ * std::pow(std::max(overlap(t), 0.0), 1.5); }

private:
    double k_, h_, duration_ = 0.0, overlap_max_ = 0.0;
    std::vector<double> d_, u_;
};

/// An impact as the engine ran it: per step in contact, the time since the first touch, the
/// overlap and the normal force of the step; the touch-to-release duration.
struct Impact {
    std::vector<double> t, overlap, force;
    double duration = -1.0;
    double overlap_max() const { return *std::max_element(overlap.begin(), overlap.end()); }
    double force_max() const { return *std::max_element(force.begin(), force.end()); }
};

/// Advances `sim` until a contact opens and closes again: `gap()` is the gap now (m), positive
/// at the start, `force()` the normal force the last step applied (N). The step's force acts
/// at the positions before it, so each overlap is paired with the force read after the step.
/// Touch and release times interpolate the gap linearly between the two steps around them.
template <class Gap, class Force> Impact run_impact(Simulation& sim, Gap gap, Force force) {
    Impact out;
    const double dt = sim.dt;
    double g_prev = gap(), t_touch = -1.0;
    EXPECT_GT(g_prev, 0.0) << "the spheres must start apart";
    std::vector<double> t_raw;
    for (int s = 0; s < 100000; ++s) {
        const double g = gap(), t = sim.time;
        if (g < 0.0 && t_touch < 0.0) t_touch = t - dt * (-g) / (g_prev - g);
        if (g >= 0.0 && t_touch >= 0.0) {
            out.duration = t - dt + dt * (-g_prev) / (g - g_prev) - t_touch;
            break;
        }
        sim.advance();
        if (g < 0.0) {
            t_raw.push_back(t);
            out.overlap.push_back(-g);
            out.force.push_back(force());
        }
        g_prev = g;
    }
    for (const double t : t_raw) out.t.push_back(t - t_touch);
    EXPECT_GT(out.duration, 0.0) << "the contact must open and close";
    return out;
}

void report(const std::string& label, const char* what, double measured, double theory) {
    std::printf("[ measured ] %s: %s = %.9g (theory %.9g, error %+.2e)\n", label.c_str(), what,
                measured, theory, measured / theory - 1.0);
}

std::optional<std::filesystem::path> csv_dir() {
    const char* dir = std::getenv("PENDULAR_IMPACT_CSV_DIR");
    if (!dir || !*dir) return std::nullopt;
    std::filesystem::create_directories(dir);
    return std::filesystem::path(dir);
}

/// delta_max, t_c, F_max within 1 % of Hertz, the force-time curve within 1 % of F_max of the
/// RK4 curve at every step of the contact; writes the curve (about 250 rows) if asked.
void expect_hertz(const Impact& sim, const HertzImpact& theory, const std::string& label) {
    const HertzCurve curve(theory);
    // The reference against the closed forms (its own accuracy, not the engine's).
    EXPECT_NEAR(curve.overlap_max() / theory.overlap_max(), 1.0, 1e-6);
    EXPECT_NEAR(curve.duration() / theory.duration(), 1.0, 1e-6);
    // The literature's rounded constants.
    EXPECT_NEAR(2.9432 * theory.overlap_max() / theory.v / theory.duration(), 1.0, 1e-4);
    EXPECT_NEAR(theory.duration_johnson() / theory.duration(), 1.0, 1e-3);
    ASSERT_FALSE(sim.t.empty());
    report(label, "delta_max (m)", sim.overlap_max(), theory.overlap_max());
    report(label, "t_c (s)", sim.duration, theory.duration());
    report(label, "F_max (N)", sim.force_max(), theory.force_max());
    EXPECT_NEAR(sim.overlap_max() / theory.overlap_max(), 1.0, 0.01) << label;
    EXPECT_NEAR(sim.duration / theory.duration(), 1.0, 0.01) << label;
    EXPECT_NEAR(sim.force_max() / theory.force_max(), 1.0, 0.01) << label;
    double worst = 0.0;
    for (std::size_t s = 0; s < sim.t.size(); ++s)
        worst = std::max(worst, std::abs(sim.force[s] - curve.force(sim.t[s])));
    std::printf("[ measured ] %s: force-time curve, max |F - F_Hertz| / F_max = %.3g\n",
                label.c_str(), worst / theory.force_max());
    EXPECT_LT(worst, 0.01 * theory.force_max()) << label;
    if (const auto dir = csv_dir()) {
        std::ofstream f(*dir / ("impact_force_time_" + label + ".csv"));
        f << "t_s,overlap_m,force_N,hertz_force_N\n";
        const std::size_t stride = std::max<std::size_t>(1, sim.t.size() / 250);
        for (std::size_t s = 0; s < sim.t.size(); s += stride)
            f << sim.t[s] << ',' << sim.overlap[s] << ',' << sim.force[s] << ','
              << curve.force(sim.t[s]) << '\n';
    }
}

ContactParams hertz_params(const Material& m, double friction = 0.35) {
    ContactParams p;
    p.young_modulus = m.young;
    p.poisson_ratio = m.poisson;
    p.friction_angle = rad_to_deg(std::atan(friction));
    p.wall_friction_angle = 0.0;
    return p;
}

/// Chung and Ooi's test 1: two like spheres, R = 0.010 m, each at 10 m/s towards the other.
void test1(const Material& m) {
    const double r = 0.010, v0 = 10.0;
    auto sim = test::empty_simulation(hertz_params(m), 1.0, "hertz-mindlin");
    sim.particles.density = m.density;
    const double ms = 0.5 * sphere_mass(r, m.density);
    const HertzImpact theory{m.young / (2.0 * (1.0 - m.poisson * m.poisson)), 0.5 * r, ms,
                             2.0 * v0};
    sim.dt = theory.duration() / 2000.0; // glass 2.02e-8 s, limestone 2.71e-8 s
    const double g0 = 3.5 * theory.v * sim.dt;
    sim.particles.add(Vec3(0, 0, 0), r);
    sim.particles.add(Vec3(2 * r + g0, 0, 0), r);
    auto& p = sim.particles;
    p.v[0] = Vec3(v0, 0, 0);
    p.v[1] = Vec3(-v0, 0, 0);
    sim.neighbors.set_skin(0.1 * r);
    sim.refresh_neighbors();
    const Impact impact = run_impact(
        sim, [&] { return p.x[1][0] - p.x[0][0] - 2 * r; }, [&] { return p.f[1][0]; });
    expect_hertz(impact, theory, std::string("test1-") + m.name);
    const double e = (p.v[1][0] - p.v[0][0]) / (2.0 * v0); // separation / approach speed
    report(std::string("test1-") + m.name, "restitution", e, 1.0);
    EXPECT_NEAR(e, 1.0, 1e-3); // leapfrog's energy error at t_c / 2000 (measured 3e-12)
    EXPECT_NEAR(p.v[0][0], -v0, 1e-3 * v0);
    EXPECT_NEAR(p.v[0][0] + p.v[1][0], 0.0, 1e-12 * v0); // momentum (equal masses)
    EXPECT_EQ(p.v[0][1], 0.0);
    EXPECT_EQ(p.w[0].norm() + p.w[1].norm(), 0.0);
}

} // namespace

// Test 1, glass: E* = 2.5e10 Pa, R* = 5 mm, m* = 5.864e-3 kg, v = 20 m/s: delta_max = 2.741e-4
// m, t_c = 4.034e-5 s, F_max = 1.070e4 N. dt = t_c / 2000 = 2.02e-8 s.
TEST(ImpactBenchmark, Test1GlassSpheresMatchHertz) {
    test1(glass);
}

// Test 1, limestone: E* = 1.067e10 Pa, m* = 5.236e-3 kg: delta_max = 3.683e-4 m,
// t_c = 5.420e-5 s, F_max = 7.108e3 N. dt = t_c / 2000 = 2.71e-8 s.
TEST(ImpactBenchmark, Test1LimestoneSpheresMatchHertz) {
    test1(limestone);
}

namespace {
/// Chung and Ooi's test 2: a sphere R = 0.10 m at 0.2 m/s onto a rigid plane, here the box's
/// low x wall with E_wall = 1000 E (its own nu): R* = R, m* = m and the pair's exact E*,
/// 1/E* = (1 - nu^2)/E + (1 - nu^2)/E_wall, 0.1 % below the rigid plane's E/(1 - nu^2)
/// (delta_max and t_c 0.04 % above, F_max 0.03 % below the rigid plane's).
void test2(const Material& m) {
    const double r = 0.10, v0 = 0.2, box = 1.0;
    ContactParams params = hertz_params(m, 0.0);
    params.wall_young_modulus = 1000.0 * m.young;
    auto sim = test::empty_simulation(params, box, "hertz-mindlin");
    sim.particles.density = m.density;
    const double nu2 = m.poisson * m.poisson;
    const double e_star = 1.0 / ((1.0 - nu2) / m.young + (1.0 - nu2) / params.wall_young_modulus);
    const HertzImpact theory{e_star, r, sphere_mass(r, m.density), v0};
    sim.dt = theory.duration() / 2000.0; // Al 3.63e-7 s, Mg 3.84e-7 s
    sim.particles.add(Vec3(-box + r + 3.5 * v0 * sim.dt, 0, 0), r);
    auto& p = sim.particles;
    p.v[0] = Vec3(-v0, 0, 0);
    sim.neighbors.set_skin(0.1 * r);
    sim.refresh_neighbors();
    const std::string label = std::string("test2-") + m.name;
    const Impact impact = run_impact(
        sim, [&] { return p.x[0][0] + box - r; }, [&] { return p.f[0][0]; });
    expect_hertz(impact, theory, label);
    const HertzImpact rigid{m.young / (1.0 - nu2), r, theory.m_star, v0};
    EXPECT_NEAR(theory.overlap_max() / rigid.overlap_max(), 1.0, 5e-4); // the wall is rigid
    report(label, "restitution", p.v[0][0] / v0, 1.0);
    EXPECT_NEAR(p.v[0][0] / v0, 1.0, 1e-3);
    EXPECT_EQ(p.v[0][1], 0.0);
}
} // namespace

// Test 2, Al alloy: E* = 7.848e10 Pa (rigid plane 7.855e10), m = 11.31 kg: delta_max =
// 4.933e-5 m, t_c = 7.259e-4 s, F_max = 1.146e4 N. dt = t_c / 2000 = 3.63e-7 s.
TEST(ImpactBenchmark, Test2AluminiumAlloySphereOnRigidWallMatchesHertz) {
    test2(al_alloy);
}

// Test 2, Mg alloy: E* = 4.553e10 Pa, m = 7.540 kg: delta_max = 5.214e-5 m, t_c = 7.674e-4 s,
// F_max = 7.230e3 N. dt = t_c / 2000 = 3.84e-7 s.
TEST(ImpactBenchmark, Test2MagnesiumAlloySphereOnRigidWallMatchesHertz) {
    test2(mg_alloy);
}

// After Chung and Ooi's test 8 (unlike spheres, spin): a head-on impact of a glass sphere
// R1 = 10 mm, rho1 = 2800, at 4 m/s, and a sphere of glass's E and nu (the law has one grain
// material) but R2 = 5 mm, rho2 = 7800, at -6 m/s, along the line of centres n = (1, 2, 2)/3 (along
// no axis, so that rounding enters), each spinning about n (500 and -300 rad/s).
// The normal outcome is Hertz's with m* = m1 m2 / (m1 + m2) = 3.029e-3 kg and R* = 3.333 mm:
// delta_max = 1.311e-4 m, t_c = 3.858e-5 s, F_max = 2.889e3 N (dt = t_c / 2000 = 1.93e-8 s).
// A spin about n moves the contact point, which lies on n, only in rounding: the tangential
// displacement (w x n) is zero, the spring stays zero, its turn about n (the mean spin) turns
// nothing, and the central force has no moment. So both spins stay as they were, to rounding.
TEST(ImpactBenchmark, UnlikeSpheresSpinningAboutTheNormalMatchHertzAndKeepTheirSpins) {
    const double r1 = 0.010, r2 = 0.005, rho1 = 2800.0, rho2 = 7800.0, v1 = 4.0, v2 = -6.0;
    auto sim = test::empty_simulation(hertz_params(glass), 1.0, "hertz-mindlin");
    auto& p = sim.particles;
    const Vec3 n = Vec3(1, 2, 2) / 3.0;
    const double m1 = sphere_mass(r1, rho1), m2 = sphere_mass(r2, rho2);
    const HertzImpact theory{glass.young / (2.0 * (1.0 - glass.poisson * glass.poisson)),
                             r1 * r2 / (r1 + r2), m1 * m2 / (m1 + m2), v1 - v2};
    sim.dt = theory.duration() / 2000.0;
    p.density = rho1;
    p.add(Vec3(0, 0, 0), r1);
    p.density = rho2;
    p.add((r1 + r2 + 3.5 * theory.v * sim.dt) * n, r2);
    ASSERT_NEAR(p.mass[0], m1, 1e-15);
    ASSERT_NEAR(p.mass[1], m2, 1e-15);
    p.v[0] = v1 * n;
    p.v[1] = v2 * n;
    const Vec3 w1 = 500.0 * n, w2 = -300.0 * n;
    p.w[0] = w1;
    p.w[1] = w2;
    sim.neighbors.set_skin(0.1 * r2);
    sim.refresh_neighbors();
    double worst_spring = 0.0;
    const Impact impact = run_impact(
        sim, [&] { return (p.x[1] - p.x[0]).norm() - r1 - r2; },
        [&] {
            if (sim.pairs.size() == 1)
                worst_spring = std::max(worst_spring, sim.pairs.shear[0].norm());
            return p.f[1].dot(n);
        });
    expect_hertz(impact, theory, "spin-about-normal");
    const double e = (p.v[1] - p.v[0]).dot(n) / (v1 - v2);
    report("spin-about-normal", "restitution", e, 1.0);
    EXPECT_NEAR(e, 1.0, 1e-3);
    const Vec3 momentum = m1 * p.v[0] + m2 * p.v[1];
    EXPECT_LT((momentum - (m1 * v1 + m2 * v2) * n).norm(), 1e-12 * m1 * std::abs(v1));
    for (int i = 0; i < 2; ++i) // no tangential velocity
        EXPECT_LT((p.v[i] - p.v[i].dot(n) * n).norm(), 1e-10 * std::abs(v2)) << i;
    const double spin_change =
        std::max((p.w[0] - w1).norm() / w1.norm(), (p.w[1] - w2).norm() / w2.norm());
    std::printf(
        "[ measured ] spin-about-normal: relative spin change %.3g, largest spring %.3g N\n",
        spin_change, worst_spring);
    EXPECT_LT(spin_change, 1e-12);
    EXPECT_LT(worst_spring, 1e-9 * theory.force_max());
}

namespace {

/// Rigid-body impulse theory of a sphere (mass m, radius R, I = 2/5 m R^2) hitting a plane at
/// speed v, at angle theta from the normal (v_n = v cos theta towards the plane, v_t = v sin
/// theta along x), no spin before. Axes: the plane's outward normal is +z, the contact point
/// is at -R z from the centre, and the slip (the contact point's tangential velocity) is
/// v_t - R w_y. The normal impulse is J_n = m (1 + e) v_n (e = 1 elastic). While the contact
/// slips, friction is mu F_n against the slip, -x: its impulse is mu J_n along -x, so
///     v_t' = v_t - mu (1 + e) v_n,
/// and its moment about the centre, (-R z) x (-mu F_n x) = +R mu F_n y, gives
///     I w_y' = R mu J_n, w_y' = 5 mu (1 + e) v_n / (2 R).
/// The slip falls by mu J_n / m + R^2 mu J_n / I = 7/2 mu J_n / m: the contact slides throughout
/// if v_t > 7/2 mu (1 + e) v_n, tan theta > 7 mu (1 + e) / 2 (0.644, 32.8 deg, for mu = 0.092).
/// Below it the slip stops (rolls or sticks, reverses with an elastic spring): |J_t| < mu J_n,
/// since |F_t| <= mu F_n at every instant, and the sliding values are bounds that are not met.
struct ObliqueTheory {
    double mu, e = 1.0;
    double vt_after(double v, double theta) const {
        return v * std::sin(theta) - mu * (1.0 + e) * v * std::cos(theta);
    }
    double spin_after(double v, double theta, double r) const {
        return 5.0 * mu * (1.0 + e) * v * std::cos(theta) / (2.0 * r);
    }
    double sliding_threshold() const { return std::atan(3.5 * mu * (1.0 + e)); } ///< theta
};

/// What a sphere left with.
struct Rebound {
    double vt, vn, spin; ///< tangential (x) and normal (z, outward) velocity, spin w_y
};

/// Chung and Ooi's test 4 sphere (alumina, R = 2.5 mm, 3.9 m/s, mu = 0.092) against a fixed
/// sphere of radius 1000 R standing in for the plane (walls have no tangential spring): R* =
/// 1000/1001 R, 0.1 % below the plane's R (delta_max 0.02 % above the plane's, t_c likewise;
/// nothing in the impulse theory depends on R*). The big sphere has zero inverse mass and
/// inertia, which the leapfrog holds still (v += dt f / m with 1/m = 0). It is of the grains'
/// alumina, E* = E / (2 (1 - nu^2)) where the rigid plane has E / (1 - nu^2); G* / E* is the
/// same, so the elastic tangential behaviour (Maw et al.'s parameter 2 (1 - nu) / (2 - nu) tan
/// theta / mu) is the rigid plane's. The contact normal turns by the slide over the big sphere,
/// 1.8e-5 rad at 80 deg: the rebound's z velocity falls short of v_n by v_t' times that, 1e-4.
/// dt = t_c / 2000: Hertz t_c at v_n (8.8e-6 s at 50 deg), or the linear
/// law's pi sqrt(m / Kn) (Kn = 2 E R*, 1.167e-6 s).
Rebound oblique_impact(const std::string& law, const ContactParams& params, double theta) {
    const double r = 0.0025, r_big = 1000.0 * r, v = 3.9;
    const double vn = v * std::cos(theta), vt = v * std::sin(theta);
    auto sim = test::empty_simulation(params, 4.0 * r_big, law);
    auto& p = sim.particles;
    p.density = alumina.density;
    const double m = sphere_mass(r, alumina.density), r_star = r * r_big / (r + r_big);
    const double tc =
        law == "hertz-mindlin"
            ? HertzImpact{params.young_modulus /
                              (2.0 * (1.0 - params.poisson_ratio * params.poisson_ratio)),
                          r_star, m, vn}
                  .duration()
            : pi * std::sqrt(m / (2.0 * params.young_modulus * r_star));
    sim.dt = tc / 2000.0;
    p.add(Vec3(0, 0, 0), r_big);
    p.inv_mass[0] = 0.0;
    p.inv_inertia[0] = 0.0;
    p.add(Vec3(0, 0, r_big + r + 3.5 * vn * sim.dt), r);
    p.v[1] = Vec3(vt, 0, -vn);
    sim.neighbors.set_skin(0.1 * r);
    sim.refresh_neighbors();
    const Impact impact = run_impact(
        sim, [&] { return (p.x[1] - p.x[0]).norm() - r - r_big; }, [&] { return p.f[1][2]; });
    EXPECT_EQ(p.x[0], Vec3(0, 0, 0)) << "the big sphere must not move";
    EXPECT_EQ(p.w[0], Vec3(0, 0, 0));
    return {p.v[1][0], p.v[1][2], p.w[1][1]};
}

ContactParams oblique_params(const std::string& law) {
    ContactParams p = hertz_params(alumina, alumina_friction);
    if (law == "linear-coulomb") {
        p.poisson_ratio = 0.0;
        p.stiffness_ratio = 0.5; // Kt / Kn; the sliding outcome does not depend on it
    }
    return p;
}

/// Gross sliding at three angles: v_t', the tangential impulse v_t - v_t' and w' within 1 %
/// of the theory, the normal restitution 1; with PENDULAR_IMPACT_CSV_DIR set, a sweep of
/// angles for the figure. v_t' alone is a weak check (a friction 5 % too strong moves it by
/// 0.9 % at 50 deg), hence the impulse. Measured: the impulse within 2e-4; w' short by about
/// the mean overlap over 2 R, since the engine's arm is R - delta / 2 (the contact plane), not
/// R: 1.2e-3 at 50 deg (Hertz, delta_max = 7.5e-6 m), 1.5e-4 (linear); the normal restitution
/// below 1 by up to 1e-4 at 80 deg, where the normal turns most over the big sphere.
void oblique_sliding(const std::string& law) {
    const ContactParams params = oblique_params(law);
    const ObliqueTheory theory{std::tan(deg_to_rad(params.friction_angle))};
    EXPECT_NEAR(theory.mu, alumina_friction, 1e-12);
    const double v = 3.9, r = 0.0025;
    for (const double deg : {50.0, 65.0, 80.0}) { // tan theta = 1.85, 3.33, 8.8 x 0.644
        const double theta = deg_to_rad(deg);
        ASSERT_GT(theta, theory.sliding_threshold());
        const Rebound out = oblique_impact(law, params, theta);
        const std::string label = law + " " + std::to_string(int(deg)) + " deg";
        const double vt = v * std::sin(theta), vn = v * std::cos(theta);
        const double impulse = 2.0 * theory.mu * vn; // (v_t - v_t') in sliding
        report(label, "v_t' (m/s)", out.vt, theory.vt_after(v, theta));
        report(label, "v_t - v_t' (m/s)", vt - out.vt, impulse);
        report(label, "w' (rad/s)", out.spin, theory.spin_after(v, theta, r));
        report(label, "restitution", out.vn / vn, 1.0);
        EXPECT_NEAR(out.vt / theory.vt_after(v, theta), 1.0, 0.01) << label;
        EXPECT_NEAR((vt - out.vt) / impulse, 1.0, 0.01) << label;
        EXPECT_NEAR(out.spin / theory.spin_after(v, theta, r), 1.0, 0.01) << label;
        EXPECT_NEAR(out.vn / vn, 1.0, 1e-3) << label;
    }
    const auto dir = csv_dir();
    if (!dir) return;
    std::ofstream f(*dir / ("impact_oblique_" + law + ".csv"));
    f << "theta_deg,vt_over_v,spin_r_over_v,vn_over_vn0,vt_sliding_over_v,spin_sliding_r_over_v\n";
    for (int deg = 2; deg <= 88; deg += 2) {
        const double theta = deg_to_rad(deg);
        const Rebound out = oblique_impact(law, params, theta);
        f << deg << ',' << out.vt / v << ',' << out.spin * r / v << ','
          << out.vn / (v * std::cos(theta)) << ',' << theory.vt_after(v, theta) / v << ','
          << theory.spin_after(v, theta, r) * r / v << '\n';
    }
}

/// Below the sliding threshold (5 and 20 deg): the tangential impulse and the spin stay below
/// the sliding values mu (1 + e) v_n and 5 mu (1 + e) v_n / (2 R), that is v_t' above the
/// sliding line (not |v_t'| below |v_t - mu (1 + e) v_n|, false at 20 deg: 0.21 v against
/// 0.17 v with Hertz-Mindlin). A qualitative bound only (the elastic sticking regime has no
/// closed form here): friction must not have acted as gross sliding would, J_t below
/// 0.95 mu J_n. Measured J_t / (mu J_n): Hertz-Mindlin 0.064 (5 deg) and 0.754 (20 deg), linear
/// 0.226 and 0.927; rigid rolling would give 2/7 v_t / (2 mu v_n) = 0.136 and 0.565, and the
/// elastic tangential spring moves the impulse either way.
void oblique_sticking(const std::string& law) {
    const ContactParams params = oblique_params(law);
    const ObliqueTheory theory{std::tan(deg_to_rad(params.friction_angle))};
    const double v = 3.9, r = 0.0025;
    for (const double deg : {5.0, 20.0}) {
        const double theta = deg_to_rad(deg);
        ASSERT_LT(theta, theory.sliding_threshold());
        const Rebound out = oblique_impact(law, params, theta);
        const std::string label = law + " " + std::to_string(int(deg)) + " deg (sticking)";
        const double vt = v * std::sin(theta), vn = v * std::cos(theta);
        const double ratio = (vt - out.vt) / (2.0 * theory.mu * vn);
        const double spin_ratio = out.spin / theory.spin_after(v, theta, r);
        std::printf("[ measured ] %s: J_t / (mu J_n) = %.4f, w' / w'_sliding = %.4f, v_t' / v_t = "
                    "%.4f\n",
                    label.c_str(), ratio, spin_ratio, out.vt / vt);
        EXPECT_LT(std::abs(ratio), 0.95) << label;
        EXPECT_LT(std::abs(spin_ratio), 0.95) << label;
        EXPECT_GT(out.vt, theory.vt_after(v, theta)) << label;
        EXPECT_NEAR(out.vn / vn, 1.0, 1e-3) << label;
    }
}

/// Chung and Ooi's test 4 results for the alumina sphere, read off their test-4 figure (the
/// tangential restitution e_t = v_t' / v_t, the rebound spin |w'| and the recoil angle of the
/// contact point, atan((v_t' - R w') / v_n'), against the incidence angle; their w' is negative
/// for our positive spin), as digitised in Kratos DEMApplication's
/// test_examples/basic_benchmarks/paper_data/benchmark4_graph{1,2,3}.dat and rounded.
struct PublishedTest4 {
    double deg, e_t, spin, recoil_deg;
};
constexpr PublishedTest4 published_test4[] = {
    {5, 0.948, 19, 3.8},    {10, 0.687, 213, -1.6}, {15, 0.624, 378, -5.5}, {20, 0.616, 511, -7.5},
    {25, 0.634, 599, -7.5}, {30, 0.684, 617, -3.5}, {35, 0.737, 582, 3.4},  {40, 0.781, 545, 11.6},
    {50, 0.845, 457, 29.4}, {60, 0.893, 357, 47.8}, {70, 0.932, 246, 64.6}, {80, 0.966, 126, 78.7},
    {85, 0.983, 63, 84.5}};

/// The no-slip Hertz-Mindlin spring of another DEM code at the two smallest angles, where the
/// published curve is steepest (de_t / dtheta = -0.05 per degree at 5 deg) and follows the
/// sticking model most closely: Kratos DEMApplication's output for this test at dt = 2e-8 s
/// (tests/DEM3D_chung_ooi_tests/test4_data), e_t and |w'|.
constexpr PublishedTest4 peer_no_slip_test4[] = {{5, 0.854, 49.5, 0}, {10, 0.712, 194.6, 0}};

} // namespace

// Test 4 over the whole range of angles against the published curve, Hertz-Mindlin (the
// curve's alumina and material constants). From 15 deg the measured e_t, |w'| and recoil angle
// must lie within 0.012, 12 rad/s (2 % of the peak) and 1.5 deg of the values read off the
// figure, about the reading's own consistency (the three curves read back give each other's
// recoil angle to 0.5 deg). Measured (printed): e_t within 0.011 (at 15 deg, where the other
// code's no-slip spring is 0.009 above the curve too), 4e-3 elsewhere; |w'| within 6 rad/s;
// the recoil angle within 1.05 deg. At 5 and 10 deg, where the sticking spring decides, the
// published curve (0.948, 0.687) lies above and below the no-slip springs, and pendular
// (0.865, 0.711) is held to another code's no-slip Hertz-Mindlin within 0.015 and 8 rad/s.
// A Mindlin stiffness 7 G* a for 8 G* a (tried) moves e_t by -0.024 at 15 deg and -0.075 at
// 5 deg: the test fails.
TEST(ImpactBenchmark, Test4ObliqueHertzMindlinFollowsThePublishedCurve) {
    const ContactParams params = oblique_params("hertz-mindlin");
    const double v = 3.9, r = 0.0025;
    const auto measure = [&](double deg) {
        const double theta = deg_to_rad(deg);
        const Rebound out = oblique_impact("hertz-mindlin", params, theta);
        const double e_t = out.vt / (v * std::sin(theta));
        const double recoil = std::atan((out.vt - r * out.spin) / out.vn) * 180.0 / pi;
        return PublishedTest4{deg, e_t, out.spin, recoil};
    };
    for (const PublishedTest4& ref : published_test4) {
        if (ref.deg < 15.0) continue;
        const PublishedTest4 got = measure(ref.deg);
        const std::string label = "test4-hertz-mindlin " + std::to_string(int(ref.deg)) + " deg";
        report(label, "e_t", got.e_t, ref.e_t);
        report(label, "|w'| (rad/s)", got.spin, ref.spin);
        report(label, "recoil (deg)", got.recoil_deg, ref.recoil_deg);
        EXPECT_NEAR(got.e_t, ref.e_t, 0.012) << label;
        EXPECT_NEAR(got.spin, ref.spin, 12.0) << label;
        EXPECT_NEAR(got.recoil_deg, ref.recoil_deg, 1.5) << label;
    }
    for (const PublishedTest4& peer : peer_no_slip_test4) {
        const PublishedTest4 got = measure(peer.deg);
        const std::string label =
            "test4-hertz-mindlin " + std::to_string(int(peer.deg)) + " deg (no-slip peer)";
        report(label, "e_t", got.e_t, peer.e_t);
        report(label, "|w'| (rad/s)", got.spin, peer.spin);
        EXPECT_NEAR(got.e_t, peer.e_t, 0.015) << label;
        EXPECT_NEAR(got.spin, peer.spin, 8.0) << label;
    }
    const auto dir = csv_dir();
    if (!dir) return;
    std::ofstream f(*dir / "impact_oblique_published.csv");
    f << "theta_deg,vt_over_v,spin_r_over_v\n";
    for (const PublishedTest4& ref : published_test4)
        f << ref.deg << ',' << ref.e_t * std::sin(deg_to_rad(ref.deg)) << ',' << ref.spin * r / v
          << '\n';
}

// Test 4, gross sliding (theta = 50, 65, 80 deg), Hertz-Mindlin: at 50 deg v_t' = 2.526 m/s and
// w' = 461.3 rad/s (w' R / v = 0.296), at 80 deg 3.716 m/s and 124.6 rad/s. dt = Hertz
// t_c(v_n) / 2000: 4.40e-9 s (50 deg) to 5.72e-9 s (80 deg).
TEST(ImpactBenchmark, Test4ObliqueGrossSlidingHertzMindlinMatchesRigidBodyTheory) {
    oblique_sliding("hertz-mindlin");
}

// The same for the linear law (Kn = 2 E R*, E = 3.8e11 Pa as a stiffness scale, Kt / Kn = 0.5):
// the impulse theory does not depend on the law. dt = pi sqrt(m / Kn) / 2000 = 5.83e-10 s.
TEST(ImpactBenchmark, Test4ObliqueGrossSlidingLinearCoulombMatchesRigidBodyTheory) {
    oblique_sliding("linear-coulomb");
}

TEST(ImpactBenchmark, Test4ObliqueStickingLinearCoulombStaysBelowTheSlidingBound) {
    oblique_sticking("linear-coulomb");
}

namespace {
/// Chung and Ooi's test 3 (a sphere on a rigid plane with a given restitution), with the
/// viscous dashpots of contact.damping_model = "viscous" (contact/dashpot.hpp), and the same
/// for two like spheres head-on: the rebound speed over the impact speed must be the
/// restitution asked for, within 0.5 % (the dashpot's velocity is the step's half-step one, an
/// O(dt) lag: at dt = t_c / 2000 it shifts e by 5e-6 to 1.3e-3 of itself, measured; the Hertz
/// law with the linear law's gamma would miss by 2 to 18 %, computed). Glass (test 1's
/// material), R = 0.010 m at 1 m/s; for the linear law E is the stiffness scale.
double damped_restitution(const std::string& law, double e, bool wall) {
    const double r = 0.010, v0 = 1.0, box = 1.0;
    ContactParams params = hertz_params(glass, 0.0);
    params.stiffness_ratio = 0.5;
    params.restitution = e;
    params.wall_young_modulus = 1000.0 * glass.young;
    auto sim = test::empty_simulation(params, box, law);
    sim.particles.density = glass.density;
    const double m = sphere_mass(r, glass.density);
    // The undamped contact's duration sets the step (the damped one is longer).
    const double nu2 = glass.poisson * glass.poisson;
    const double e_star =
        wall ? 1.0 / ((1.0 - nu2) / glass.young + (1.0 - nu2) / params.wall_young_modulus)
             : glass.young / (2.0 * (1.0 - nu2));
    const double m_star = wall ? m : 0.5 * m, r_star = wall ? r : 0.5 * r;
    const double v = wall ? v0 : 2.0 * v0;
    const double kn = law == "linear-coulomb"
                          ? 2.0 * (wall ? params.wall_young_modulus : glass.young) * r_star
                          : 0.0;
    const double tc = law == "linear-coulomb" ? pi * std::sqrt(m_star / kn)
                                              : HertzImpact{e_star, r_star, m_star, v}.duration();
    sim.dt = tc / 2000.0;
    auto& p = sim.particles;
    if (wall) {
        p.add(Vec3(-box + r + 3.5 * v * sim.dt, 0, 0), r);
        p.v[0] = Vec3(-v0, 0, 0);
    } else {
        p.add(Vec3(0, 0, 0), r);
        p.add(Vec3(2 * r + 3.5 * v * sim.dt, 0, 0), r);
        p.v[0] = Vec3(v0, 0, 0);
        p.v[1] = Vec3(-v0, 0, 0);
    }
    sim.neighbors.set_skin(0.1 * r);
    sim.refresh_neighbors();
    const Impact impact =
        wall ? run_impact(
                   sim, [&] { return p.x[0][0] + box - r; }, [&] { return p.f[0][0]; })
             : run_impact(
                   sim, [&] { return p.x[1][0] - p.x[0][0] - 2 * r; }, [&] { return p.f[1][0]; });
    EXPECT_GT(impact.duration, tc) << "damping lengthens the contact";
    return wall ? p.v[0][0] / v0 : (p.v[1][0] - p.v[0][0]) / (2.0 * v0);
}

void expect_restitution(const std::string& law) {
    for (const double e : {0.2, 0.5, 0.8})
        for (const bool wall : {true, false}) {
            const double measured = damped_restitution(law, e, wall);
            report("test3-" + law + (wall ? "-wall" : "-spheres"), "restitution", measured, e);
            EXPECT_NEAR(measured / e, 1.0, 0.005) << law << (wall ? " on the wall" : " spheres");
        }
}
} // namespace

TEST(ImpactBenchmark, Test3ViscousDashpotsGiveTheRestitutionHertzMindlin) {
    expect_restitution("hertz-mindlin");
}
TEST(ImpactBenchmark, Test3ViscousDashpotsGiveTheRestitutionLinearCoulomb) {
    expect_restitution("linear-coulomb");
}
