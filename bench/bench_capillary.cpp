// Capillary-bridge micro benchmarks (Google Benchmark): exact solutions per second, table build
// time for the paper's sample, per-pair prepare and per-step eval costs.
// Run: build/bench/bench_capillary [--benchmark_format=json]
#include "capillary/bridge_law.hpp"
#include "capillary/bridge_table.hpp"
#include "capillary/laplace_young_solver.hpp"
#include "core/math.hpp"
#include "core/rng.hpp"

#include <algorithm>
#include <array>
#include <benchmark/benchmark.h>
#include <filesystem>
#include <vector>

using namespace pendular;
using namespace pendular::core;
using namespace pendular::capillary;

namespace {
// The paper's sample: radii 12.5-40 um (diameters 25-80 um), du = 10 kPa, gamma = 0.073 N/m.
constexpr double r_min = 12.5e-6, r_max = 40e-6, du = 1e4, gamma_w = 0.073;

std::string bench_cache() {
    const auto d = std::filesystem::temp_directory_path() / "pendular-bench-cache";
    return d.string();
}
} // namespace

// One profile shot at a given filling angle: the unit of work of YADE's solveLiqBridge.py.
static void BM_ExactProfile(benchmark::State& st) {
    const LaplaceYoungSolver solver({2.0, 3.0, 0.0});
    double d1 = 0.3;
    for (auto _ : st) {
        benchmark::DoNotOptimize(solver.profile(d1));
        d1 = d1 < 0.6 ? d1 + 1e-4 : 0.3;
    }
    st.counters["solutions_per_s"] =
        benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ExactProfile);

// A bridge at a prescribed gap from scratch: suction-controlled rupture search + root finding.
static void BM_ExactBridgeAtGap(benchmark::State& st) {
    Rng rng(3);
    for (auto _ : st) {
        const LaplaceYoungSolver solver({rng.uniform(1, 3.2), rng.uniform(1.7, 5.5), 0.0});
        benchmark::DoNotOptimize(solver.at_gap(0.5 * solver.rupture().gap));
    }
    st.counters["solutions_per_s"] =
        benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ExactBridgeAtGap)->Unit(benchmark::kMicrosecond);

// Volume-controlled bridge (continuation at constant volume).
static void BM_ExactVolumeControlled(benchmark::State& st) {
    for (auto _ : st) benchmark::DoNotOptimize(solve_volume_controlled(1.5, 0.0, 0.03, 0.1));
}
BENCHMARK(BM_ExactVolumeControlled)->Unit(benchmark::kMillisecond);

// Volume-controlled law, exact model, reference path: prepare() traces the constant-volume
// curve once (volume_direct).
static void BM_VolumeLawPrepareExactDirect(benchmark::State& st) {
    BridgeLawSpec spec{"exact", 0, gamma_w, 0.0, 0, 0, "", 0.2};
    spec.volume_direct = true;
    const VolumeBridgeLaw law(spec);
    for (auto _ : st) benchmark::DoNotOptimize(law.prepare(20e-6, 30e-6, 1.2e-15));
}
BENCHMARK(BM_VolumeLawPrepareExactDirect)->Unit(benchmark::kMillisecond);

// Volume-controlled law, exact model, the paper's sample: prepare() interpolates the
// (ratio, V/R1^3) table (built once, cached), for random pairs and volumes formed at contact.
static void BM_VolumeLawPrepareExact(benchmark::State& st) {
    const VolumeBridgeLaw law({"exact", du, gamma_w, 0.0, r_min, r_max, bench_cache(), 0.2});
    Rng rng(5);
    std::vector<std::array<double, 3>> pairs(1024);
    for (auto& p : pairs) {
        const double r1 = rng.uniform(r_min, r_max), r2 = rng.uniform(r_min, r_max);
        const double rs = std::min(r1, r2), v = rng.uniform(0.05, 0.35);
        p = {r1, r2, v * rs * rs * rs};
    }
    std::size_t k = 0;
    for (auto _ : st) {
        const auto& p = pairs[k++ & 1023];
        benchmark::DoNotOptimize(law.prepare(p[0], p[1], p[2]));
    }
}
BENCHMARK(BM_VolumeLawPrepareExact)->Unit(benchmark::kMicrosecond);

// Volume-controlled law, exact model: eval() of a prepared pair (same cost as the suction law).
static void BM_VolumeLawEvalExact(benchmark::State& st) {
    const VolumeBridgeLaw law({"exact", du, gamma_w, 0.0, r_min, r_max, bench_cache(), 0.2});
    const auto p = law.prepare(20e-6, 30e-6, 0.2 * 20e-6 * 20e-6 * 20e-6);
    const double rup = VolumeBridgeLaw::rupture_gap(p);
    double gap = 0;
    for (auto _ : st) {
        benchmark::DoNotOptimize(VolumeBridgeLaw::eval(p, gap));
        gap = gap < rup ? gap + 1e-3 * rup : 0.0;
    }
}
BENCHMARK(BM_VolumeLawEvalExact)->Unit(benchmark::kNanosecond);

