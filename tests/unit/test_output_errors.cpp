// Writers on a full disk: every output a run writes (series, fabric, packing, ParaView,
// checkpoint) throws an OutputError naming the file and the system's reason instead of
// going on silently, and a checkpoint that cannot be written leaves no temporary file and
// every older checkpoint as it was. /dev/full is the full disk: each write to it fails with
// ENOSPC ("No space left on device"); a symbolic link in the output folder sends one file
// there.
#include "core/archive.hpp"
#include "core/error.hpp"
#include "io/checkpoint_file.hpp"
#include "io/fabric_writer.hpp"
#include "io/packing_file.hpp"
#include "io/series_writer.hpp"
#include "io/vtk_writer.hpp"
#include "support/dem_fixtures.hpp"

#include <filesystem>
#include <functional>
#include <gtest/gtest.h>
#include <unistd.h>

using namespace pendular;
using namespace pendular::core;
namespace fs = std::filesystem;

namespace {

const char* const full = "/dev/full";

fs::path fresh_dir(const std::string& name) {
    const fs::path d =
        fs::temp_directory_path() / ("pendular-test-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

/// The OutputError `f` throws; fails the test when it throws nothing.
OutputError error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const OutputError& e) {
        return e;
    }
    ADD_FAILURE() << "no OutputError";
    return OutputError("", "");
}

void expect_disk_full(const OutputError& e, const std::string& path) {
    EXPECT_EQ(e.path(), path);
    EXPECT_EQ(e.reason(), "No space left on device");
    EXPECT_EQ(std::string(e.what()), "cannot write " + path + ": No space left on device");
}

} // namespace

TEST(OutputErrors, TextWritersReportTheFileAndTheReason) {
    if (!fs::exists(full)) GTEST_SKIP() << "no /dev/full";
    expect_disk_full(error_of([] { io::SeriesWriter s(full); }), full);
    expect_disk_full(error_of([] { io::write_fabric_csv(full, analysis::FabricSnapshot{}, 0.0); }),
                     full);
    ParticleStore p;
    p.add(Vec3(0, 0, 0), 1e-5);
    WallSet w;
    expect_disk_full(error_of([&] { io::write_packing(full, p, w); }), full);
    // One row after the header: the header fits in the stream's buffer, the row's flush fails.
    // (The appending writer writes no header; /dev/full accepts the open.)
    io::SeriesWriter appending(full, false, true, 0);
    analysis::Record r;
    expect_disk_full(error_of([&] { appending.write(r); }), full);
}

TEST(OutputErrors, ParaViewFrameOnAFullDisk) {
    if (!fs::exists(full)) GTEST_SKIP() << "no /dev/full";
    const fs::path d = fresh_dir("vtk-full");
    io::VtkWriter vtk(d);
    drivers::Simulation sim = test::empty_simulation();
    sim.particles.add(Vec3(0, 0, 0), 1e-5);
    const fs::path frame = d / "vtk" / "spheres_0000000000.vtp";
    fs::create_symlink(full, frame);
    expect_disk_full(error_of([&] { vtk.write(sim); }), frame.string());
    fs::remove_all(d);
}

// The newest complete checkpoint survives a failed write of the next one: the temporary file
// is removed and nothing is pruned or replaced.
TEST(OutputErrors, FailedCheckpointKeepsTheOlderOnes) {
    if (!fs::exists(full)) GTEST_SKIP() << "no /dev/full";
    const fs::path d = fresh_dir("ckpt-full");
    ArchiveWriter a;
    a.put_string("the state of step 1000");
    io::write_checkpoint_file(io::checkpoint_path(d, 1000), a.buffer());
    const fs::path next = io::checkpoint_path(d, 2000);
    const fs::path tmp = next.string() + ".tmp";
    fs::create_symlink(full, tmp);
    ArchiveWriter b;
    b.put_string("the state of step 2000");
    expect_disk_full(error_of([&] { io::write_checkpoint_file(next, b.buffer()); }), tmp.string());
    EXPECT_FALSE(fs::is_symlink(tmp)) << "the incomplete temporary file is removed";
    EXPECT_FALSE(fs::exists(next));
    ASSERT_EQ(io::list_checkpoints(d), std::vector<fs::path>{io::checkpoint_path(d, 1000)});
    const auto payload = io::read_checkpoint_file(io::checkpoint_path(d, 1000));
    ArchiveReader r(payload.data(), payload.size(), "test");
    EXPECT_EQ(r.get_string(), "the state of step 1000");
    fs::remove_all(d);
}
