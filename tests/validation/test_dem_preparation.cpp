// Sample preparation: radius growth and the servo hold reach the target stress in
// equilibrium; in that state the wall stress equals the Love-Weber contact stress.
#include "analysis/record.hpp"
#include "drivers/equilibrium.hpp"
#include "drivers/stages.hpp"
#include "io/dem_scenario.hpp"
#include "run/experiment.hpp"

#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::drivers;
using namespace pendular::analysis;
using namespace pendular::io;
using namespace pendular::run;

namespace {
struct Prepared {
    Simulation sim;
    double unbalanced;
};
Prepared prepare(std::size_t spheres) {
    DemConfig c = io::default_dem_config();
    c.capillary_mode = "dry"; // the configuration this test was written for
    c.cloud.spheres = spheres;
    c.final_axial_strain = 0.01;
    Simulation sim = build_simulation(c);
    Protocol full = build_protocol(c);
    full.run(sim, make_run_control(c), 2); // growth and friction switch only
    return {std::move(sim), 0.0};
}
} // namespace

TEST(Preparation, ReachesTargetStressInEquilibriumAndWallEqualsLoveWeber) {
    Prepared p = prepare(300);
    Simulation& sim = p.sim;
    const double u = unbalanced_force(sim);
    EXPECT_LT(u, 0.01);
    for (int k = 0; k < WallSet::count; ++k)
        EXPECT_NEAR(sim.walls.stress(k), 1.5e4, 0.01 * 1.5e4) << "wall " << k;
    const Record r = make_record(sim, "friction", 0, 0, u);
    // Equilibrium (unbalanced < 1 %) bounds the difference between the boundary and the
    // volume-averaged stress: 1 % per axis (spec section 5).
    for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(r.love.contact(a, a), r.wall[a], 0.01 * r.wall[a]) << "axis " << a;
    EXPECT_LT(r.additivity_error, 0.01);
    // A dense packing: porosity in the range expected for a small walled sample.
    EXPECT_GT(r.state.porosity, 0.33);
    EXPECT_LT(r.state.porosity, 0.47);
    // The sphere-sphere part alone misses the wall layer.
    EXPECT_LT(r.love.contact_pairs(1, 1), r.love.contact(1, 1));
}
