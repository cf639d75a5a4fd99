/// The checkpoint target: an input is a checkpoint file, resumed as `pendular run --resume`
/// resumes it (DemRunner::resume: the envelope, the scenario it holds, the run state loaded
/// into the rebuilt simulation), without running a step. The seeds are checkpoints of short
/// runs written at start-up, so they are always in the current format. Mutants change the
/// payload (its scenario text or its binary state) and get the checksum recomputed, else the
/// checksum would refuse nearly all of them; one in ten keeps a damaged envelope instead.
#include "core/archive.hpp"
#include "fuzz_target.hpp"
#include "io/checkpoint_file.hpp"
#include "run/dem_runner.hpp"

#include <cstring>
#include <fstream>
#include <sstream>

namespace pendular::fuzz {

namespace {

constexpr std::size_t header_size = 8 + 4 + 4 + 8 + 8; // magic, version, byte order, size, sum

std::string read_all(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// The checkpoint file around `payload`, as write_checkpoint_file lays it out.
std::string envelope(const std::string& payload) {
    std::string head = "PNDLCKPT";
    auto put = [&](const auto& v) { head.append(reinterpret_cast<const char*>(&v), sizeof v); };
    put(io::checkpoint_format_version);
    put(std::uint32_t{0x01020304});
    put(std::uint64_t{payload.size()});
    put(core::fnv1a64(payload.data(), payload.size()));
    return head + payload;
}

/// The scenario text of a payload: [u64 n][version][u64 m][scenario][state...]. Returns false
/// when the lengths do not fit.
bool scenario_span(const std::string& payload, std::size_t& at, std::size_t& size) {
    std::uint64_t n = 0, m = 0;
    if (payload.size() < 8) return false;
    std::memcpy(&n, payload.data(), 8);
    if (n > payload.size() - 8 || payload.size() - 8 - n < 8) return false;
    std::memcpy(&m, payload.data() + 8 + n, 8);
    at = 16 + n;
    if (m > payload.size() - at) return false;
    size = m;
    return true;
}

class CheckpointTarget : public FuzzTarget {
public:
    std::string name() const override { return "checkpoint"; }

    std::vector<std::string> generated_seeds() override {
        // Small samples, closed-form bridges: fast to rebuild at every input.
        const std::vector<std::string> common = {"sample.spheres=24", "sample.seed=7",
                                                 "output.checkpoint.every=1000000"};
        std::vector<std::string> seeds;
        seeds.push_back(short_run(common, {"capillary.mode=\"dry\""}, false));
        seeds.push_back(short_run(
            common, {"capillary.mode=\"suction\"", "capillary.model=\"toroidal\""}, true));
        seeds.push_back(
            short_run(common, {"capillary.mode=\"volume\"", "capillary.model=\"willett\""}, true));
        return seeds;
    }

    std::string mutate(Mutator& m, const std::vector<std::string>& corpus) override {
        const std::string& file = corpus[m.below(corpus.size())];
        if (file.size() < header_size) return m.mutate_binary(file, corpus);
        std::string payload = file.substr(header_size);
        std::size_t at = 0, size = 0;
        if (m.chance(0.3) && scenario_span(payload, at, size)) {
            // The scenario it holds, as text; its length prefix follows.
            std::string scenario = payload.substr(at, size);
            const std::size_t n = 1 + m.below(2);
            for (std::size_t k = 0; k < n; ++k) m.mutate_text_once(scenario, {});
            const std::uint64_t length = scenario.size();
            std::string prefix(8, '\0');
            std::memcpy(prefix.data(), &length, 8);
            payload = payload.substr(0, at - 8) + prefix + scenario + payload.substr(at + size);
        } else {
            std::vector<std::string> payloads;
            for (const auto& f : corpus)
                if (f.size() >= header_size) payloads.push_back(f.substr(header_size));
            payload = m.mutate_binary(payload, payloads);
        }
        std::string out = envelope(payload);
        if (m.chance(0.1)) {
            // A damaged envelope: the checksum, the version, the byte order or the size.
            const std::size_t field[] = {24, 8, 12, 16};
            out[field[m.below(4)] + m.below(4)] ^= static_cast<char>(1 + m.below(255));
        }
        return out;
    }

    /// A scenario that asks for the exact bridge model builds its bridge table on resume
    /// (seconds of Laplace-Young solves, then cached): the resume is run once untimed, so that
    /// the timed run finds the table cached.
    void prepare(const std::string& input) override {
        if (input.size() < header_size) return;
        const std::string payload = input.substr(header_size);
        std::size_t at = 0, size = 0;
        if (!scenario_span(payload, at, size)) return;
        io::Parameters params(io::dem_fields());
        params.load_string(payload.substr(at, size));
        if (params.string("capillary.mode") != "dry" && params.string("capillary.model") == "exact")
            run(input);
    }

    void run(const std::string& input) override {
        const auto dir = scratch_dir() / "resume";
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
        std::ofstream(io::checkpoint_path(dir, 1), std::ios::binary) << input;
        std::ofstream(dir / "series.csv", std::ios::binary) << series_; // the resume appends to it
        run::DemRunnerOptions options;
        options.threads = 1;
        run::DemRunner::resume(dir, options);
    }

private:
    /// A checkpoint of a short run: a few steps, or (wet) past the start of wetting, so that
    /// it holds the bridges' states. Keeps the longest series.csv of the seeds' runs: the
    /// resume of any seed finds the rows its checkpoint counts.
    std::string short_run(std::vector<std::string> sets, const std::vector<std::string>& more,
                          bool wet) {
        sets.insert(sets.end(), more.begin(), more.end());
        io::Parameters params(io::dem_fields());
        for (const auto& s : sets) params.apply_set(s);
        const auto dir = scratch_dir() / "seed";
        std::filesystem::remove_all(dir);
        run::DemRunnerOptions options;
        options.threads = 1;
        run::DemRunner runner(params, dir, options);
        if (wet) runner.advance(2); // growth and the friction switch: wetting is next
        runner.advance(SIZE_MAX, 40);
        const std::string checkpoint = read_all(runner.checkpoint());
        const std::string series = read_all(dir / "series.csv");
        if (series.size() > series_.size()) series_ = series;
        return checkpoint;
    }

    std::string series_;
};

} // namespace

std::unique_ptr<FuzzTarget> make_checkpoint_target() {
    return std::make_unique<CheckpointTarget>();
}

} // namespace pendular::fuzz
