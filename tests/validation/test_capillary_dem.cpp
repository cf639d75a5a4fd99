// The capillary law inside the DEM (spec section 3): pull-off of a pair at constant suction,
// volume conservation under volume control, Sr of a hand-built configuration, additivity
// wall = contact + capillary on a wet sample in equilibrium, pendular-range errors.
#include "analysis/record.hpp"
#include "capillary/capillary_pass.hpp"
#include "capillary/laplace_young_solver.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "drivers/equilibrium.hpp"
#include "io/dem_scenario.hpp"
#include "run/experiment.hpp"
#include "support/dem_fixtures.hpp"

#include <chrono>
#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::contact;
using namespace pendular::drivers;
using namespace pendular::analysis;
using namespace pendular::io;
using namespace pendular::run;
using namespace pendular::capillary;

namespace {
constexpr double r1 = 2e-5, r2 = 3e-5;

BridgeLawSpec law_spec() {
    BridgeLawSpec s;
    s.suction = 1e4;
    s.r_min = r1;
    s.r_max = r2;
    return s;
}

/// Two spheres on the x axis; sphere 1 placed at surface gap `gap` from sphere 0.
struct Pair {
    Simulation sim = test::empty_simulation();
    BridgePass* pass = nullptr;
    explicit Pair(const std::string& mode) {
        sim.particles.add(Vec3(0, 0, 0), r1);
        sim.particles.add(Vec3(r1 + r2 - 1e-9, 0, 0), r2);
        CapillaryPassSpec spec;
        spec.mode = mode;
        spec.law = law_spec();
        auto p = make_capillary_pass(spec);
        pass = p.get();
        sim.extra_passes.push_back(std::move(p));
        sim.dt = 1e-9;
        sim.refresh_neighbors();
    }
    void at_gap(double gap) {
        sim.particles.x[1] = Vec3(r1 + r2 + gap, 0, 0);
        sim.compute_forces();
    }
    double f_cap() const { return sim.pairs.size() ? sim.pairs.f_cap[0] : 0.0; }
    bool bridged() const { return sim.pairs.size() && sim.pairs.bridge[0]; }
};
} // namespace

// Force follows the law's curve on the way out, the bridge breaks just past D_rupture, does
// not re-form while the spheres are apart, and re-forms on contact.
TEST(CapillaryDem, PullOffAtConstantSuction) {
    Pair pair("suction");
    SuctionBridgeLaw law(law_spec());
    const auto curve = law.prepare(r1, r2);
    const double rupture = SuctionBridgeLaw::rupture_gap(curve);
    pair.at_gap(-1e-9); // contact: bridge forms
    ASSERT_TRUE(pair.bridged());
    EXPECT_NEAR(pair.f_cap(), SuctionBridgeLaw::eval(curve, 0.0).force, 1e-12);
    for (int k = 1; k <= 50; ++k) {
        const double gap = rupture * k / 50.0;
        pair.at_gap(gap);
        ASSERT_TRUE(pair.bridged()) << "gap " << gap;
        EXPECT_NEAR(pair.f_cap(), SuctionBridgeLaw::eval(curve, gap).force, 1e-12);
        // Attractive: the resultant on sphere 1 points back to sphere 0.
        EXPECT_LT(pair.sim.particles.f[1][0], 0.0);
    }
    pair.at_gap(rupture * 1.001);
    EXPECT_FALSE(pair.bridged());
    EXPECT_EQ(pair.f_cap(), 0.0);
    EXPECT_EQ(pair.sim.particles.f[1].norm(), 0.0);
    pair.at_gap(0.5 * rupture); // back within reach but not touching: no bridge
    EXPECT_FALSE(pair.bridged());
    pair.at_gap(-1e-9);
    EXPECT_TRUE(pair.bridged());
    EXPECT_EQ(pair.pass->created(), 2);
    EXPECT_EQ(pair.pass->ruptured(), 1);
    EXPECT_EQ(pair.pass->states_in_use(), 1u);
}

