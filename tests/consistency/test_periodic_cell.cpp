// The periodic cell (boundary.kind = "periodic"): the neighbour search across the boundary
// against every image, the pairs that reach across it against the same pairs inside, the
// sample's stress against the servo's target and against another choice of images, and 1 and
// 2 threads bitwise.
#include "analysis/stress.hpp"
#include "capillary/capillary_pass.hpp"
#include "core/rng.hpp"
#include "io/dem_scenario.hpp"
#include "io/run_state.hpp"
#include "neighbor/periodic_pairs.hpp"
#include "run/dem_runner.hpp"
#include "support/dem_fixtures.hpp"
#include "support/run_fixtures.hpp"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <omp.h>
#include <stdexcept>
#include <string>

using namespace pendular;
using namespace pendular::capillary;
using namespace pendular::core;
using namespace pendular::neighbor;
using namespace pendular::run;

namespace {

// A tilted cell, spheres scattered over it and beyond it (positions are never wrapped): the
// grid search finds the pairs and images that testing the 27 nearest images of every pair
// finds.
TEST(PeriodicCell, NeighbourSearchEqualsEveryImage) {
    Mat3 h;
    h << 1.0, 0.23, -0.17, 0.0, 0.9, 0.31, 0.0, 0.0, 1.1;
    const Vec3 origin(0.1, -0.2, 0.3);
    Rng rng(3);
    std::vector<Vec3> x;
    std::vector<double> r;
    for (int k = 0; k < 600; ++k) {
        const Vec3 s(rng.uniform(-0.3, 1.3), rng.uniform(-0.3, 1.3), rng.uniform(-0.3, 1.3));
        x.push_back(origin + h * s);
        r.push_back(rng.uniform(0.02, 0.05));
    }
    std::vector<std::uint32_t> gi, gj, gc, bi, bj, bc;
    std::vector<std::array<std::int32_t, 3>> gn, bn;
    periodic_pairs_within(x, r, 0.03, h, origin, gi, gj, gc, gn);
    periodic_pairs_brute_force(x, r, 0.03, h, origin, bi, bj, bc, bn);
    ASSERT_GT(gi.size(), 500u);
    ASSERT_GT(gc.size(), 100u) << "the cloud must reach across the boundary";
    EXPECT_EQ(gi, bi);
    EXPECT_EQ(gj, bj);
    EXPECT_EQ(gc, bc);
    EXPECT_EQ(gn, bn);
}

// Two spheres that touch across the boundary and carry a bridge drift across it together
// while sliding on each other; the same pair at the centre of the cell does the same. Both
// must keep their contact, shear spring and bridge through every rebuild, with the same
// forces: only the rounding of positions of another size differs (measured about 1e-12 of
// the forces; a lost history or a wrong image would be an error of order one).
TEST(PeriodicCell, APairAcrossTheBoundaryKeepsItsContactAndBridge) {
    const double r = 5e-5, box = 5.0 * r; // the cell is [-box, box]^3
    const auto pair = [&](const Vec3& xi) {
        Simulation sim = test::empty_simulation(io::default_dem_config().contact, box);
        sim.walls.cell.on = true;
        sim.neighbors.set_skin(0.05 * r);
        Vec3 xj = xi + Vec3(2.0 * r - 1e-5 * r, 0.0, 0.0);
        for (int a = 0; a < 3; ++a) // into the cell: reached through its image
            if (xj[a] > box) xj[a] -= 2.0 * box;
        sim.particles.add(xi, r);
        sim.particles.add(xj, r);
        for (auto& v : sim.particles.v) v = Vec3(5.0, 0.0, 0.0);
        sim.particles.v[1] += Vec3(0.0, 0.01, 0.0);
        CapillaryPassSpec spec;
        spec.mode = "suction";
        spec.law.suction = 1e4;
        spec.law.r_min = spec.law.r_max = r;
        sim.extra_passes.push_back(make_capillary_pass(spec));
        sim.dt = 1e-8;
        sim.refresh_neighbors();
        sim.compute_forces(); // the bridge forms at the contact
        return sim;
    };
    Simulation across = pair(Vec3(box - 0.5 * r, 0.0, 0.0));
    Simulation inside = pair(Vec3(-r, 0.0, 0.0));
    ASSERT_EQ(across.pairs.size(), 1u);
    ASSERT_EQ(across.pairs.cross_pair.size(), 1u) << "the pair must start across the boundary";
    ASSERT_EQ(inside.pairs.cross_pair.size(), 0u);
    bool crossed = false;
    for (int s = 0; s < 3000; ++s) {
        across.advance();
        inside.advance();
        crossed = crossed || across.particles.x[0][0] > box;
        across.update_diagnostics();
        inside.update_diagnostics();
        ASSERT_EQ(across.pairs.size(), 1u) << "step " << s;
        ASSERT_EQ(across.pairs.bridge[0], 1) << "step " << s;
        ASSERT_EQ(inside.pairs.bridge[0], 1) << "step " << s;
        const double scale = inside.particles.f[1].norm() + inside.pairs.f_cap[0];
        EXPECT_LE((across.particles.f[1] - inside.particles.f[1]).norm(), 1e-9 * scale)
            << "step " << s;
        // The spring swings through zero as the spheres rock: measured on the forces' scale.
        EXPECT_LE((across.pairs.shear[0] - inside.pairs.shear[0]).norm(), 1e-9 * scale)
            << "step " << s;
    }
    EXPECT_TRUE(crossed) << "sphere 0 must cross the boundary";
    EXPECT_GT(across.neighbors.rebuilds(), 20);
    EXPECT_GT(inside.pairs.shear[0].norm(), 0.0) << "the spheres must slide";
    EXPECT_LT(across.pairs.gap[0], 0.0) << "still in contact";
}

// A cell too thin for the interaction range is refused with the width and the range.
TEST(PeriodicCell, ACellThinnerThanTwiceTheRangeIsRefused) {
    const double r = 1e-4;
    Simulation sim = test::empty_simulation(io::default_dem_config().contact, 1.9 * r);
    sim.walls.cell.on = true;
    sim.particles.add(Vec3(0, 0, 0), r);
    sim.particles.add(Vec3(1.5 * r, 0, 0), r);
    sim.dt = 1e-8;
    sim.refresh_neighbors();
    try {
        sim.compute_forces();
        FAIL() << "a cell 3.8 r wide must be refused";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("width across x"), std::string::npos) << e.what();
    }
}

