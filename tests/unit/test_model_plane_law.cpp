// Plane law: stiffness power law, hyperbolic hardening and its inverse, interlocking and the
// critical state line at hand-computed points, yield surface never exceeded, tangent and
// compliance consistent with the force-driven update, capillary F_max(Sr).
#include "core/math.hpp"
#include "model/capillary_force.hpp"
#include "model/interlocking.hpp"
#include "model/plane_law.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::model;

TEST(ModelPlaneLaw, StiffnessPowerLaw) {
    PlaneConstants pc;
    pc.kn0 = 3e5;
    pc.kt0 = 1.5e5;
    pc.exponent = 0.3;
    pc.grain_modulus = 3e10;
    const double l = 4.5e-5, fn = 3e-5;
    const double x = fn / (3e10 * l * l); // 4.938e-7
    EXPECT_NEAR(normal_stiffness(pc, fn, l), 3e5 * std::pow(x, 0.3), 1e-9);
    EXPECT_NEAR(tangential_stiffness(pc, fn, l) / normal_stiffness(pc, fn, l), 0.5, 1e-15);
    pc.exponent = 0.0; // linear contacts
    EXPECT_DOUBLE_EQ(normal_stiffness(pc, fn, l), 3e5);
    // floored force: no zero stiffness on an unloaded plane
    pc.exponent = 0.3;
    pc.force_floor = 1e-8;
    EXPECT_GT(normal_stiffness(pc, 0.0, l), 0.0);
}

TEST(ModelPlaneLaw, HyperbolicHardeningAtHandPoints) {
    // kappa = kp0 tan(phi) Dp / (|fn| tan(phi) + kp0 Dp) with kp0 = 100 N/m, tan(phi) = 0.5,
    // Dp = 1e-6 m, fn = 1e-4 N: 5e-5 / (5e-5 + 1e-4) = 1/3.
    EXPECT_NEAR(hardening_kappa(100, 0.5, 1e-6, 1e-4), 1.0 / 3.0, 1e-15);
    EXPECT_DOUBLE_EQ(hardening_kappa(100, 0.5, 0.0, 1e-4), 0.0);
    // Dp -> infinity: kappa -> tan(phi)
    EXPECT_NEAR(hardening_kappa(100, 0.5, 1.0, 1e-4), 0.5, 1e-6);
    // slope at Dp = 0 is kp0 / |fn| = 1e6 1/m
    EXPECT_NEAR(hardening_slope(100, 0.5, 0.0, 1e-4), 1e6, 1e-6);
    // inverse: the sliding at which the ratio 1/3 is reached is 1e-6 m
    EXPECT_NEAR(sliding_for_ratio(100, 0.5, 1.0 / 3.0, 1e-4), 1e-6, 1e-18);
    // continuous and increasing beyond tan(phi)
    const double a = sliding_for_ratio(100, 0.5, 0.5 * (1 - 2e-6), 1e-4);
    const double b = sliding_for_ratio(100, 0.5, 0.5, 1e-4);
    const double c = sliding_for_ratio(100, 0.5, 0.6, 1e-4);
    EXPECT_LT(a, b);
    EXPECT_LT(b, c);
}

TEST(ModelPlaneLaw, InterlockingAndCriticalStateAtHandPoints) {
    // e_c = 0.8 - 0.05 log10(20 kPa / 10 kPa) = 0.78494850
    const double ec = critical_void_ratio(0.8, 0.05, 2e4, 1e4, true);
    EXPECT_NEAR(ec, 0.8 - 0.05 * 0.30102999566398, 1e-14);
    EXPECT_NEAR(critical_void_ratio(0.8, 0.05, 2e4, 1e4, false), 0.8 - 0.05 * std::log(2.0), 1e-14);
    // tan(phi_p) = (e_c / e)^m tan(phi_mu): e = e_c gives phi_mu; dense (e < e_c) gives more
    EXPECT_NEAR(peak_friction_tan(ec, ec, 2.0, 0.5), 0.5, 1e-15);
    EXPECT_NEAR(peak_friction_tan(0.75, 0.6, 2.0, 0.5), 0.5 * 1.5625, 1e-14);
    EXPECT_LT(peak_friction_tan(0.6, 0.75, 0.5, 0.5), 0.5); // loose: softer
}