// Volume control: the bridge's volume is exactly its formation volume at every gap, and the
// force decreases with the gap.
TEST(CapillaryDem, VolumeControlledBridgeConservesWater) {
    Pair pair("volume");
    pair.at_gap(-1e-9);
    ASSERT_TRUE(pair.bridged());
    const double v0 = pair.sim.pairs.bridge_volume[0];
    SuctionBridgeLaw law(law_spec());
    EXPECT_DOUBLE_EQ(v0, SuctionBridgeLaw::eval(law.prepare(r1, r2), 0.0).volume);
    const double rupture = pair.sim.pairs.rupture_gap[0];
    double previous = pair.f_cap();
    for (int k = 1; k < 20; ++k) {
        pair.at_gap(rupture * k / 20.0);
        ASSERT_TRUE(pair.bridged());
        EXPECT_EQ(pair.sim.pairs.bridge_volume[0], v0);
        EXPECT_LT(pair.f_cap(), previous);
        previous = pair.f_cap();
    }
}

// Volume control across rupture. The pass's rupture gap is the volume law's: against a direct
// constant-volume Laplace-Young solve (the fold of the gap at the bridge's volume) it is within
// the volume table's measured rupture bound, the only approximation between the two. Moved
// across it, the bridge holds at the direct rupture gap minus that bound and is gone at the gap
// plus it, and its water leaves the sample's water volume: a second bridge (sphere 2 touching
// sphere 0 on the other side) keeps its own, so before = after + the lost bridge's volume.
// Measured: the table's rupture bound is 9.8e-5 (relative), the pass's gap 1.05102e-5 m is
// 5.1e-6 off the direct solve's; the band is the bound itself, no more.
TEST(CapillaryDem, VolumeControlledBridgeBreaksAtTheDirectRuptureGap) {
    Simulation sim = test::empty_simulation();
    sim.particles.add(Vec3(0, 0, 0), r1);
    sim.particles.add(Vec3(r1 + r2 - 1e-9, 0, 0), r2);
    sim.particles.add(Vec3(-(r1 + r2) + 1e-9, 0, 0), r2);
    CapillaryPassSpec spec;
    spec.mode = "volume";
    spec.law = law_spec();
    auto owned = make_capillary_pass(spec);
    BridgePass* pass = owned.get();
    sim.extra_passes.push_back(std::move(owned));
    sim.dt = 1e-9;
    sim.refresh_neighbors();
    sim.compute_forces(); // both pairs touch: two bridges form
    ASSERT_EQ(pass->created(), 2);
    const auto pair_of = [&](std::uint32_t j) {
        for (std::size_t c = 0; c < sim.pairs.size(); ++c)
            if (sim.pairs.i[c] == 0 && sim.pairs.j[c] == j) return c;
        ADD_FAILURE() << "no pair (0, " << j << ")";
        return std::size_t(0);
    };
    const auto water = [&] {
        sim.update_diagnostics();
        return sample_state(sim).water_volume;
    };
    const double v_moved = sim.pairs.bridge_volume[pair_of(1)];
    const double v_kept = sim.pairs.bridge_volume[pair_of(2)];
    ASSERT_GT(v_moved, 0.0);
    // The same law as the pass's (same spec: its table, loaded from this test's cache).
    const VolumeBridgeLaw law(law_spec());
    ASSERT_NE(law.table(), nullptr);
    const double bound = law.table()->error_bound().rupture;
    ASSERT_GT(bound, 0.0);
    const VolumeControlled direct =
        solve_volume_controlled(r2 / r1, 0.0, v_moved / (r1 * r1 * r1), 0.0);
    const double rupture = direct.rupture_gap * r1; // m
    EXPECT_LE(std::abs(sim.pairs.rupture_gap[pair_of(1)] / rupture - 1.0), bound)
        << "pass " << sim.pairs.rupture_gap[pair_of(1)] << " m, direct " << rupture << " m";
    const auto move_to = [&](double gap) {
        sim.particles.x[1] = Vec3(r1 + r2 + gap, 0, 0);
        sim.compute_forces();
    };
    // Just inside the band: the bridge holds with its formation volume.
    move_to(rupture * (1.0 - bound) * (1.0 - 1e-9));
    ASSERT_TRUE(sim.pairs.bridge[pair_of(1)]);
    EXPECT_GT(sim.pairs.f_cap[pair_of(1)], 0.0);
    const double before = water();
    EXPECT_DOUBLE_EQ(before, v_moved + v_kept);
    // Just past it: gone, with its force and its water.
    move_to(rupture * (1.0 + bound) * (1.0 + 1e-9));
    EXPECT_FALSE(sim.pairs.bridge[pair_of(1)]);
    EXPECT_EQ(sim.pairs.f_cap[pair_of(1)], 0.0);
    EXPECT_EQ(sim.pairs.bridge_volume[pair_of(1)], 0.0);
    EXPECT_EQ(pass->ruptured(), 1);
    EXPECT_EQ(pass->states_in_use(), 1u);
    const double after = water();
    ASSERT_TRUE(sim.pairs.bridge[pair_of(2)]);
    EXPECT_EQ(after, v_kept);
    EXPECT_DOUBLE_EQ(before, after + v_moved);
}

