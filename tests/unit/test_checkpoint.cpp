/// Checkpoints: the file envelope refuses other versions and damaged files with a clear
/// message, and a run checkpointed, continued and resumed in process reaches the same state
/// bit for bit (with the capillary pass, so bridges, slots and law states are covered).
#include "core/archive.hpp"
#include "core/error.hpp"
#include "io/checkpoint_file.hpp"
#include "io/run_state.hpp"
#include "run/dem_runner.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <sstream>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::io;
using namespace pendular::run;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("pendular-test-" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::string error_of(const fs::path& path) {
    try {
        io::read_checkpoint_file(path);
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "--resume");
        return e.what();
    }
    return "";
}

std::vector<char> read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& p, const std::vector<char>& b) {
    std::ofstream(p, std::ios::binary).write(b.data(), std::streamsize(b.size()));
}

io::Parameters small_wet_run(long checkpoint_every) {
    io::Parameters p(io::dem_fields());
    for (const char* s :
         {"sample.spheres=150", "protocol.final_axial_strain=0.004", "capillary.mode=\"suction\"",
          "capillary.model=\"rabinovich\"", "output.fabric_strains=[]"})
        p.apply_set(s);
    p.apply_set("output.checkpoint.every=" + std::to_string(checkpoint_every));
    return p;
}

} // namespace

TEST(Checkpoint, StreamedPayloadIsTheBufferedOneAndReadsBack) {
    // The same values through a sink in pieces of 7 bytes (values split across pieces, and
    // arrays longer than a piece handed over whole) give the bytes of the buffered writer;
    // a checkpoint streamed to its file reads back as the payload, size and checksum checked.
    auto fill = [](ArchiveWriter& a) {
        a.put(3.25);
        a.put_vector(std::vector<int>{1, 2, 3});
        a.put_string("hello");
        std::vector<double> big(1000);
        for (std::size_t k = 0; k < big.size(); ++k) big[k] = 0.5 * double(k);
        a.put_vector(big);
        a.put<std::uint8_t>(9);
    };
    ArchiveWriter buffered;
    fill(buffered);
    std::vector<char> streamed;
    std::size_t pieces = 0;
    ArchiveWriter sink(
        [&](const char* p, std::size_t n) {
            streamed.insert(streamed.end(), p, p + n);
            ++pieces;
        },
        7);
    fill(sink);
    sink.flush();
    EXPECT_EQ(streamed, buffered.buffer());
    EXPECT_GT(pieces, 3u);
    const fs::path d = fresh_dir("ckpt-stream");
    const fs::path file = io::checkpoint_path(d, 5);
    io::write_checkpoint_file(file, fill);
    EXPECT_EQ(io::read_checkpoint_file(file), buffered.buffer());
    EXPECT_EQ(fs::file_size(file), 32 + buffered.buffer().size()) << "header then payload";
}