const char* scenario = R"(
[sample]
spheres = 250
seed = 4
[boundary]
kind = "periodic"
[capillary]
mode = "suction"
[numerics]
density_scaling = true
[output]
fabric_strains = []
checkpoint.every = 1000000000
)";

/// A periodic sample prepared (growth, friction, wetting, isotropic at 15 kPa) by a runner.
/// `summed` false: the step of separate passes, stored loads and the gather (the reference).
std::unique_ptr<DemRunner> prepared(const std::string& name, int threads,
                                    const std::string& extra = "", bool summed = true) {
    io::Parameters p(io::dem_fields());
    p.load_string(std::string(scenario) + extra);
    auto runner = std::make_unique<DemRunner>(p, test::fresh_dir("periodic", name),
                                              test::with_threads(threads));
    runner->simulation().sum_in_contact_pass = summed;
    runner->advance(4); // growth, friction, wetting, isotropic
    return runner;
}

// In equilibrium at the end of the isotropic stage, the sample's own Love-Weber stress (the
// contacts and the bridges over the cell's volume) is the servo's target within the stage's
// stress tolerance (1 %), on every axis.
TEST(PeriodicCell, LoveWeberStressEqualsTheServoTarget) {
    auto run = prepared("target", 2);
    Simulation& sim = run->simulation();
    sim.update_diagnostics();
    const auto s = analysis::love_weber_stress(sim);
    const Mat3 total = s.contact + s.capillary;
    long bridges = 0;
    for (auto b : sim.pairs.bridge) bridges += b;
    EXPECT_GT(bridges, 100) << "a wet sample";
    EXPECT_GT(sim.pairs.cross_pair.size(), 50u);
    EXPECT_EQ(sim.wall_contacts.size(), 0u) << "no walls to touch";
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(total(a, a), 1.5e4, 0.01 * 1.5e4) << "axis " << a;
}

