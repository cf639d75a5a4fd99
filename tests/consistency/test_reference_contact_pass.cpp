// The fast contact paths against the reference pass (contact/reference_contact_pass.hpp): on
// random dense clusters with random velocities, spins, tilted old normals and springs (a share
// of them past the Coulomb cap, so that slides and sticks share blocks), compute() with the
// gather and compute_summed() give the reference's normals, gaps, springs, forces and torques
// to 1e-12 of their scale, at 1 and 2 threads, for every registered law (Hertz-Mindlin with
// random previous overlaps, so that loading, unloading and new contacts share blocks). Every
// build runs this (native, portable scalar, AVX2, AVX-512 paths).
#include "contact/gather.hpp"
#include "contact/hertz_mindlin.hpp"
#include "contact/linear_coulomb.hpp"
#include "contact/reference_contact_pass.hpp"
#include "core/rng.hpp"
#include "io/dem_scenario.hpp"
#include "support/dem_fixtures.hpp"

#include <gtest/gtest.h>
#include <omp.h>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::contact;
using namespace pendular::drivers;

namespace {
/// The normal force of a touching pair at its current overlap (N).
template <class Law> double normal_force(const Law& law, double r1, double r2, double overlap) {
    PlainVec3 none{0.0, 0.0, 0.0};
    return law.elastic(r1, r2, overlap, overlap, none, none);
}

/// A cluster of `count` spheres (radius 15-30 um) in a cube sized for about six contacts per
/// sphere, random motion, and a random history on every touching pair: spring, tilted old
/// normal and, for a law that reads it, the previous step's overlap (from a new contact to
/// 1.5 times the current overlap).
template <class Law>
Simulation random_cluster(std::uint64_t seed, int count, const ContactParams& params,
                          const std::string& law_name, bool periodic = false) {
    Simulation sim = test::empty_simulation(params, 1.0, law_name);
    Rng rng(seed);
    const double side = 2e-4 * std::cbrt(count / 200.0);
    if (periodic) { // the cube as a cell, tilted and deforming: images move
        for (int a = 0; a < 3; ++a) {
            sim.walls.position[2 * a] = 0.0;
            sim.walls.position[2 * a + 1] = side;
            sim.walls.velocity[2 * a + 1] = 0.01 * (a + 1);
        }
        sim.walls.cell.on = true;
        sim.walls.cell.tilt = {0.1 * side, -0.05 * side, 0.08 * side};
        sim.walls.cell.shear_rate = {3.0, -2.0, 1.0};
        sim.walls.cell.flow_rate = sim.walls.cell_rate();
    }
    for (int k = 0; k < count; ++k)
        sim.particles.add(Vec3(rng.uniform(0, side), rng.uniform(0, side), rng.uniform(0, side)),
                          rng.uniform(1.5e-5, 3e-5));
    for (std::size_t i = 0; i < sim.particles.size(); ++i) {
        sim.particles.v[i] = Vec3(rng.normal(), rng.normal(), rng.normal()) * 1e-2;
        sim.particles.w[i] = Vec3(rng.normal(), rng.normal(), rng.normal()) * 300.0;
    }
    sim.dt = 2e-8;
    sim.refresh_neighbors();
    sim.compute_forces(); // the pair table and its geometry
    const Law law(params);
    ContactTable& t = sim.pairs;
    for (std::size_t c = 0; c < t.size(); ++c) {
        // The previous step's normal, tilted by up to 0.01 rad; a spring in its plane up to
        // twice the Coulomb cap of the current overlap.
        Vec3 n = t.normal[c] + 0.01 * Vec3(rng.normal(), rng.normal(), rng.normal());
        n.normalize();
        t.normal[c] = n;
        if (!(t.gap[c] < 0.0)) continue;
        const double r1 = sim.particles.radius[t.i[c]], r2 = sim.particles.radius[t.j[c]];
        const double cap = law.slip_limit(normal_force(law, r1, r2, -t.gap[c]));
        Vec3 s(rng.normal(), rng.normal(), rng.normal());
        s -= s.dot(n) * n;
        t.shear[c] = rng.uniform(0.0, 2.0) * cap * s.normalized();
        // The previous overlap: a new contact (gap >= 0) for a tenth of the pairs, else up to
        // 1.5 times the current one (unloading for a third of them).
        // A rolling moment in the plane up to twice its limit (kept only with rolling).
        const double rs = r1 * r2 / (r1 + r2);
        const double m_limit = params.rolling_friction * rs * normal_force(law, r1, r2, -t.gap[c]);
        Vec3 m(rng.normal(), rng.normal(), rng.normal());
        m -= m.dot(n) * n;
        const Vec3 moment = rng.uniform(0.0, 2.0) * m_limit * m.normalized();
        if (!t.rolling.empty()) t.rolling[c] = moment; // tracked by a law with rolling only
        t.gap[c] = rng.uniform(0.0, 1.0) < 0.1 ? 0.0 : t.gap[c] * rng.uniform(0.0, 1.5);
    }
    return sim;
}

/// Largest difference between two arrays of 3-vectors, relative to the largest norm in `b`.
double relative_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    double diff = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < b.size(); ++k) {
        diff = std::max(diff, (a[k] - b[k]).norm());
        scale = std::max(scale, b[k].norm());
    }
    return scale > 0.0 ? diff / scale : diff;
}

/// Dashpots (restitution 0.3) and rolling resistance (mu_r 0.1) on or off.
struct Extras {
    bool dashpots = false, rolling = false;
};

