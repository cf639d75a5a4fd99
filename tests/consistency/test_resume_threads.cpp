// A run checkpointed on one thread count and resumed on another ends in the uninterrupted
// run's state, bit for bit, with the same series: a step's results do not depend on the
// thread count, and nothing a checkpoint leaves out (the threads' ranges, which thread owns
// which sphere) changes a result.
#include "io/checkpoint_file.hpp"
#include "io/run_state.hpp"
#include "run/dem_runner.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

using namespace pendular;
using namespace pendular::run;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("pendular-test-" + name);
    fs::remove_all(d);
    return d;
}

/// 150 spheres, closed-form bridges at an imposed suction, a short shear; checkpoints only
/// where the test asks for them.
io::Parameters small_wet_run() {
    io::Parameters p(io::dem_fields());
    for (const char* s :
         {"sample.spheres=150", "protocol.final_axial_strain=0.006", "capillary.mode=\"suction\"",
          "capillary.model=\"rabinovich\"", "output.fabric_strains=[]",
          "output.checkpoint.every=1000000000", "output.checkpoint.keep=100"})
        p.apply_set(s);
    return p;
}

DemRunnerOptions on_threads(int threads) {
    DemRunnerOptions o;
    o.threads = threads;
    return o;
}

std::string text_of(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

struct Ending {
    std::uint64_t hash;
    std::string series;
};

/// Resumes OUTDIR on `threads` threads and runs it to the end.
Ending resume_to_end(const fs::path& d, int threads) {
    auto run = DemRunner::resume(d, on_threads(threads));
    EXPECT_EQ(run->threads(), threads);
    EXPECT_EQ(run->run(), RunEnd::Complete);
    return {io::state_hash(run->simulation()), text_of(d / "series.csv")};
}

} // namespace

TEST(ResumeThreads, CheckpointOnOneThreadResumedOnTwoEndsInTheUninterruptedState) {
    const fs::path ref_dir = fresh_dir("resume-threads-ref");
    DemRunner ref(small_wet_run(), ref_dir, on_threads(1));
    ASSERT_EQ(ref.run(), RunEnd::Complete);
    const Ending expected{io::state_hash(ref.simulation()), text_of(ref_dir / "series.csv")};

    // On one thread: a checkpoint in the radius growth (dry, forces summed in the contact
    // pass), one in the triaxial stage (bridges forming and breaking), then the run stops.
    const fs::path d = fresh_dir("resume-threads-cut");
    fs::path dry, wet;
    {
        DemRunner cut(small_wet_run(), d, on_threads(1));
        cut.advance(SIZE_MAX, 2000);
        ASSERT_EQ(cut.stage_name(), "growth");
        dry = cut.checkpoint();
        while (cut.stage_name() != "triaxial") cut.advance(cut.cursor().stage + 1);
        cut.advance(SIZE_MAX, 1500);
        ASSERT_EQ(cut.stage_name(), "triaxial");
        wet = cut.checkpoint();
    }

    Ending from_wet = resume_to_end(d, 2);
    EXPECT_EQ(from_wet.hash, expected.hash) << "resumed on 2 threads from " << wet;
    EXPECT_EQ(from_wet.series, expected.series);

    // Back to the dry checkpoint (the newer ones removed), again on 2 threads.
    for (const auto& c : io::list_checkpoints(d))
        if (c != dry) fs::remove(c);
    Ending from_dry = resume_to_end(d, 2);
    EXPECT_EQ(from_dry.hash, expected.hash) << "resumed on 2 threads from " << dry;
    EXPECT_EQ(from_dry.series, expected.series);
}
