// The adaptive strain rate (drivers/strain_rate_control.hpp): its response to one check, its
// bounds, and, in closed loop on a toy packing whose unbalanced force is proportional to the
// rate, that it settles inside its band and comes back into it after a sudden softening. The
// DEM test: Triaxial.AdaptiveRateHoldsUnbalancedForceLow*.
#include "drivers/strain_rate_control.hpp"

#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::drivers;
using A = AdaptiveStrainRate;

namespace {
constexpr double tol = 0.01, ceiling = 5.0;
double next(double rate, double unbalanced) {
    return A::next(rate, unbalanced, tol, ceiling);
}
} // namespace

TEST(AdaptiveStrainRate, HoldsInsideTheBand) {
    for (double u : {0.3, 0.4, 0.5}) EXPECT_DOUBLE_EQ(next(1.0, u * tol), 1.0) << u;
}

TEST(AdaptiveStrainRate, BrakesAboveHalfTheTolerance) {
    EXPECT_DOUBLE_EQ(next(1.0, 0.6 * tol), A::cut);
    EXPECT_DOUBLE_EQ(next(1.0, 0.8 * tol), A::hard_cut);
    EXPECT_DOUBLE_EQ(next(1.0, 3.0 * tol), A::hard_cut);
}

TEST(AdaptiveStrainRate, RaisesBelowTheBand) {
    EXPECT_DOUBLE_EQ(next(1.0, 0.2 * tol), A::raise);
    EXPECT_DOUBLE_EQ(next(1.0, 0.0), A::raise);
}

TEST(AdaptiveStrainRate, StaysWithinFloorAndCeiling) {
    EXPECT_DOUBLE_EQ(next(ceiling, 0.0), ceiling);
    const double floor = A::floor_ratio * ceiling;
    EXPECT_DOUBLE_EQ(next(floor, 10.0 * tol), floor);
    EXPECT_DOUBLE_EQ(next(100.0, 0.4 * tol), ceiling); // a rate above the ceiling is clamped
}

TEST(AdaptiveStrainRate, ClosedLoopSettlesAndRecoversFromASoftening) {
    // Toy packing: unbalanced = gain * rate. From a slow start the control must settle inside
    // its band; when the packing suddenly softens (the unbalanced force per unit rate doubles,
    // as in a slip event) it must bring it back into the band within two checks, not leave it
    // near the tolerance (the former band [0.4, 0.7] held it at 0.59 of the tolerance).
    double gain = tol / 3.0; // the tolerance is reached at 3 1/s
    double rate = 0.05 * ceiling, u = 0.0;
    for (int k = 0; k < 200; ++k) {
        u = gain * rate / tol;
        rate = next(rate, u * tol);
    }
    EXPECT_GE(u, A::raise_below);
    EXPECT_LE(u, A::brake_above);
    gain *= 2.0;
    for (int k = 0; k < 2; ++k) rate = next(rate, gain * rate);
    u = gain * rate / tol;
    EXPECT_GE(u, A::raise_below * A::cut);
    EXPECT_LE(u, A::brake_above) << "back in the band";
}
