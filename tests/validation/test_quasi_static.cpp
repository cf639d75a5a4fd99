// Quasi-static control of the triaxial stage (spec section 4, step 5): the adaptive strain rate
// (drivers/strain_rate_control.hpp) holds the unbalanced force in the lower half of its
// tolerance at the equilibrium checks of the shearing, dry and wet, on a small sample sheared
// through its peak: median at most 0.4 of the tolerance, nine checks in ten below 0.6 of it.
//
// Not asserted: that every check stays below the tolerance. Slip events lift the unbalanced
// force for a few hundred steps whatever the rate (at 250 spheres to 2.5 times the tolerance
// with the walls at the floor rate, I = 1e-6; at 10 000 spheres to about 1.1 times it), so no
// rate control can promise that; it can keep a margin for them, which is what is checked
// (docs/decisions/adaptive-strain-rate.md). The former control (band [0.4, 0.7], braking hard
// only above the tolerance) fails on this dry sample: median 0.42, 90th percentile 0.74.
#include "drivers/axial_loading.hpp"
#include "drivers/equilibrium.hpp"
#include "io/dem_scenario.hpp"
#include "run/experiment.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <omp.h>
#include <vector>

using namespace pendular;
using namespace pendular::drivers;
using namespace pendular::io;
using namespace pendular::run;

namespace {
void expect_quasi_static(const std::string& mode) {
    omp_set_num_threads(1); // 250 spheres: a second thread only adds synchronisation
    DemConfig c = io::default_dem_config();
    c.cloud.spheres = 250;
    c.cloud.seed = 11;
    c.capillary_mode = mode;
    c.density_scaling = true;
    c.final_axial_strain = 0.04;
    Simulation sim = build_simulation(c);
    Protocol protocol = build_protocol(c);
    RunControl rc = make_run_control(c);
    rc.record_every = rc.check_every; // a record after every check: the checks' unbalanced force
    std::vector<double> shear;
    rc.on_record = [&](const Simulation& s, const Stage& stage, bool) {
        if (stage.kind() == StageKind::triaxial) shear.push_back(unbalanced_force(s));
    };
    protocol.run(sim, rc);
    const auto* triaxial = dynamic_cast<const AxialLoading*>(protocol.stages().back().get());
    ASSERT_NE(triaxial, nullptr);
    ASSERT_GT(shear.size(), 1000u);
    std::sort(shear.begin(), shear.end());
    const double tol = c.unbalanced_tolerance;
    const double median = shear[shear.size() / 2] / tol, p90 = shear[shear.size() * 9 / 10] / tol;
    EXPECT_LE(median, 0.4) << "p90 " << p90;
    EXPECT_GT(median, 0.15) << "needlessly slow";
    EXPECT_LT(p90, 0.6) << "median " << median;
    // The control did work: the rate moved over a decade at least.
    EXPECT_GT(triaxial->rate_max_used(), 10.0 * triaxial->rate_min_used());
}
} // namespace

TEST(Triaxial, AdaptiveRateHoldsUnbalancedForceLowDry) {
    expect_quasi_static("dry");
}
TEST(Triaxial, AdaptiveRateHoldsUnbalancedForceLowWet) {
    expect_quasi_static("suction");
}