// Sr = Vw / (V - Vsolid) for two bridged spheres in a known box.
TEST(CapillaryDem, SaturationOfHandBuiltConfiguration) {
    Pair pair("suction");
    pair.at_gap(-1e-9);
    const SampleState s = sample_state(pair.sim);
    const double v_box = 8.0; // walls at +-1 m
    const double v_solid = 4.0 / 3.0 * pi * (r1 * r1 * r1 + r2 * r2 * r2);
    EXPECT_EQ(s.n_menisci, 1);
    EXPECT_DOUBLE_EQ(s.water_volume, pair.sim.pairs.bridge_volume[0]);
    EXPECT_DOUBLE_EQ(s.saturation, pair.sim.pairs.bridge_volume[0] / (v_box - v_solid));
}

// A wet sample in equilibrium: the boundary stress equals the sum of the Love-Weber contact
// and capillary stresses within 1 % on each axis (paper fig. 4).
TEST(CapillaryDem, WetSampleAdditivity) {
    DemConfig c = io::default_dem_config();
    c.cloud.spheres = 300;
    c.capillary_mode = "suction";
    Simulation sim = build_simulation(c);
    Protocol protocol = build_protocol(c);
    protocol.run(sim, make_run_control(c), 3); // growth, friction, wetting
    const Record r = make_record(sim, "wetting", 0, 0, unbalanced_force(sim));
    EXPECT_GT(r.state.n_menisci, 300);
    EXPECT_LT(r.love.capillary.trace(), 0.0); // tensile
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(r.love.contact(a, a) + r.love.capillary(a, a), r.wall[a], 0.01 * r.wall[a])
            << "axis " << a;
        EXPECT_NEAR(r.wall[a], 1.5e4, 0.01 * 1.5e4);
    }
}

TEST(CapillaryDem, SuctionOutsidePendularRangeIsRejected) {
    DemConfig c = io::default_dem_config();
    c.capillary_mode = "suction";
    c.suction = 50.0;
    try {
        (void)build_protocol(c);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_EQ(e.field(), "capillary.suction");
        EXPECT_NE(m.find("pendular range"), std::string::npos) << m;
        EXPECT_NE(m.find("allowed range"), std::string::npos) << m;
    }
    c.suction = 1e4; // the paper's value is inside
    EXPECT_NO_THROW((void)build_protocol(c));
}

// Found by the fuzzer (tests/fuzz): a tiny suction (4.9e-324 Pa, a valid number) took 15 s to
// refuse under the sanitizers: the search for the pendular range's lower end climbed from it by
// factors of 4, 570 steps of three exact bridge solves. The search starts at 1 Pa and stops at
// 1e-6 relative: the same range as from a suction just below it, in about 40 steps.
TEST(CapillaryDem, TinySuctionIsRefusedQuicklyWithTheSameRange) {
    DemConfig c = io::default_dem_config();
    c.capillary_mode = "suction";
    auto message = [&](double suction) {
        c.suction = suction;
        try {
            (void)build_protocol(c);
        } catch (const InputError& e) {
            const std::string m = e.what();
            return m.substr(m.find("allowed range"));
        }
        return std::string("accepted");
    };
    const auto t0 = std::chrono::steady_clock::now();
    const std::string tiny = message(4.9e-324);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(tiny, message(50.0));
    // 570 steps took 15 s under ASan and UBSan, 40 take under a second: 5 s leaves room for a
    // loaded machine and still fails the former search.
    EXPECT_LT(seconds, 5.0);
}

