// Model benchmarks: one triaxial to 15 % axial strain at the default increment (1e-4, 1500
// increments, 2x37 planes), and a calibration of four parameters on two synthetic curves.
// Headline: the wall time of the triaxial (BM_ModelTriaxial, target well under 1 s).
#include "io/model_scenario.hpp"
#include "model/calibration.hpp"
#include "model/loading_path.hpp"

#include <benchmark/benchmark.h>

using namespace pendular::model;

namespace {
/// The declared defaults with the grain radius these benchmarks were timed with (22.5 um).
ModelConfig default_config() {
    ModelConfig c = pendular::io::default_model_config();
    c.grain_radius = 2.25e-5;
    return c;
}
} // namespace

static void BM_ModelTriaxial(benchmark::State& state) {
    ModelConfig cfg = default_config();
    cfg.wet = state.range(0) != 0;
    for (auto _ : state) {
        TestResult r = run_test(cfg);
        benchmark::DoNotOptimize(r.summary.q_peak);
    }
    state.SetLabel(cfg.wet ? "wet, 2x37, 1500 increments" : "dry, 2x37, 1500 increments");
}
BENCHMARK(BM_ModelTriaxial)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

static void BM_ModelCalibration(benchmark::State& state) {
    ModelConfig truth = default_config();
    truth.wet = false;
    std::vector<CalibrationTarget> targets;
    for (double s3 : {1.5e4, 6e4}) {
        ModelConfig c = truth;
        c.confining_pressure = c.initial_pressure = s3;
        c.strain_increment = 5e-4;
        c.output_every = 1;
        const TestResult r = run_test(c);
        CalibrationTarget t;
        t.path = c;
        std::vector<double> e, q, v;
        for (const auto& row : r.rows)
            if (row.stage == "triaxial") {
                e.push_back(row.eps_axial);
                q.push_back(row.q);
                v.push_back(row.eps_vol);
            }
        for (int i = 1; i <= 30; ++i) {
            const double x = 0.15 * i / 30;
            t.eps_axial.push_back(x);
            t.q.push_back(interpolate(e, q, x));
            t.eps_vol.push_back(interpolate(e, v, x));
        }
        targets.push_back(t);
    }
    ModelConfig start = truth;
    start.phi_mu *= 1.12;
    start.m *= 0.8;
    start.kp0 *= 1.5;
    start.e_ref *= 0.95;
    CalibrationOptions opt;
    opt.keys = {"phi_mu", "m", "kp0", "e_ref"};
    for (auto _ : state) {
        CalibrationResult res = calibrate(start, targets, opt);
        benchmark::DoNotOptimize(res.cost);
        state.counters["lm_iterations"] = res.iterations;
    }
    state.SetLabel("4 parameters, 2 dry curves, increment 5e-4");
}
BENCHMARK(BM_ModelCalibration)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