TEST(Checkpoint, FileRoundTripAndRefusals) {
    const fs::path d = fresh_dir("ckpt-file");
    ArchiveWriter a;
    a.put(3.25);
    a.put_vector(std::vector<int>{1, 2, 3});
    a.put_string("hello");
    const fs::path good = io::checkpoint_path(d, 42);
    io::write_checkpoint_file(good, a.buffer());
    EXPECT_FALSE(fs::exists(good.string() + ".tmp")) << "the temporary file is renamed";
    const auto payload = io::read_checkpoint_file(good);
    ArchiveReader r(payload.data(), payload.size(), "test");
    EXPECT_EQ(r.get<double>(), 3.25);
    std::vector<int> v;
    r.get_vector(v);
    EXPECT_EQ(v, (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(r.get_string(), "hello");
    EXPECT_TRUE(r.at_end());

    const auto bytes = read_bytes(good);
    auto damaged = bytes;
    damaged.back() ^= 0x40;
    write_bytes(d / "damaged.pndl", damaged);
    EXPECT_NE(error_of(d / "damaged.pndl").find("checksum mismatch"), std::string::npos);

    auto truncated = bytes;
    truncated.resize(truncated.size() - 3);
    write_bytes(d / "truncated.pndl", truncated);
    EXPECT_NE(error_of(d / "truncated.pndl").find("is damaged"), std::string::npos);

    auto other = bytes;
    other[8] = char(io::checkpoint_format_version + 1); // the version field follows the magic
    write_bytes(d / "other.pndl", other);
    const std::string msg = error_of(d / "other.pndl");
    EXPECT_NE(msg.find("format version"), std::string::npos) << msg;

    write_bytes(d / "text.pndl", {'h', 'e', 'l', 'l', 'o'});
    EXPECT_NE(error_of(d / "text.pndl").find("not a pendular checkpoint"), std::string::npos);

    // Newest first, and pruning keeps the newest.
    io::write_checkpoint_file(io::checkpoint_path(d, 7), a.buffer());
    io::write_checkpoint_file(io::checkpoint_path(d, 1000), a.buffer());
    const auto all = io::list_checkpoints(d);
    ASSERT_EQ(all.size(), 3u);
    EXPECT_EQ(all.front(), io::checkpoint_path(d, 1000));
    io::prune_checkpoints(d, 2);
    EXPECT_EQ(io::list_checkpoints(d).size(), 2u);
    EXPECT_FALSE(fs::exists(io::checkpoint_path(d, 7)));
}

namespace {

/// Runs `params` into the isotropic stage (bridges exist), checkpoints, goes on 3000 steps;
/// resumes from the checkpoint, goes on 3000 steps, and requires the same state bit for bit.
void expect_bitwise_resume(const fs::path& d, const io::Parameters& params) {
    run::DemRunner run(params, d);
    // Into the wetting stage (bridges exist), checkpoint, then go on.
    while (run.stage_name() != "isotropic")
        ASSERT_NE(run.advance(run.cursor().stage + 1), RunEnd::Stopped);
    run.advance(SIZE_MAX, 700);
    const fs::path ckpt = run.checkpoint();
    const long step = run.simulation().step;
    ASSERT_GT(run.simulation().pairs.size(), 0u);
    long bridges = 0;
    for (auto b : run.simulation().pairs.bridge) bridges += b;
    EXPECT_GT(bridges, 0) << "the checkpoint must hold bridges";
    run.advance(SIZE_MAX, 3000);
    const auto hash = state_hash(run.simulation());
    const long rebuilds = run.simulation().neighbors.rebuilds();

    auto resumed = run::DemRunner::resume(d);
    EXPECT_EQ(resumed->simulation().step, step);
    EXPECT_EQ(resumed->last_checkpoint(), ckpt);
    resumed->advance(SIZE_MAX, 3000);
    EXPECT_EQ(state_hash(resumed->simulation()), hash);
    EXPECT_EQ(resumed->simulation().neighbors.rebuilds(), rebuilds);
    EXPECT_EQ(resumed->simulation().step, run.simulation().step);
}

} // namespace

TEST(Checkpoint, ResumeInProcessIsBitwiseExact) {
    expect_bitwise_resume(fresh_dir("ckpt-resume"), small_wet_run(1000000000));
}

// A periodic cell: the cell's shape and mean flow, the pairs' images and the neighbour
// list's cell at its last build come back, and the run goes on bit for bit (with a
// prescribed shear, so that the tilt and the images' velocities matter).
TEST(Checkpoint, ResumeInAPeriodicCellIsBitwiseExact) {
    io::Parameters p = small_wet_run(1000000000);
    p.apply_set("boundary.kind=\"periodic\"");
    p.apply_set("boundary.shear_rate_xy=0.5");
    expect_bitwise_resume(fresh_dir("ckpt-periodic"), p);
}

// The exact (Laplace-Young) model reads its forces from a bridge table: the resumed run loads
// the table the first run built and wrote to the cache (a folder of this test's own), and
// must continue bit for bit.
TEST(Checkpoint, ResumeWithTableBackedExactModelIsBitwiseExact) {
    const fs::path cache = fresh_dir("ckpt-exact-cache");
    ::setenv("PENDULAR_CACHE_DIR", cache.c_str(), 1);
    io::Parameters p = small_wet_run(1000000000);
    p.apply_set("capillary.model=\"exact\"");
    expect_bitwise_resume(fresh_dir("ckpt-exact"), p);
    bool cached = false;
    for (const auto& e : fs::directory_iterator(cache))
        cached = cached || e.path().extension() == ".bin";
    EXPECT_TRUE(cached) << "the table went through the cache";
    fs::remove_all(cache);
}

// A damaged newest checkpoint (bytes flipped in its payload): the resume says why it skips it
// and continues from the older one, bit for bit as the uninterrupted run.
TEST(Checkpoint, DamagedNewestFallsBackToTheOlderOne) {
    const fs::path d = fresh_dir("ckpt-fallback");
    run::DemRunner run(small_wet_run(1000000000), d); // checkpoints only where asked
    run.advance(SIZE_MAX, 1500);
    const fs::path older = run.checkpoint();
    const long older_step = run.simulation().step;
    run.advance(SIZE_MAX, 500);
    const fs::path newest = run.checkpoint();
    ASSERT_EQ(io::list_checkpoints(d), (std::vector<fs::path>{newest, older}));
    run.advance(SIZE_MAX, 1000);
    const auto hash = state_hash(run.simulation());

    auto bytes = read_bytes(newest);
    for (std::size_t k = bytes.size() / 2; k < bytes.size() / 2 + 8; ++k) bytes[k] ^= 0x5a;
    write_bytes(newest, bytes);
    std::ostringstream said;
    run::DemRunnerOptions o;
    o.progress = &said;
    auto resumed = run::DemRunner::resume(d, o);
    EXPECT_EQ(resumed->simulation().step, older_step);
    EXPECT_EQ(resumed->last_checkpoint(), older);
    const std::string msg = said.str();
    EXPECT_NE(msg.find("skipped damaged checkpoints: --resume: " + newest.string() +
                       " is damaged: checksum mismatch"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("from " + older.string()), std::string::npos) << msg;
    resumed->advance(SIZE_MAX, 1500);
    EXPECT_EQ(resumed->simulation().step, run.simulation().step);
    EXPECT_EQ(state_hash(resumed->simulation()), hash);
}

TEST(Checkpoint, NoCheckpointIsAClearError) {
    const fs::path d = fresh_dir("ckpt-none");
    try {
        run::DemRunner::resume(d);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no checkpoint"), std::string::npos);
    }
}

// A checkpoint whose arrays disagree (damaged before its checksum was computed, or edited) is
// refused, naming what disagrees; the pair index was read unchecked before (a CSR offset past
// the end read out of bounds while loading, and the steps index every array unchecked).
TEST(Checkpoint, InconsistentStateIsRefusedNamingWhat) {
    io::Parameters params(io::dem_fields());
    for (const char* s :
         {"sample.spheres=24", "capillary.mode=\"dry\"", "output.fabric_strains=[]"})
        params.apply_set(s);
    run::DemRunner run(params, fresh_dir("ckpt-inconsistent"));
    run.advance(SIZE_MAX, 40);
    ASSERT_GT(run.simulation().pairs.size(), 0u);
    const std::uint32_t n = std::uint32_t(run.simulation().particles.size());
    const std::uint32_t m = std::uint32_t(run.simulation().pairs.size());
    const std::pair<std::function<void(Simulation&)>, std::string> damages[] = {
        {[](Simulation& s) { s.pairs.csr_offset.back() += 7; }, "pair index of each sphere"},
        {[&](Simulation& s) { s.pairs.csr_contact.front() = 2 * m + 1; },
         "pair index of each sphere"},
        {[&](Simulation& s) { s.pairs.j.front() = n; }, "pair 0's spheres"},
        {[](Simulation& s) { s.pairs.gap.pop_back(); }, "pair arrays of different sizes"},
        {[](Simulation& s) { s.particles.radius.pop_back(); }, "particle arrays"},
        {[&](Simulation& s) {
             s.wall_contacts.sphere.push_back(n);
             s.wall_contacts.wall.push_back(0);
             s.wall_contacts.force.push_back(0);
             s.wall_contacts.overlap.push_back(0);
         },
         "wall contact"},
    };
    for (const auto& [damage, expected] : damages) {
        Simulation& sim = run.simulation();
        const ContactTable pairs = sim.pairs;
        const ParticleStore particles = sim.particles;
        const WallContacts walls = sim.wall_contacts;
        damage(sim);
        ArchiveWriter a;
        save_run_state(a, sim, run.protocol(), run.cursor());
        sim.pairs = pairs, sim.particles = particles, sim.wall_contacts = walls;
        Simulation fresh = build_simulation(run.config());
        Protocol protocol = build_protocol(run.config());
        ProtocolCursor cursor;
        ArchiveReader r(a.buffer().data(), a.buffer().size(), "damaged");
        try {
            load_run_state(r, fresh, protocol, cursor);
            ADD_FAILURE() << "accepted a state with damaged " << expected;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
        }
    }
}

// A checkpoint whose scenario (checksum recomputed) asks for other spheres than it holds is
// refused before any sphere is generated: one asking for 20 million took 836 s to be refused
// under the sanitizers (found by the checkpoint fuzz target).
TEST(Checkpoint, ScenarioAskingForOtherSpheresIsRefusedBeforeGenerating) {
    const fs::path d = fresh_dir("ckpt-spheres");
    {
        run::DemRunner run(small_wet_run(1000000000), d);
        run.advance(SIZE_MAX, 200);
        run.checkpoint();
    }
    const fs::path ckpt = io::list_checkpoints(d).front();
    const std::vector<char> payload = io::read_checkpoint_file(ckpt);
    ArchiveReader r(payload.data(), payload.size(), "test");
    const std::string version = r.get_string(), scenario = r.get_string();
    const std::size_t rest = 2 * sizeof(std::uint64_t) + version.size() + scenario.size();
    const std::string key = "spheres = 150";
    const std::size_t at = scenario.find(key);
    ASSERT_NE(at, std::string::npos) << scenario;
    ArchiveWriter w;
    w.put_string(version);
    w.put_string(scenario.substr(0, at) + "spheres = 20000000" + scenario.substr(at + key.size()));
    w.bytes(payload.data() + rest, payload.size() - rest);
    io::write_checkpoint_file(ckpt, w.buffer());
    try {
        run::DemRunner::resume(d);
        FAIL() << "resumed a checkpoint whose scenario disagrees with it";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(
                      "holds 150 spheres, its scenario's sample.spheres is 20000000"),
                  std::string::npos)
            << e.what();
    }
}