template <class Law>
void expect_fast_equals_reference(int threads, bool summed, const std::string& law_name,
                                  Extras extras = {}) {
    omp_set_num_threads(threads);
    ContactParams params = io::default_dem_config().contact;
    params.poisson_ratio = 0.25;
    params.restitution = extras.dashpots ? 0.3 : 0.0;
    params.rolling_friction = extras.rolling ? 0.1 : 0.0;
    const ReferenceExtras reference_extras{extras.dashpots ? Law::dashpot_ratio(0.3) : 0.0,
                                           params.rolling_friction};
    for (std::uint64_t seed : {3, 4, 5, 6}) {
        // Seed 6: the cluster fills a periodic cell, whose pairs reach across the boundary.
        Simulation sim = random_cluster<Law>(seed, 1500, params, law_name, seed == 6);
        ASSERT_EQ(sim.pairs.cross_pair.empty(), seed != 6);
        ContactTable reference_table = sim.pairs;
        std::vector<Vec3> force, torque;
        reference_contact_forces(Law(params), sim.particles, reference_table, sim.dt, force, torque,
                                 reference_extras);
        ParticleStore& p = sim.particles;
        if (summed) {
            sim.contact->compute_summed(p, sim.pairs, sim.dt);
        } else {
            sim.contact->compute(p, sim.pairs, sim.dt);
            ThreadBalance balance;
            gather_pair_forces(p, sim.pairs, balance);
        }
        const ContactTable& t = sim.pairs;
        long touching = 0, sliding = 0;
        const Law law(params);
        for (std::size_t c = 0; c < t.size(); ++c) {
            if (!(reference_table.gap[c] < 0.0)) continue;
            ++touching;
            const double r1 = p.radius[t.i[c]], r2 = p.radius[t.j[c]];
            const double cap = law.slip_limit(normal_force(law, r1, r2, -reference_table.gap[c]));
            sliding += reference_table.shear[c].norm() >= cap * (1.0 - 1e-12);
        }
        ASSERT_GT(touching, 3000) << "a dense cluster";
        ASSERT_GT(sliding, touching / 5) << "slides and sticks side by side";
        ASSERT_LT(sliding, touching * 4 / 5);
        EXPECT_EQ(t.gap, reference_table.gap); // the same operations: the same bits
        EXPECT_LT(relative_difference(t.normal, reference_table.normal), 1e-15);
        EXPECT_LT(relative_difference(t.shear, reference_table.shear), 1e-12);
        EXPECT_LT(relative_difference(p.f, force), 1e-12);
        EXPECT_LT(relative_difference(p.torque, torque), 1e-12);
        if (extras.rolling) {
            EXPECT_LT(relative_difference(t.rolling, reference_table.rolling), 1e-12);
            long capped = 0;
            for (std::size_t c = 0; c < t.size(); ++c) capped += t.rolling[c].norm() > 0.0;
            EXPECT_GT(capped, touching / 2) << "rolling moments carried";
        }
        if (extras.dashpots) { // loads stored by every path: a dashpot is not in the table
            EXPECT_TRUE(t.loads_current);
        }
    }
    omp_set_num_threads(omp_get_num_procs());
}
} // namespace

TEST(ReferenceContactPass, StoredLoadsAndGatherOneThread) {
    expect_fast_equals_reference<LinearCoulomb>(1, false, "linear-coulomb");
}
TEST(ReferenceContactPass, StoredLoadsAndGatherTwoThreads) {
    expect_fast_equals_reference<LinearCoulomb>(2, false, "linear-coulomb");
}
TEST(ReferenceContactPass, SummedInThePassOneThread) {
    expect_fast_equals_reference<LinearCoulomb>(1, true, "linear-coulomb");
}
TEST(ReferenceContactPass, SummedInThePassTwoThreads) {
    expect_fast_equals_reference<LinearCoulomb>(2, true, "linear-coulomb");
}
TEST(ReferenceContactPass, HertzMindlinStoredLoadsAndGatherOneThread) {
    expect_fast_equals_reference<HertzMindlin>(1, false, "hertz-mindlin");
}
TEST(ReferenceContactPass, HertzMindlinStoredLoadsAndGatherTwoThreads) {
    expect_fast_equals_reference<HertzMindlin>(2, false, "hertz-mindlin");
}
TEST(ReferenceContactPass, HertzMindlinSummedInThePassOneThread) {
    expect_fast_equals_reference<HertzMindlin>(1, true, "hertz-mindlin");
}
TEST(ReferenceContactPass, HertzMindlinSummedInThePassTwoThreads) {
    expect_fast_equals_reference<HertzMindlin>(2, true, "hertz-mindlin");
}

// Dashpots and rolling resistance, alone and together, for both laws and both paths.
TEST(ReferenceContactPass, DashpotsAndRollingEveryLawAndPath) {
    for (const Extras extras : {Extras{true, false}, Extras{false, true}, Extras{true, true}})
        for (const int threads : {1, 2})
            for (const bool summed : {false, true}) {
                SCOPED_TRACE(::testing::Message()
                             << "dashpots " << extras.dashpots << " rolling " << extras.rolling
                             << " threads " << threads << " summed " << summed);
                expect_fast_equals_reference<LinearCoulomb>(threads, summed, "linear-coulomb",
                                                            extras);
                expect_fast_equals_reference<HertzMindlin>(threads, summed, "hertz-mindlin",
                                                           extras);
            }
}
