// Validation of the exact bridge against analytic limits and a published criterion.
#include "capillary/closed_form.hpp"
#include "capillary/laplace_young_solver.hpp"
#include "core/math.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::capillary;

// Small bridges between equal touching spheres: F -> 2 pi gamma R cos(theta) (Derjaguin; e.g.
// Israelachvili, Intermolecular and Surface Forces, ch. 17). The approach is ~ 1 - c d1 with
// d1 ~ sqrt(2/s): at s = 1e5 (d1 ~ 0.005) the deficit is below 0.5 %, and it must shrink
// monotonically with the bridge.
TEST(BridgeLimits, TinyBridgeForceIsTwoPiGammaRCosTheta) {
    for (double theta_deg : {0.0, 30.0, 60.0}) {
        const double theta = deg_to_rad(theta_deg);
        double prev = 1;
        for (double s : {1e2, 1e3, 1e4, 1e5}) {
            const ProfileSolution p = LaplaceYoungSolver({1.0, s, theta}).at_gap(0.0);
            ASSERT_TRUE(p.valid) << theta_deg << " " << s;
            const double deficit = 1 - p.force / (2 * pi * std::cos(theta));
            EXPECT_GT(deficit, 0);
            EXPECT_LT(deficit, prev);
            prev = deficit;
        }
        EXPECT_LT(prev, 5e-3) << theta_deg;
    }
}

// Constant-volume rupture grows with the volume and agrees with Lian et al. (1993)
// D_rup = (1 + theta/2) V^(1/3); they report a few per cent for small volumes, we allow 5 % for
// V/R^3 <= 0.1 and theta <= 20 deg (measured worst: 4.8 %).
TEST(BridgeLimits, RuptureGrowsWithVolumeAndMatchesLian) {
    for (double theta : {0.0, deg_to_rad(20)}) {
        double prev = 0;
        for (double v : {1e-4, 1e-3, 1e-2, 3e-2, 1e-1}) {
            const VolumeControlled s = solve_volume_controlled(1.0, theta, v, 0.0);
            ASSERT_TRUE(s.valid);
            EXPECT_GT(s.rupture_gap, prev);
            prev = s.rupture_gap;
            EXPECT_NEAR(lian_rupture_distance(v, theta) / s.rupture_gap, 1.0, 0.05)
                << "V=" << v << " theta=" << theta;
        }
    }
}

// Under suction control the rupture gap is far smaller than Lian's formula for the contact
// volume (spec section 3): Lian's criterion must not be used there.
TEST(BridgeLimits, SuctionRuptureFarBelowLianOfContactVolume) {
    const LaplaceYoungSolver solver({1.0, 2.7, 0.0});
    const double v0 = solver.at_gap(0.0).volume;
    EXPECT_LT(solver.rupture().gap, 0.8 * lian_rupture_distance(v0, 0.0));
}

// The toroidal approximation converges to the exact bridge for small filling angles (its error
// is O(d1^2) in the force at contact).
TEST(BridgeLimits, ToroidalApproachesExactForSmallBridges) {
    double prev = 1;
    for (double s : {10.0, 100.0, 1000.0}) {
        const double fe = LaplaceYoungSolver({1.0, s, 0.0}).at_gap(0.0).force;
        const double ft = toroidal_at_suction(0.0, s, 0.0).force;
        const double e = std::fabs(ft / fe - 1);
        EXPECT_LT(e, prev);
        prev = e;
    }
    EXPECT_LT(prev, 0.01);
}