// Newton's third law for the capillary pass: in a random cluster of 20 bridged spheres, the
// capillary forces are equal and opposite pair by pair, so the resultant of all sphere forces
// and their total moment about the cluster's centre vanish to round-off, and no sphere gets a
// torque (the forces are central). Checked with the spheres apart (capillary forces only) and
// in contact (contact + capillary; a fresh contact has no shear spring, so no torque either).
TEST(CapillaryDem, ClusterForcesAreEqualAndOpposite) {
    Simulation sim = test::empty_simulation();
    // Each sphere touches (1 nm overlap) a random earlier one and overlaps no other.
    Rng rng(11);
    sim.particles.add(Vec3(0, 0, 0), r1);
    while (sim.particles.size() < 20) {
        const std::size_t parent = std::size_t(rng.uniform(0, double(sim.particles.size())));
        const double r = rng.uniform(r1, r2);
        Vec3 u(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        if (u.norm() < 0.1 || u.norm() > 1) continue;
        u.normalize();
        const Vec3 x = sim.particles.x[parent] + (sim.particles.radius[parent] + r - 1e-9) * u;
        bool free = true;
        for (std::size_t m = 0; m < sim.particles.size(); ++m)
            if (m != parent && (x - sim.particles.x[m]).norm() < sim.particles.radius[m] + r)
                free = false;
        if (free) sim.particles.add(x, r);
    }
    CapillaryPassSpec spec;
    spec.mode = "suction";
    spec.law = law_spec();
    sim.extra_passes.push_back(make_capillary_pass(spec));
    sim.dt = 1e-9;
    sim.refresh_neighbors();
    sim.compute_forces(); // bridges form at the contacts
    Vec3 centre = Vec3::Zero();
    for (const Vec3& x : sim.particles.x) centre += x / double(sim.particles.size());

    const auto check = [&](const char* state) {
        sim.update_diagnostics(); // the step summed its forces in the pass: store the loads
        const auto& p = sim.particles;
        const auto& t = sim.pairs;
        long bridges = 0;
        double scale = 0.0, moment_scale = 0.0; // sums of |pair force| and |x| |pair force|
        for (std::size_t c = 0; c < t.size(); ++c) {
            bridges += t.bridge[c];
            const double f = t.f_cap[c] + t.contact_force(c).norm();
            scale += f;
            moment_scale += f * (p.x[t.i[c]] - centre).norm();
        }
        ASSERT_GE(bridges, 19) << state; // at least the 19 parent-child contacts
        Vec3 resultant = Vec3::Zero(), moment = Vec3::Zero();
        for (std::size_t s = 0; s < p.size(); ++s) {
            resultant += p.f[s];
            moment += (p.x[s] - centre).cross(p.f[s]) + p.torque[s];
        }
        // Each pair force enters two sphere sums with opposite signs; only the rounding of
        // the sums remains: a few ulps of the sum of the pair forces (1e-14 relative).
        EXPECT_LE(resultant.norm(), 1e-14 * scale) << state;
        EXPECT_LE(moment.norm(), 1e-14 * moment_scale) << state;
    };

    check("in contact");
    // Apart: every surface gap opens (positions scaled by 1 + 1e-3 about the centre: gaps of
    // about 5e-8 m, well within the bridges' rupture distance, of order 1e-6 m).
    for (Vec3& x : sim.particles.x) x = centre + (1.0 + 1e-3) * (x - centre);
    sim.compute_forces();
    long touching = 0;
    for (std::size_t c = 0; c < sim.pairs.size(); ++c) touching += sim.pairs.gap[c] < 0.0;
    ASSERT_EQ(touching, 0);
    check("apart");
    long bridged = 0;
    for (auto b : sim.pairs.bridge) bridged += b;
    EXPECT_GE(bridged, 19) << "no bridge broke";
    for (std::size_t s = 0; s < sim.particles.size(); ++s)
        EXPECT_EQ(sim.particles.torque[s].norm(), 0.0) << "central forces: no torque";
}