TEST(ModelPlaneLaw, PlasticSlidingNeverExceedsTheYieldSurface) {
    PlaneConstants pc;
    pc.kn0 = 3e5;
    pc.kt0 = 1.5e5;
    pc.kp0 = 250;
    pc.tan_phi0 = std::tan(deg_to_rad(27));
    pc.force_floor = 1e-9;
    const double tanp = 0.7, l = 4.5e-5;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    PlaneState s;
    s.force = Vec3(3e-5, 0, 0);
    int plastic = 0, elastic = 0;
    for (int k = 0; k < 5000; ++k) {
        // wandering force path: loading, unloading, reversals, near and beyond tan(phi_p)
        Vec3 f = s.force + Vec3(2e-6 * u(rng), 4e-6 * u(rng), 4e-6 * u(rng));
        f[0] = std::clamp(f[0], 1e-5, 6e-5);
        const double shear = std::hypot(f[1], f[2]);
        if (shear > 0.9 * tanp * f[0]) f.tail<2>() *= 0.9 * tanp * f[0] / shear;
        const PlaneState n = update_plane(pc, s, f, l, tanp);
        const double kappa = hardening_kappa(pc.kp0, tanp, n.slip, n.force[0]);
        EXPECT_LE(yield_function(std::hypot(n.force[1], n.force[2]), n.force[0], kappa),
                  1e-12 * n.force[0]);
        EXPECT_GE(n.slip, s.slip); // Dp never decreases
        (n.loading ? plastic : elastic)++;
        s = n;
    }
    EXPECT_GT(plastic, 20);
    EXPECT_GT(elastic, 100);
}

TEST(ModelPlaneLaw, TangentAndComplianceMatchTheUpdate) {
    PlaneConstants pc;
    pc.kn0 = 3e5;
    pc.kt0 = 1.5e5;
    pc.exponent = 0.0; // constant K^e so that the finite difference is clean
    pc.kp0 = 250;
    pc.tan_phi0 = 0.4;
    const double tanp = 0.7, l = 4.5e-5;
    PlaneState s;
    s.force = Vec3(3e-5, 0, 0);
    s = update_plane(pc, s, Vec3(3e-5, 1.0e-5, 0.4e-5), l, tanp); // on the yield surface
    ASSERT_TRUE(s.loading);
    const Mat3 c = elastoplastic_compliance(pc, s, l, tanp);
    const Vec3 df(1e-10, 2e-10, 1e-10); // a loading increment
    const PlaneState n = update_plane(pc, s, s.force + df, l, tanp);
    ASSERT_TRUE(n.loading);
    const Vec3 dd = n.displacement() - s.displacement();
    EXPECT_LT((dd - c * df).norm(), 1e-4 * dd.norm());
    const Mat3 k = elastoplastic_tangent(pc, s, l, tanp);
    EXPECT_LT((k * c - Mat3::Identity()).norm(), 1e-9);
}

TEST(ModelCapillaryForce, FmaxContinuousWithMaximumAtS0) {
    const double f0 = 1.8e-4, s0 = 0.01;
    EXPECT_DOUBLE_EQ(capillary_fmax(f0, s0, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(capillary_fmax(f0, s0, 1.0), 0.0);
    EXPECT_NEAR(capillary_fmax(f0, s0, s0), f0, 1e-18);
    EXPECT_NEAR(capillary_fmax(f0, s0, s0 * (1 + 1e-9)), f0, 2e-9 * f0); // continuous
    EXPECT_NEAR(capillary_fmax(f0, s0, s0 * (1 - 1e-9)), f0, 2e-9 * f0);
    double best = 0, at = 0;
    for (int i = 1; i < 100000; ++i) {
        const double sr = i / 100000.0, v = capillary_fmax(f0, s0, sr);
        EXPECT_GE(v, 0.0);
        if (v > best) {
            best = v;
            at = sr;
        }
    }
    EXPECT_NEAR(at, s0, 1e-5);
    // Sr = 0.2: F_0 * 0.01 * 0.8 / (0.2 * 0.99)
    EXPECT_NEAR(capillary_fmax(f0, s0, 0.2), f0 * 0.008 / 0.198, 1e-18);
    // gap decay: D = l - 2R = R gives exp(-c)
    EXPECT_NEAR(plane_capillary_force(1.0, 4.0, 3e-5, 1e-5), std::exp(-4.0), 1e-15);
    EXPECT_DOUBLE_EQ(plane_capillary_force(1.0, 4.0, 1.9e-5, 1e-5), 1.0); // touching
}
