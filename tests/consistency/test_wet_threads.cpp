// Wet runs are bitwise identical on 1 and 2 OpenMP threads, in suction and in volume mode,
// through bridge creations and ruptures: the capillary pass evaluates each pair in its own
// slot and applies creations and ruptures serially in pair order, so the law-state pool, the
// slots and every force come out the same whatever the split of the pairs.
#include "capillary/capillary_pass.hpp"
#include "io/packing_file.hpp"
#include "io/run_state.hpp"
#include "run/dem_runner.hpp"

#include <cstring>
#include <filesystem>
#include <gtest/gtest.h>
#include <omp.h>
#include <string>
#include <vector>

using namespace pendular;
using namespace pendular::run;
namespace fs = std::filesystem;

namespace {

/// 150 spheres, closed-form bridges, a short shear (the pytest suite's small scenario). In
/// a dense sample sheared 0.6 % bridges at contact hardly ever break; bridges created at
/// wetting across gaps up to 3 um, at a suction (100 kPa) that makes them short-ranged, do.
/// Measured from the grown sample: 301 bridges by the end of wetting, 3 more on new contacts
/// while shearing and 6 ruptures at suction; 363, 1 and 7 at constant volumes.
io::Parameters small_wet_run(const std::string& mode) {
    io::Parameters p(io::dem_fields());
    for (const char* s :
         {"sample.spheres=150", "protocol.final_axial_strain=0.006",
          "capillary.model=\"rabinovich\"", "capillary.suction=1e5", "capillary.creation_gap=3e-6",
          "output.fabric_strains=[]", "output.checkpoint.every=1000000000"})
        p.apply_set(s);
    p.apply_set("capillary.mode=\"" + mode + "\"");
    return p;
}

/// The sample after its radius growth (one thread; the dry steps are Threads.*'s), as a
/// packing file: the runs compared start from it and spend their steps on the wet stages.
const fs::path& grown_sample() {
    static const fs::path path = [] {
        const fs::path d = fs::temp_directory_path() / "pendular-test-wet-threads-growth";
        fs::remove_all(d);
        DemRunnerOptions o;
        o.threads = 1;
        DemRunner run(small_wet_run("suction"), d, o);
        run.advance(1);
        EXPECT_EQ(run.stage_name(), "friction");
        const fs::path file = d / "grown.txt";
        io::write_packing(file.string(), run.simulation().particles, run.simulation().walls);
        return file;
    }();
    return path;
}

const capillary::BridgePass& bridges_of(const Simulation& sim) {
    EXPECT_EQ(sim.extra_passes.size(), 1u);
    return dynamic_cast<const capillary::BridgePass&>(*sim.extra_passes.front());
}

struct WetRun {
    std::unique_ptr<DemRunner> runner;
    long created_at_wetting = 0; ///< bridges formed by the wetting stage's first step
    long apart_at_wetting = 0;   ///< of them, across a gap (pairs that do not touch)
};

/// The run from the grown sample to its end on `threads` threads, in a folder of its own.
/// `reference`: the step of separate passes, stored loads and the gather, with every pair
/// within the rupture range listed (Simulation::sum_in_contact_pass, trim_free_pairs).
WetRun run_on(int threads, const std::string& mode, bool reference = false) {
    const fs::path d =
        fs::temp_directory_path() / ("pendular-test-wet-threads-" + mode + "-" +
                                     std::to_string(threads) + (reference ? "-reference" : ""));
    fs::remove_all(d);
    DemRunnerOptions o;
    o.threads = threads;
    io::Parameters params = small_wet_run(mode);
    params.apply_set("sample.packing_file=\"" + grown_sample().string() + "\"");
    WetRun w{std::make_unique<DemRunner>(params, d, o)};
    DemRunner& run = *w.runner;
    run.simulation().sum_in_contact_pass = !reference;
    run.simulation().trim_free_pairs = !reference;
    while (run.stage_name() != "wetting") run.advance(run.cursor().stage + 1);
    run.advance(SIZE_MAX, 1);
    w.created_at_wetting = bridges_of(run.simulation()).created();
    const auto& t = run.simulation().pairs;
    for (std::size_t c = 0; c < t.size(); ++c) w.apart_at_wetting += t.bridge[c] && t.gap[c] > 0.0;
    EXPECT_EQ(run.advance(), RunEnd::Complete);
    EXPECT_EQ(run.threads(), threads);
    return w;
}

template <class T> bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

/// The pass's own state (law-state pool, free list, counters) as its checkpoint bytes.
std::vector<char> saved_state(const capillary::BridgePass& pass) {
    core::ArchiveWriter a;
    pass.save(a);
    return a.buffer();
}

void expect_same_wet_run(const std::string& mode, bool reference_first = false) {
    const WetRun one = run_on(1, mode, reference_first);
    const WetRun two = run_on(2, mode);
    const Simulation& a = one.runner->simulation();
    const Simulation& b = two.runner->simulation();
    const auto& pass_a = bridges_of(a);
    const auto& pass_b = bridges_of(b);

    // The run must exercise both events: bridges on new contacts after the wetting step,
    // and ruptures.
    long bridges = 0;
    for (auto x : a.pairs.bridge) bridges += x;
    EXPECT_GT(one.created_at_wetting, 100) << mode;
    EXPECT_GT(pass_a.created(), one.created_at_wetting) << mode << ": bridges must form";
    EXPECT_GT(pass_a.ruptured(), 2) << mode << ": bridges must break";
    EXPECT_EQ(long(pass_a.states_in_use()), pass_a.created() - pass_a.ruptured());
    EXPECT_EQ(bridges, pass_a.created() - pass_a.ruptured()) << mode;
    EXPECT_EQ(one.created_at_wetting, two.created_at_wetting) << mode;

    EXPECT_EQ(a.step, b.step) << mode;
    EXPECT_EQ(pass_a.created(), pass_b.created()) << mode;
    EXPECT_EQ(pass_a.ruptured(), pass_b.ruptured()) << mode;
    EXPECT_EQ(saved_state(pass_a), saved_state(pass_b)) << mode << ": law-state pool";
    EXPECT_EQ(a.neighbors.rebuilds(), b.neighbors.rebuilds()) << mode;
    if (reference_first) {
        // The pass over bridged pairs that do not touch must run (the wetting step's bridges
        // across gaps), and the list must leave out the pairs that no bridge joins.
        EXPECT_GT(one.apart_at_wetting, 20) << mode;
        EXPECT_EQ(one.apart_at_wetting, two.apart_at_wetting) << mode;
        EXPECT_GT(a.pairs.size(), b.pairs.size()) << mode << ": the lists must differ";
        // Then the pair tables differ in length: the pairs common to both must agree.
        long bridges_b = 0;
        for (auto x : b.pairs.bridge) bridges_b += x;
        EXPECT_EQ(bridges, bridges_b) << mode;
        EXPECT_EQ(saved_state(pass_a), saved_state(pass_b)) << mode << ": law-state pool";
        EXPECT_EQ(pass_a.created(), pass_b.created()) << mode;
        EXPECT_EQ(pass_a.ruptured(), pass_b.ruptured()) << mode;
        EXPECT_TRUE(same_bits(a.particles.x, b.particles.x)) << mode;
        EXPECT_TRUE(same_bits(a.particles.v, b.particles.v)) << mode;
        EXPECT_TRUE(same_bits(a.particles.w, b.particles.w)) << mode;
        EXPECT_TRUE(same_bits(a.particles.f, b.particles.f)) << mode;
        EXPECT_TRUE(same_bits(a.particles.torque, b.particles.torque)) << mode;
        EXPECT_EQ(a.walls.force, b.walls.force) << mode;
        EXPECT_EQ(io::state_hash(a), io::state_hash(b)) << mode;
        return;
    }
    EXPECT_TRUE(same_bits(a.particles.x, b.particles.x)) << mode;
    EXPECT_TRUE(same_bits(a.particles.v, b.particles.v)) << mode;
    EXPECT_TRUE(same_bits(a.particles.w, b.particles.w)) << mode;
    EXPECT_TRUE(same_bits(a.particles.radius, b.particles.radius)) << mode;
    EXPECT_TRUE(same_bits(a.pairs.i, b.pairs.i)) << mode;
    EXPECT_TRUE(same_bits(a.pairs.j, b.pairs.j)) << mode;
    EXPECT_TRUE(same_bits(a.pairs.shear, b.pairs.shear)) << mode;
    EXPECT_TRUE(same_bits(a.pairs.bridge, b.pairs.bridge)) << mode;
    EXPECT_TRUE(same_bits(a.pairs.bridge_slot, b.pairs.bridge_slot)) << mode;
    EXPECT_TRUE(same_bits(a.pairs.rupture_gap, b.pairs.rupture_gap)) << mode;
    EXPECT_TRUE(same_bits(a.pairs.f_cap_contact, b.pairs.f_cap_contact)) << mode;
    EXPECT_TRUE(same_bits(a.pairs.f_cap, b.pairs.f_cap)) << mode;
    EXPECT_TRUE(same_bits(a.pairs.bridge_volume, b.pairs.bridge_volume)) << mode;
    EXPECT_EQ(a.walls.force, b.walls.force) << mode;
    EXPECT_EQ(a.walls.position, b.walls.position) << mode;
    EXPECT_EQ(io::state_hash(a), io::state_hash(b)) << mode;
}

} // namespace

TEST(WetThreads, SuctionModeOneAndTwoThreadsBitwiseIdentical) {
    expect_same_wet_run("suction");
}

TEST(WetThreads, VolumeModeOneAndTwoThreadsBitwiseIdentical) {
    expect_same_wet_run("volume");
}

// The fast wet step (the bridges' forces summed in the contact pass, the pairs that no bridge
// joins listed only within the skin) on two threads against the reference step on one:
// the same bits, through creations across gaps, ruptures and stretched bridges.
TEST(WetThreads, SuctionModeSummedInTheContactPassEqualsSeparatePasses) {
    expect_same_wet_run("suction", true);
}

TEST(WetThreads, VolumeModeSummedInTheContactPassEqualsSeparatePasses) {
    expect_same_wet_run("volume", true);
}