// The volume-controlled table the paper's sample needs in volume-controlled mode (radii
// 12.5-40 um, volumes of the bridges formed at contact under 10 kPa, a decade either side),
// built from scratch on all threads, no cache.
static void BM_VolumeTableBuildPaperSample(benchmark::State& st) {
    const std::string dir = bench_cache() + "-volume-build";
    for (auto _ : st) {
        std::filesystem::remove_all(dir);
        const VolumeBridgeLaw law({"exact", du, gamma_w, 0.0, r_min, r_max, dir, 0.2});
        const VolumeBridgeTable& t = *law.table();
        st.counters["error_bound_force"] = t.error_bound().force;
        st.counters["error_bound_force_interpolation"] = t.error_bound().force_interpolation;
        st.counters["error_bound_suction"] = t.error_bound().suction;
        st.counters["error_bound_rupture"] = t.error_bound().rupture;
        st.counters["force_last_percent"] = t.error_bound().force_last_percent;
        st.counters["nodes"] = t.ratio_nodes() * t.volume_nodes();
        st.counters["volume_min_R1_cubed"] = t.volume_min();
        st.counters["volume_max_R1_cubed"] = t.volume_max();
    }
    std::filesystem::remove_all(dir);
}
BENCHMARK(BM_VolumeTableBuildPaperSample)->Unit(benchmark::kMillisecond)->Iterations(1);

// The table the paper's 10 000-sphere sample needs (it depends only on the radius range, the
// suction and the contact angle), built from scratch on all threads, no cache.
static void BM_TableBuildPaperSample(benchmark::State& st) {
    BridgeTableSpec s;
    s.ratio_max = r_max / r_min;
    s.suction_min = du * r_min / gamma_w;
    s.suction_max = du * r_max / gamma_w;
    s.step = 0.2;
    for (auto _ : st) {
        const BridgeTable t = BridgeTable::build(s);
        st.counters["error_bound_force"] = t.error_bound().force;
        st.counters["error_bound_volume"] = t.error_bound().volume;
        st.counters["error_bound_rupture"] = t.error_bound().rupture;
    }
}
BENCHMARK(BM_TableBuildPaperSample)->Unit(benchmark::kMillisecond)->Iterations(2);

// Setting up the law from the cache (second run of a scenario).
static void BM_LawFromCache(benchmark::State& st) {
    const BridgeLawSpec spec{"exact", du, gamma_w, 0.0, r_min, r_max, bench_cache(), 0.2};
    { const SuctionBridgeLaw warm(spec); }
    for (auto _ : st) benchmark::DoNotOptimize(SuctionBridgeLaw(spec));
}
BENCHMARK(BM_LawFromCache)->Unit(benchmark::kMillisecond);

// prepare(): once per new bridge.
static void BM_LawPrepare(benchmark::State& st) {
    const SuctionBridgeLaw law({"exact", du, gamma_w, 0.0, r_min, r_max, bench_cache(), 0.2});
    Rng rng(5);
    std::vector<std::pair<double, double>> radii(1024);
    for (auto& r : radii) r = {rng.uniform(r_min, r_max), rng.uniform(r_min, r_max)};
    std::size_t k = 0;
    for (auto _ : st) {
        benchmark::DoNotOptimize(law.prepare(radii[k].first, radii[k].second));
        k = (k + 1) & 1023;
    }
}
BENCHMARK(BM_LawPrepare);

// eval(): every bridge, every step. Pairs and gaps are random, spread over 64 Ki bridges
// (17 MB of pair state, beyond the caches) to include the memory traffic of a real pass.
static void BM_LawEval(benchmark::State& st) {
    const SuctionBridgeLaw law({"exact", du, gamma_w, 0.0, r_min, r_max, bench_cache(), 0.2});
    const std::size_t n = static_cast<std::size_t>(st.range(0));
    Rng rng(9);
    std::vector<SuctionBridgeLaw::Pair> pairs;
    std::vector<double> gaps;
    for (std::size_t k = 0; k < 256; ++k)
        pairs.push_back(law.prepare(rng.uniform(r_min, r_max), rng.uniform(r_min, r_max)));
    std::vector<SuctionBridgeLaw::Pair> all(n);
    for (std::size_t k = 0; k < n; ++k) {
        all[k] = pairs[k % 256];
        gaps.push_back(rng.uniform(-0.1, 1.0) * all[k].rupture_gap);
    }
    double sum = 0;
    for (auto _ : st) {
        for (std::size_t k = 0; k < n; ++k) {
            const BridgeSample s = SuctionBridgeLaw::eval(all[k], gaps[k]);
            sum += s.force + s.volume;
        }
    }
    benchmark::DoNotOptimize(sum);
    // seconds per evaluation (printed with an SI prefix: "27n" = 27 ns)
    st.counters["seconds_per_eval"] =
        benchmark::Counter(static_cast<double>(st.iterations() * n),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LawEval)->Arg(1024)->Arg(65536);

BENCHMARK_MAIN();