// The same sample with some spheres moved to other images (x + H m, v + dH/dt m): the pairs
// they form cross the boundary where they did not, and the reverse. Under a prescribed
// shear and the triaxial stage, the stress and the cell's shape stay those of the first
// choice to within the rounding that the other positions bring, grown over 300 steps and 3
// rebuilds (measured 2e-11 of the stress; an image velocity out of step with the spheres'
// mean flow gave 1e-4 after one step). Past about 700 steps the run's chaos takes over.
TEST(PeriodicCell, ShearedSampleGivesTheSameStressFromEitherImages) {
    const std::string with_shear =
        std::string(scenario).replace(std::string(scenario).find("kind = \"periodic\""), 17,
                                      "kind = \"periodic\"\nshear_rate_xy = 0.3");
    const auto make = [&](const std::string& name) {
        io::Parameters p(io::dem_fields());
        p.load_string(with_shear);
        auto runner = std::make_unique<DemRunner>(p, test::fresh_dir("periodic", name),
                                                  test::with_threads(2));
        runner->advance(4);
        return runner;
    };
    auto a = make("images-a");
    auto b = make("images-b");
    Simulation& sb = b->simulation();
    const Mat3 h = sb.walls.cell_matrix(), rate = sb.walls.cell.flow_rate;
    Rng rng(9);
    std::size_t moved = 0;
    for (std::size_t i = 0; i < sb.particles.size(); ++i) {
        if (rng.uniform() < 0.5) continue;
        const Vec3 m(std::floor(rng.uniform(-1, 2)), std::floor(rng.uniform(-1, 2)),
                     std::floor(rng.uniform(-1, 2)));
        sb.particles.x[i] += h * m;
        sb.particles.v[i] += rate * m;
        moved += m != Vec3::Zero();
    }
    ASSERT_GT(moved, 80u);
    sb.neighbors.invalidate();
    const long rebuilds = a->simulation().neighbors.rebuilds();
    a->advance(SIZE_MAX, 300);
    b->advance(SIZE_MAX, 300);
    Simulation& sa = a->simulation();
    ASSERT_EQ(sa.step, sb.step);
    EXPECT_GT(std::abs(sa.walls.cell.tilt[0]), 0.0) << "the cell must shear";
    sa.update_diagnostics();
    sb.update_diagnostics();
    const auto ta = analysis::love_weber_stress(sa), tb = analysis::love_weber_stress(sb);
    const Mat3 da = ta.contact + ta.capillary, db = tb.contact + tb.capillary;
    EXPECT_LE((da - db).norm(), 1e-9 * da.norm());
    EXPECT_GT(sb.pairs.cross_pair.size(), 2 * sa.pairs.cross_pair.size())
        << "the other images must cross the boundary elsewhere";
    EXPECT_GE(sa.neighbors.rebuilds() - rebuilds, 2);
    for (int k = 0; k < 6; ++k)
        EXPECT_NEAR(sa.walls.position[k], sb.walls.position[k], 1e-13 * sa.walls.length(k / 2));
    EXPECT_NEAR(sa.walls.cell.tilt[0], sb.walls.cell.tilt[0], 1e-13 * sa.walls.length(0));
}

// 1 and 2 threads: the same bits (preparation and a few thousand triaxial steps).
TEST(PeriodicCell, OneAndTwoThreadsBitwiseIdentical) {
    auto one = prepared("threads-1", 1);
    auto two = prepared("threads-2", 2);
    one->advance(SIZE_MAX, 2000);
    two->advance(SIZE_MAX, 2000);
    EXPECT_EQ(io::state_hash(one->simulation()), io::state_hash(two->simulation()));
    EXPECT_EQ(one->simulation().walls.force, two->simulation().walls.force);
    EXPECT_EQ(one->simulation().step, two->simulation().step);
}

// The step summed in the contact pass (the cell's load terms added up in its blocks, the
// change of mean flow in its region) against the separate passes with stored loads, the
// gather and the loads summed from the table: the same bits, dry and wet.
TEST(PeriodicCell, SummedStepEqualsSeparatePasses) {
    for (const char* mode : {"suction", "dry"}) {
        std::string text = std::string(scenario);
        text.replace(text.find("mode = \"suction\""), 16, std::string("mode = \"") + mode + "\"");
        io::Parameters p(io::dem_fields());
        p.load_string(text);
        std::unique_ptr<DemRunner> runs[2];
        for (int k = 0; k < 2; ++k) {
            runs[k] = std::make_unique<DemRunner>(
                p, test::fresh_dir("periodic", std::string("summed-") + mode + char('0' + k)),
                test::with_threads(k == 0 ? 2 : 1));
            runs[k]->simulation().sum_in_contact_pass = k == 0;
            runs[k]->advance(SIZE_MAX, 20000);
        }
        const Simulation &a = runs[0]->simulation(), &b = runs[1]->simulation();
        EXPECT_EQ(a.step, b.step) << mode;
        EXPECT_EQ(io::state_hash(a), io::state_hash(b)) << mode;
        EXPECT_EQ(a.walls.force, b.walls.force) << mode;
        EXPECT_EQ(a.walls.stiffness, b.walls.stiffness) << mode;
        EXPECT_GT(a.pairs.cross_pair.size(), 50u) << mode;
        long bridges = 0;
        for (auto bridge : a.pairs.bridge) bridges += bridge;
        if (std::string(mode) == "suction") {
            EXPECT_GT(bridges, 100);
        }
        EXPECT_EQ(runs[0]->stage_name(), "triaxial") << mode;
    }
}

} // namespace
