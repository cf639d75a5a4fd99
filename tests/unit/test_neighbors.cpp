// Neighbour search: cell grid equals brute force; the Verlet list keeps every interacting
// pair; the contact table's history survives rebuilds.
#include "core/rng.hpp"
#include "drivers/sample_generator.hpp"
#include "neighbor/brute_force.hpp"
#include "neighbor/cell_grid.hpp"
#include "support/dem_fixtures.hpp"

#include <gtest/gtest.h>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::neighbor;
using namespace pendular::contact;
using namespace pendular::drivers;

TEST(CellGrid, EqualsBruteForce) {
    Rng rng(3);
    std::vector<Vec3> x;
    std::vector<double> r;
    for (int k = 0; k < 2000; ++k) {
        x.emplace_back(rng.uniform(0, 1e-3), rng.uniform(0, 1e-3), rng.uniform(0, 1e-3));
        r.push_back(rng.uniform(1.25e-5, 4e-5));
    }
    for (double extra : {0.0, 5e-6, 3e-5}) {
        CellGrid grid;
        grid.build(x, 2 * 4e-5 + extra);
        std::vector<std::uint32_t> ci, cj, bi, bj;
        grid.pairs_within(x, r, extra, ci, cj);
        brute_force_pairs(x, r, extra, bi, bj);
        EXPECT_EQ(ci, bi) << "extra " << extra;
        EXPECT_EQ(cj, bj) << "extra " << extra;
        EXPECT_GT(ci.size(), 100u);
    }
}

// Random walk: after every step, each pair within contact range must be in the table (the
// skin criterion guarantees it), and shear history of persistent pairs is preserved.
TEST(NeighborList, SkinCriterionKeepsAllInteractingPairs) {
    auto sim = test::empty_simulation();
    Rng rng(5);
    for (int k = 0; k < 400; ++k)
        sim.particles.add(Vec3(rng.uniform(0, 3e-4), rng.uniform(0, 3e-4), rng.uniform(0, 3e-4)),
                          rng.uniform(1.5e-5, 2.5e-5));
    sim.neighbors.set_skin(4e-6);
    sim.neighbors.set_range(2e-6);
    sim.neighbors.invalidate();
    for (int s = 0; s < 300; ++s) {
        for (auto& xi : sim.particles.x)
            xi += Vec3(rng.normal(), rng.normal(), rng.normal()) * 2e-7;
        sim.neighbors.update(sim.particles, sim.walls, sim.pairs, sim.wall_contacts);
        std::vector<std::uint32_t> bi, bj;
        brute_force_pairs(sim.particles.x, sim.particles.radius, 2e-6, bi, bj);
        std::size_t found = 0, t = 0;
        for (std::size_t b = 0; b < bi.size(); ++b) {
            while (t < sim.pairs.size() &&
                   (sim.pairs.i[t] < bi[b] || (sim.pairs.i[t] == bi[b] && sim.pairs.j[t] < bj[b])))
                ++t;
            if (t < sim.pairs.size() && sim.pairs.i[t] == bi[b] && sim.pairs.j[t] == bj[b]) ++found;
        }
        ASSERT_EQ(found, bi.size()) << "step " << s;
    }
    EXPECT_GT(sim.neighbors.rebuilds(), 3);
    EXPECT_LT(sim.neighbors.rebuilds(), 300);
}

TEST(ContactTable, MergeKeepsHistoryOfSurvivingPairs) {
    ContactTable t;
    t.merge_pairs({0, 0, 1}, {1, 2, 2}, 3);
    t.shear[1] = Vec3(1, 2, 3);
    t.bridge[2] = 1;
    t.bridge_volume[2] = 4.0;
    t.merge_pairs({0, 1, 1}, {2, 2, 3}, 4);
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t.shear[0], Vec3(1, 2, 3)); // (0,2) survived
    EXPECT_EQ(t.bridge[1], 1);            // (1,2) survived
    EXPECT_EQ(t.bridge_volume[1], 4.0);
    EXPECT_EQ(t.shear[2], Vec3::Zero()); // (1,3) is new
    // CSR: sphere 2 appears in pairs 0 and 1, in that order.
    EXPECT_EQ(t.csr_offset[3] - t.csr_offset[2], 2u);
    EXPECT_EQ(ContactTable::csr_pair(t.csr_contact[t.csr_offset[2]]), 0u);
    EXPECT_TRUE(ContactTable::csr_is_j(t.csr_contact[t.csr_offset[2]]));
    EXPECT_EQ(ContactTable::csr_pair(t.csr_contact[t.csr_offset[2] + 1]), 1u);
}

