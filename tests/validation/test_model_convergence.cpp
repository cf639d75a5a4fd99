// The triaxial result converges when the increment is halved (spec section 3: under 1 % in
// deviator at 15 % axial strain), dry and wet, and the default set has a dense-sand peak.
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
} // namespace

TEST(ModelConvergence, StepHalvingChangesDeviatorByLessThanOnePercent) {
    for (bool wet : {false, true}) {
        const TestSummary a = run(wet, 1e-4), b = run(wet, 5e-5);
        EXPECT_LT(std::abs(a.q_final - b.q_final), 0.01 * std::abs(b.q_final)) << wet;
        EXPECT_LT(std::abs(a.q_peak - b.q_peak), 0.01 * b.q_peak) << wet;
        EXPECT_LT(std::abs(a.eps_vol_final - b.eps_vol_final), 0.01 * std::abs(b.eps_vol_final))
            << wet;
        // a 100 times coarser step is measurably different (first-order scheme, ~0.5 % in q
        // at 15 %): the test has a failing mode
        const TestSummary c = run(wet, 1e-2);
        EXPECT_GT(std::abs(c.q_final - b.q_final), 1e-3 * std::abs(b.q_final)) << wet;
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
