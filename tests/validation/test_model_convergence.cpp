// The triaxial result converges at the order of the scheme when the increment is refined
// (spec section 3: under 1 % in deviator at 15 % axial strain), dry and wet, and the default
// set has a dense-sand peak.
#include "model/loading_path.hpp"
#include "support/model_fixtures.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::model;

namespace {
TestSummary run(bool wet, double inc) {
    ModelConfig cfg = test::model_test_config();
    cfg.wet = wet;
    cfg.strain_increment = inc;
    return run_test(cfg).summary;
}

/// Observed order of convergence from three results at increments h, h/2, h/4 (Richardson):
/// with q(h) = q* + C h^p, (q(h) - q(h/2)) / (q(h/2) - q(h/4)) = 2^p.
double observed_order(double q1, double q2, double q3) {
    return std::log(std::abs(q1 - q2) / std::abs(q2 - q3)) / std::log(2.0);
}
} // namespace

// The scheme is first order in the strain increment: the plane law is exact on the yield
// surface and second order in its elastic part (mid-increment stiffness), but each increment
// uses the fabric, capillary forces and tan(phi_p) of the committed state (explicit update,
// model/assembly.hpp), an O(h) error per unit strain. Measured at h = 2e-4, 1e-4, 5e-5 (dry;
// wet): q_final 32184.92, 32188.11, 32189.72 Pa (40846.06, 40849.86, 40851.77), order 0.985
// (0.985); eps_vol_final order 0.993 (0.994); q_peak order 0.88 (0.96): the peak also moves
// on the increment grid (eps at the peak 2.84 %), which makes it converge less regularly. At
// 8e-4 the error is not yet asymptotic (ratio 5 instead of 2), hence the three smaller steps.
// Bands: 0.9-1.1 for the end values and 0.7-1.3 for the peak hold the measured orders with
// room for the next-order terms; a scheme of order 2, or one that stops converging (an inner
// solve too loose: order 0), falls outside.
TEST(ModelConvergence, FirstOrderInTheStrainIncrement) {
    for (bool wet : {false, true}) {
        const TestSummary a = run(wet, 2e-4), b = run(wet, 1e-4), c = run(wet, 5e-5);
        EXPECT_NEAR(observed_order(a.q_final, b.q_final, c.q_final), 1.0, 0.1) << wet;
        EXPECT_NEAR(observed_order(a.eps_vol_final, b.eps_vol_final, c.eps_vol_final), 1.0, 0.1)
            << wet;
        EXPECT_NEAR(observed_order(a.q_peak, b.q_peak, c.q_peak), 1.0, 0.3) << wet;
        // The error of the default increment (1e-4), extrapolated at first order, q* - q(h) =
        // q(h/2) - q(h): q_final 1.61 Pa of 32190 (5.0e-5) dry, 1.92 Pa of 40852 (4.7e-5) wet;
        // q_peak 0.66 Pa of 42371 (1.6e-5), 1.08 Pa of 51437 (2.1e-5); eps_vol 1.9e-5 (of
        // 0.054) both. About twice those bound them (1e-4, 5e-5, 4e-5): a hundred times inside
        // the spec's 1 %, which the old halving check used as its tolerance.
        EXPECT_LT(std::abs(c.q_final - b.q_final), 1e-4 * std::abs(c.q_final)) << wet;
        EXPECT_LT(std::abs(c.q_peak - b.q_peak), 5e-5 * c.q_peak) << wet;
        EXPECT_LT(std::abs(c.eps_vol_final - b.eps_vol_final), 4e-5) << wet;
    }
}

TEST(ModelConvergence, DefaultSetGivesADenseSandPeak) {
    const TestSummary dry = run(false, 1e-4), wet = run(true, 1e-4);
    EXPECT_GT(dry.eps_axial_at_q_peak, 0.015);
    EXPECT_LT(dry.eps_axial_at_q_peak, 0.045);
    EXPECT_LT(dry.q_final, 0.95 * dry.q_peak); // softening
    EXPECT_LT(dry.eps_vol_final, 0.0);         // dilatant
    EXPECT_GT(wet.q_peak, dry.q_peak);         // capillary strengthening (paper fig. 13)
}