// The spatial sort orders the cells with the box's longest axis slowest, so that a sphere's
// pairs reach only one layer across the box's smallest section: in a 6 x 2 x 1 box the
// largest index distance of a pair stays within a few such layers (about 2/18 of the
// spheres), where x fastest would span a whole x-y plane (about a third of them).
TEST(SortSpatially, LongestAxisSlowestKeepsPairsClose) {
    Rng rng(11);
    ParticleStore p;
    const double r = 2e-5;
    for (int k = 0; k < 6000; ++k)
        p.add(Vec3(rng.uniform(0, 1.8e-3), rng.uniform(0, 0.6e-3), rng.uniform(0, 0.3e-3)), r);
    double sum_before = 0.0;
    for (const auto& x : p.x) sum_before += x.sum();
    sort_spatially(p, 1e-4);
    double sum_after = 0.0;
    for (const auto& x : p.x) sum_after += x.sum();
    EXPECT_NEAR(sum_after, sum_before, 1e-12 * std::abs(sum_before)) << "a permutation";
    ASSERT_EQ(p.size(), 6000u);
    CellGrid cells;
    cells.build(p.x, 1e-4); // the sort's cells
    for (std::size_t i = 1; i < p.size(); ++i)
        ASSERT_LE(cells.cell_of(p.x[i - 1])[0], cells.cell_of(p.x[i])[0])
            << "x (the longest axis) must be the slowest";
    CellGrid grid;
    grid.build(p.x, 2 * r + 1e-5);
    std::vector<std::uint32_t> pi, pj;
    grid.pairs_within(p.x, p.radius, 1e-5, pi, pj);
    ASSERT_GT(pi.size(), 1000u);
    std::uint32_t widest = 0;
    for (std::size_t c = 0; c < pi.size(); ++c) widest = std::max(widest, pj[c] - pi[c]);
    EXPECT_LT(widest, p.size() / 6);
}

// A dry step counts the spheres beyond half the skin inside its own parallel region, then
// rebuilds and runs the pass again: a sphere moved between two steps by code outside the
// engine (here: into contact with another) is caught at the next step, and the new contact
// pushes at once. The counts over any split of the spheres add up to the serial one.
TEST(NeighborList, StepCatchesASphereMovedBetweenSteps) {
    auto sim = test::empty_simulation();
    const double r = 1e-4;
    sim.particles.add(Vec3(0.0, 0.0, 0.0), r);
    sim.particles.add(Vec3(2.0 * r + 3e-5, 0.0, 0.0), r); // 30 skins apart: not a pair
    sim.dt = 1e-8;
    sim.refresh_neighbors();
    for (int s = 0; s < 5; ++s) sim.advance();
    ASSERT_EQ(sim.pairs.size(), 0u);
    const long rebuilds = sim.neighbors.rebuilds();

    sim.particles.x[1].x() = 2.0 * r - 1e-6; // overlap 1 um
    EXPECT_FALSE(sim.neighbors.must_rebuild(sim.particles, sim.walls));
    EXPECT_EQ(sim.neighbors.count_beyond(sim.particles, 0, 2), 1u);
    EXPECT_EQ(sim.neighbors.count_beyond(sim.particles, 0, 1) +
                  sim.neighbors.count_beyond(sim.particles, 1, 2),
              1u);
    EXPECT_TRUE(sim.neighbors.needs_rebuild(sim.particles, sim.walls));
    sim.advance();
    EXPECT_EQ(sim.neighbors.rebuilds(), rebuilds + 1);
    ASSERT_EQ(sim.pairs.size(), 1u);
    EXPECT_LT(sim.pairs.gap[0], 0.0);
    EXPECT_GT(sim.particles.f[1].x(), 0.0) << "the new contact must push sphere 1 away";
    EXPECT_LT(sim.particles.f[0].x(), 0.0);
    EXPECT_GT(sim.particles.v[1].x(), 0.0);
}

// With a free range below the range, a pair that no bridge joins is listed only within the
// free range plus the skin; a bridged pair stays listed out to the range plus the skin (its
// bridge may pull until it breaks there), and loses its place once the bridge is gone.
TEST(NeighborList, PairsWithoutABridgeListedWithinTheFreeRange) {
    auto sim = test::empty_simulation();
    const double r = 1e-4, skin = 1e-6, range = 2e-5;
    sim.particles.add(Vec3(0.0, 0.0, 0.0), r);
    sim.particles.add(Vec3(2.0 * r + 1e-5, 0.0, 0.0), r); // gap 10 um: within the range only
    sim.particles.add(Vec3(0.0, 2.0 * r + 5e-7, 0.0), r); // gap 0.5 um: within the skin
    sim.neighbors.set_skin(skin);
    sim.neighbors.set_range(range);
    sim.neighbors.rebuild(sim.particles, sim.walls, sim.pairs, sim.wall_contacts);
    ASSERT_EQ(sim.pairs.size(), 2u) << "without a free range every pair within the range";

    sim.neighbors.set_free_range(0.0);
    EXPECT_EQ(sim.neighbors.free_range(), 0.0);
    for (std::size_t c = 0; c < sim.pairs.size(); ++c)
        sim.pairs.bridge[c] = sim.pairs.i[c] == 0 && sim.pairs.j[c] == 1;
    sim.neighbors.rebuild(sim.particles, sim.walls, sim.pairs, sim.wall_contacts);
    ASSERT_EQ(sim.pairs.size(), 2u) << "the bridged pair and the near one stay";
    EXPECT_EQ(sim.pairs.j[0], 1u);
    EXPECT_EQ(sim.pairs.bridge[0], 1) << "the bridge survives the rebuild";
    EXPECT_EQ(sim.pairs.j[1], 2u);

    sim.pairs.bridge[0] = 0; // broken
    sim.neighbors.rebuild(sim.particles, sim.walls, sim.pairs, sim.wall_contacts);
    ASSERT_EQ(sim.pairs.size(), 1u);
    EXPECT_EQ(sim.pairs.j[0], 2u);

    sim.neighbors.set_free_range(1.2e-5); // e.g. a creation gap while wetting
    sim.neighbors.rebuild(sim.particles, sim.walls, sim.pairs, sim.wall_contacts);
    EXPECT_EQ(sim.pairs.size(), 2u);
}
