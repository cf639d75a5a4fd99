#include "drivers/protocol.hpp"

#include "core/error.hpp"
#include "core/integrator.hpp"
#include "core/step_guard.hpp"
#include "drivers/equilibrium.hpp"

#include <chrono>
#include <fmt/format.h>

namespace pendular::drivers {
using namespace pendular::core;

void choose_time_step(Simulation& sim, const RunControl& control) {
    const double critical = sim.contact->critical_time_step(sim.particles);
    if (control.fixed_dt > 0.0) {
        if (control.fixed_dt > critical)
            throw InputError("numerics.time_step",
                             fmt::format("{:.4g} s is above the critical time step {:.4g} s of "
                                         "the stiffest pair: allowed range (0, {:.4g}] s",
                                         control.fixed_dt, critical, critical));
        sim.dt = control.fixed_dt;
    } else {
        sim.dt = control.dt_safety * critical;
    }
}

RunStats Protocol::run(Simulation& sim, const RunControl& control, std::size_t stage_count) {
    ProtocolCursor cursor;
    advance(sim, control, cursor, stage_count);
    return cursor.stats;
}

RunEnd Protocol::advance(Simulation& sim, const RunControl& control, ProtocolCursor& cursor,
                         std::size_t stage_count, long max_steps) {
    using clock = std::chrono::steady_clock;
    RunStats& stats = cursor.stats;
    const auto t0 = clock::now();
    const double wall_before = stats.wall_seconds;
    auto last_progress = t0;
    long last_progress_step = sim.step;
    const long step0 = sim.step;
    RunEnd end = RunEnd::Complete;
    const std::size_t n_stages = std::min(stage_count, stages_.size());
    while (cursor.stage < n_stages && end == RunEnd::Complete) {
        Stage* stage = stages_[cursor.stage].get();
        if (!cursor.begun) {
            choose_time_step(sim, control);
            stage->begin(sim);
            sim.refresh_neighbors();
            cursor.begun = true;
            cursor.first_step = sim.step;
        }
        const long first = cursor.first_step;
        const bool loading = stage->loading();
        bool finished = false;
        while (!finished) {
            if (max_steps >= 0 && sim.step - step0 >= max_steps) {
                end = RunEnd::Steps;
                break;
            }
            if (control.stop && control.stop->load()) {
                end = RunEnd::Stopped;
                break;
            }
            stage->advance(sim);
            sim.advance();
            const long done_steps = sim.step - first;
            if (done_steps % control.check_every == 0) {
                check_state(sim.particles, sim.step, sim.dt);
                StageCheck c;
                sim.refresh_loads();
                c.unbalanced = unbalanced_force(sim);
                if (loading)
                    stats.max_unbalanced_shear = std::max(stats.max_unbalanced_shear, c.unbalanced);
                finished = stage->check(sim, c);
                if (control.fixed_dt <= 0.0 && stage->kind() == StageKind::growth)
                    choose_time_step(sim, control);
                if (!finished && done_steps >= control.max_stage_steps)
                    throw NumericalError(fmt::format(
                        "stage '{}' did not complete within {} steps (target {}; {}; unbalanced "
                        "force {:.3g}): raise protocol.max_stage_steps or check the parameters",
                        stage->name(), control.max_stage_steps, stage->target(), stage->state(sim),
                        c.unbalanced));
            }
            if (control.on_record && (finished || done_steps % control.record_every == 0)) {
                sim.update_diagnostics();
                control.on_record(sim, *stage, finished);
            }
            if (finished) {
                ++cursor.stage;
                cursor.begun = false;
            }
            stats.steps = sim.step;
            stats.wall_seconds =
                wall_before + std::chrono::duration<double>(clock::now() - t0).count();
            if (!finished && control.on_step) control.on_step(sim);
            if (control.on_progress && done_steps % 64 == 0) {
                const auto now = clock::now();
                const double dt_wall = std::chrono::duration<double>(now - last_progress).count();
                if (dt_wall >= control.progress_seconds) {
                    const double sps = double(sim.step - last_progress_step) / dt_wall;
                    const double frac = stage->progress(sim);
                    double eta = -1.0;
                    if (frac > 0.0 && frac < 1.0 && done_steps > 0)
                        eta = double(done_steps) * (1.0 - frac) / frac / sps;
                    control.on_progress(sim, *stage, sps, eta);
                    last_progress = now;
                    last_progress_step = sim.step;
                }
            }
        }
    }
    stats.steps = sim.step;
    stats.wall_seconds = wall_before + std::chrono::duration<double>(clock::now() - t0).count();
    return end;
}

} // namespace pendular::drivers
