#include "run/dem_runner.hpp"

#include "core/error.hpp"
#include "drivers/axial_loading.hpp"
#include "io/checkpoint_file.hpp"
#include "io/packing_file.hpp"
#include "io/run_state.hpp"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <fmt/format.h>
#include <fstream>
#include <omp.h>

namespace pendular::run {
using namespace pendular::core;
using namespace pendular::drivers;
using namespace pendular::io;

namespace {

/// Automatic checkpoint period (steps) when output.checkpoint.every = 0.
constexpr long automatic_checkpoint_every = 50000;

std::string timestamp() {
    const std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
    return buf;
}

} // namespace

std::string format_eta(double s) {
    if (s < 0) return "?";
    if (s < 60) return fmt::format("{:.0f}s", s);
    if (s < 3600) return fmt::format("{:.0f}m{:02.0f}s", std::floor(s / 60), std::fmod(s, 60));
    return fmt::format("{:.0f}h{:02.0f}m", std::floor(s / 3600), std::fmod(s / 60, 60));
}

DemRunner::DemRunner(const Parameters& params, std::filesystem::path outdir,
                     DemRunnerOptions options)
    : params_(params), outdir_(std::move(outdir)), options_(options) {
    setup(false);
    // A fresh run: checkpoints of an earlier run in OUTDIR must not be resumed into it.
    for (const auto& old : list_checkpoints(outdir_)) std::filesystem::remove(old);
    write_resolved_scenario();
    message(fmt::format("pendular run: {} spheres, {} thread(s), output in {}",
                        sim_.particles.size(), threads_, outdir_.string()));
}

DemRunner::DemRunner(const Parameters& params, std::filesystem::path outdir,
                     DemRunnerOptions options, ResumeTag)
    : params_(params), outdir_(std::move(outdir)), options_(options) {
    setup(true);
}

void DemRunner::write_resolved_scenario() const {
    const std::string resolved_path = (outdir_ / "scenario.resolved.toml").string();
    std::ofstream resolved(resolved_path);
    if (!resolved) throw OutputError(resolved_path, std::strerror(errno));
    resolved << params_.to_toml();
    require_written(resolved, resolved_path);
}

void DemRunner::set_stage(std::size_t index, const std::vector<std::string>& assignments) {
    const std::size_t count = params_.list("stage").size();
    const std::string table = fmt::format("stage[{}]", index + 1);
    if (count == 0)
        throw InputError("stage", "the run follows the paper's protocol (no [[stage]] tables): "
                                  "write its stages as a list to change one");
    if (index >= count)
        throw InputError(table, fmt::format("the run has {} stages: allowed index in [0, {}]",
                                            count, count - 1));
    const bool running = index == cursor_.stage && cursor_.begun;
    if (index < cursor_.stage)
        throw InputError(table, fmt::format("stage {} ('{}') is complete: only the running "
                                            "stage and the later ones can change",
                                            index, protocol_.stages()[index]->name()));
    Parameters changed = params_;
    for (const auto& a : assignments) changed.apply_set(table + "." + a);
    const Stage& old = *protocol_.stages()[index];
    if (running) {
        if (std::get<std::string>(changed.list("stage")[index].at("kind")) != old.name())
            throw InputError(table + ".kind",
                             fmt::format("the running stage is a '{}' stage: its kind cannot "
                                         "change",
                                         old.name()));
        if (old.kind() == StageKind::wetting)
            throw InputError(table, "the running wetting stage cannot change (its bridges are "
                                    "made at its start)");
    }
    DemConfig config = to_dem_config(changed);
    auto stage = build_stage(config.stages[index], config);
    if (running) {
        ArchiveWriter state;
        old.save(state);
        ArchiveReader reader(state.buffer().data(), state.buffer().size(), table);
        stage->load(reader, sim_, false);
        stage->retarget(sim_);
    }
    protocol_.replace(index, std::move(stage));
    params_ = std::move(changed);
    config_ = std::move(config);
    write_resolved_scenario();
    std::string keys;
    for (const auto& a : assignments) keys += (keys.empty() ? "" : ", ") + a;
    message(fmt::format("step {}: stage {} ('{}') changed: {}", sim_.step, index,
                        protocol_.stages()[index]->name(), keys));
}

void DemRunner::setup(bool resume) {
    config_ = to_dem_config(params_);
    output_ = to_output_config(params_);
    std::filesystem::create_directories(outdir_);
    if (options_.threads > 0) omp_set_num_threads(options_.threads);
    threads_ = omp_get_max_threads();
    sim_ = build_simulation(config_);
    sim_.track_energy = output_.energy;
    protocol_ = build_protocol(config_);
    control_ = make_run_control(config_);
    control_.record_every = control_.check_every;
    control_.stop = options_.stop;
    checkpoint_every_ =
        output_.checkpoint_every > 0 ? output_.checkpoint_every : automatic_checkpoint_every;
    recorder_.emplace(outdir_, output_, config_.contact_angle, output_.funicular_saturation,
                      resume);
    recorder_->on_warning = [this](const std::string& text) { message("warning: " + text); };
    if (output_.vtk_every > 0) vtk_.emplace(outdir_);
    control_.on_record = [this](const Simulation& s, const Stage& stage, bool end) {
        recorder_->on_record(s, stage, end);
        if (!packing_written_ && !output_.packing_file.empty() &&
            stage.kind() == StageKind::isotropic && end) {
            write_packing(output_.packing_file, s.particles, s.walls);
            packing_written_ = true;
        }
        if (end) message(fmt::format("stage '{}' complete at step {}", stage.name(), s.step));
    };
    control_.on_step = [this](const Simulation& s) {
        if (vtk_ && s.step % output_.vtk_every == 0) {
            sim_.update_diagnostics(); // bridge volumes (analysis-only outputs)
            vtk_->write(s);
        }
        const bool by_steps = s.step % checkpoint_every_ == 0;
        const bool by_time =
            output_.checkpoint_seconds > 0.0 &&
            cursor_.stats.wall_seconds - last_checkpoint_wall_ >= output_.checkpoint_seconds;
        if (by_steps || by_time) checkpoint();
    };
    if (options_.progress || options_.log) {
        control_.on_progress = [this](const Simulation& s, const Stage& stage, double sps,
                                      double eta) {
            const double frac = stage.progress(s);
            const std::string line = fmt::format(
                "[{}] {} | {} | {:.0f} steps/s | stage ETA {}", stage.name(), stage.target(),
                frac >= 0 ? fmt::format("{:.1f} %", 100 * frac) : "-", sps, format_eta(eta));
            if (options_.progress) {
                *options_.progress << "\r" << line << "   " << std::flush;
                progress_line_open_ = true;
            }
            if (options_.log) *options_.log << timestamp() << " " << line << "\n" << std::flush;
        };
    }
}

void DemRunner::message(const std::string& text) const {
    if (options_.progress) {
        if (progress_line_open_) *options_.progress << "\n";
        *options_.progress << text << "\n" << std::flush;
        progress_line_open_ = false;
    }
    if (options_.log) *options_.log << timestamp() << " " << text << "\n" << std::flush;
}

std::string DemRunner::stage_name() const {
    return complete() ? std::string() : protocol_.stages()[cursor_.stage]->name();
}

RunEnd DemRunner::advance(std::size_t stage_count, long max_steps) {
    if (options_.threads > 0) omp_set_num_threads(options_.threads);
    try {
        const RunEnd end = protocol_.advance(sim_, control_, cursor_, stage_count, max_steps);
        sim_.update_diagnostics(); // callers (Python, analyses) read bridge volumes next
        if (end == RunEnd::Stopped) {
            const auto path = checkpoint();
            message(fmt::format("stopped at step {}: checkpoint {} written; continue with "
                                "`pendular run --resume {}`",
                                sim_.step, path.string(), outdir_.string()));
        }
        return end;
    } catch (const OutputError& e) {
        throw stopped_by(e);
    }
}

OutputError DemRunner::stopped_by(const OutputError& e) {
    if (progress_line_open_ && options_.progress) *options_.progress << "\n" << std::flush;
    progress_line_open_ = false;
    // One line: what failed, where the run stopped, how to go on. A failed checkpoint never
    // replaced or pruned the older ones, so the last one written is complete.
    OutputError out(
        e.path(),
        fmt::format("{}; the run stopped at step {}, {}", e.reason(), sim_.step,
                    last_checkpoint_.empty()
                        ? std::string("before its first checkpoint")
                        : fmt::format("its last checkpoint {} is intact: `pendular run --resume "
                                      "{}` continues from it once there is space",
                                      last_checkpoint_.string(), outdir_.string())));
    if (options_.log)
        *options_.log << timestamp() << " error: " << out.what() << "\n" << std::flush;
    return out;
}

RunEnd DemRunner::run() {
    const RunEnd end = advance();
    if (end == RunEnd::Complete) finish();
    return end;
}

std::filesystem::path DemRunner::checkpoint() {
    const auto t0 = std::chrono::steady_clock::now();
    sim_.refresh_loads(); // a checkpoint holds the loads of its step
    const auto path = checkpoint_path(outdir_, sim_.step);
    write_checkpoint_file(path, [&](ArchiveWriter& a) {
        a.put_string(std::string("pendular ") + PENDULAR_VERSION_STRING);
        a.put_string(params_.to_toml());
        a.put<std::int32_t>(threads_);
        save_run_state(a, sim_, protocol_, cursor_);
        recorder_->save(a);
        a.put<std::uint8_t>(vtk_.has_value());
        if (vtk_) vtk_->save(a);
        a.put<std::uint8_t>(packing_written_);
    });
    prune_checkpoints(outdir_, output_.checkpoint_keep);
    last_checkpoint_ = path;
    last_checkpoint_wall_ = cursor_.stats.wall_seconds;
    if (options_.log)
        *options_.log
            << timestamp()
            << fmt::format(
                   " checkpoint {} ({:.3g} MB, {:.3g} s)\n", path.string(),
                   1e-6 * double(std::filesystem::file_size(path)),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count())
            << std::flush;
    return path;
}

std::unique_ptr<DemRunner> DemRunner::resume(const std::filesystem::path& outdir,
                                             DemRunnerOptions options) {
    const auto all = list_checkpoints(outdir);
    if (all.empty())
        throw InputError("--resume",
                         fmt::format("no checkpoint (checkpoint_*.pndl) in {}: nothing to resume",
                                     outdir.string()));
    std::string errors;
    for (const auto& path : all) {
        std::vector<char> payload;
        try {
            payload = read_checkpoint_file(path);
        } catch (const InputError& e) {
            errors += std::string(errors.empty() ? "" : "; ") + e.what();
            continue; // an older checkpoint may be intact
        }
        ArchiveReader head(payload.data(), payload.size(), path.string());
        head.get_string(); // writer version (informative)
        Parameters params(dem_fields());
        params.load_string(head.get_string(), path.string());
        // The spheres the checkpoint holds (its first array, after the thread count and the
        // particles' tag) against those its scenario generates, before generating them: a
        // damaged scenario asking for millions took minutes to be refused.
        head.get<std::int32_t>();
        head.get<std::uint32_t>();
        const auto spheres = head.get<std::uint64_t>();
        if (params.string("sample.packing_file").empty() &&
            spheres != std::uint64_t(params.integer("sample.spheres")))
            throw InputError("--resume",
                             fmt::format("{}: the checkpoint holds {} spheres, its scenario's "
                                         "sample.spheres is {}: damaged checkpoint",
                                         path.string(), spheres, params.integer("sample.spheres")));
        std::unique_ptr<DemRunner> run(new DemRunner(params, outdir, options, ResumeTag{}));
        if (!errors.empty()) run->message("skipped damaged checkpoints: " + errors);
        run->load(payload, path.string());
        run->last_checkpoint_ = path;
        run->message(fmt::format("pendular run: resuming {} at step {} (stage '{}') from {}",
                                 outdir.string(), run->sim_.step, run->stage_name(),
                                 path.string()));
        return run;
    }
    throw InputError("--resume", "no valid checkpoint in " + outdir.string() + ": " + errors);
}

void DemRunner::load(const std::vector<char>& payload, const std::string& origin) {
    ArchiveReader a(payload.data(), payload.size(), origin);
    a.get_string();
    a.get_string();
    const auto threads = a.get<std::int32_t>();
    if (threads != threads_)
        message(fmt::format("note: the checkpoint was written with {} thread(s), this run uses "
                            "{} (no result depends on the thread count)",
                            threads, threads_));
    load_run_state(a, sim_, protocol_, cursor_);
    recorder_->load(a);
    if (a.get<std::uint8_t>() != 0) {
        if (!vtk_) vtk_.emplace(outdir_);
        vtk_->load(a);
    }
    packing_written_ = a.get<std::uint8_t>() != 0;
    if (!a.at_end()) throw InputError("--resume", origin + ": damaged checkpoint (trailing data)");
    last_checkpoint_wall_ = cursor_.stats.wall_seconds;
}

nlohmann::json DemRunner::finish() {
    try {
        return finish_unguarded();
    } catch (const OutputError& e) {
        throw stopped_by(e);
    }
}

nlohmann::json DemRunner::finish_unguarded() {
    sim_.update_diagnostics();
    if (vtk_ && (vtk_->frames().empty() || vtk_->frames().back().first != sim_.step))
        vtk_->write(sim_);
    nlohmann::json extra;
    if (const auto* tri = dynamic_cast<const AxialLoading*>(protocol_.stages().back().get())) {
        extra["axial_strain_rate_min"] = tri->rate_min_used();
        extra["axial_strain_rate_max"] = tri->rate_max_used();
    }
    extra["adaptive_strain_rate"] = config_.axial_strain_rate <= 0.0;
    extra["capillary_mode"] = config_.capillary_mode;
    // The lateral stress of the last triaxial stage (a [[stage]] list may set its own).
    double confining = config_.confining_pressure;
    for (const auto& s : config_.stages)
        if (s.kind == StageKind::triaxial) confining = s.lateral_stress;
    extra["confining_pressure"] = confining;
    nlohmann::json stages = nlohmann::json::array();
    double inertial = 0.0;
    for (const auto& s : protocol_.stages()) {
        stages.push_back(s->name());
        if (const auto* loading = dynamic_cast<const AxialLoading*>(s.get()))
            inertial = std::max(inertial, loading->inertial_number_max());
    }
    extra["stages"] = stages;
    extra["stages_completed"] = cursor_.stage;
    extra["complete"] = complete();
    extra["inertial_number_max"] = inertial;
    extra["state_hash"] = fmt::format("{:016x}", state_hash(sim_));
    if (progress_line_open_ && options_.progress) *options_.progress << "\n";
    progress_line_open_ = false;
    return recorder_->finish(sim_, cursor_.stats, threads_, extra);
}

std::vector<std::pair<std::string, std::filesystem::path>> DemRunner::outputs() const {
    std::vector<std::pair<std::string, std::filesystem::path>> out = {
        {"series", outdir_ / "series.csv"},
        {"summary", outdir_ / "summary.json"},
        {"scenario", outdir_ / "scenario.resolved.toml"}};
    if (!output_.fabric_strains.empty()) out.emplace_back("fabric", outdir_ / "fabric");
    if (vtk_)
        for (const auto& p : vtk_->collections()) out.emplace_back("paraview", p);
    if (!output_.packing_file.empty()) out.emplace_back("packing", output_.packing_file);
    if (!last_checkpoint_.empty()) out.emplace_back("checkpoint", last_checkpoint_);
    return out;
}

} // namespace pendular::run
