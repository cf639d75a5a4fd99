#!/usr/bin/env bash
# The contact laws' step cost on the dense 10 000-sphere packing: bench_dem_step (the full dry
# step, walls fixed) with the linear law, Hertz-Mindlin, and each with rolling resistance
# (mu_r = 0.1), the configurations alternated over ROUNDS rounds (default 3); prints the
# median ms per step of each and the ratios Hertz-Mindlin / linear and rolling / without.
# BASELINE_BUILD=DIR adds DIR's bench_dem_step (another commit's build) with the linear law,
# alternated with the others: the linear law against that commit.
#   bash bench/contact_law_cost.sh [THREADS]        (default 2)
# PENDULAR_BUILD=DIR uses that build (default build/, built first); the packing is
# build/bench-data/packing_10000.txt, prepared by bench/run_dem_bench.sh if missing.
# BENCH_RESULTS=DIR also writes DIR/contact_law_cost.json (bench/run_all.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
threads=${1:-2}
rounds=${ROUNDS:-3}
if [[ -z "${PENDULAR_BUILD:-}" ]]; then bash scripts/build.sh; fi
build=${PENDULAR_BUILD:-build}
packing=build/bench-data/packing_10000.txt
if [[ ! -f "$packing" ]]; then QUICK=1 PENDULAR_BUILD=$build bash bench/run_dem_bench.sh >/dev/null; fi
configs=("linear-coulomb 0 $build" "hertz-mindlin 0 $build" "hertz-mindlin 0.1 $build"
         "linear-coulomb 0.1 $build")
if [[ -n "${BASELINE_BUILD:-}" ]]; then configs+=("linear-coulomb 0 $BASELINE_BUILD"); fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for ((r = 1; r <= rounds; ++r)); do
  for k in "${!configs[@]}"; do
    read -r law mu_r bin <<<"${configs[$k]}"
    PENDULAR_BENCH_PACKING=$packing PENDULAR_BENCH_LAW=$law PENDULAR_BENCH_ROLLING=$mu_r \
      OMP_NUM_THREADS=$threads "$bin/bench/bench_dem_step" --benchmark_filter='^BM_DemStep/' \
      --benchmark_format=json 2>/dev/null >"$out/c${k}_r$r.json"
  done
done
printf '%s\n' "${configs[@]}" >"$out/configs"
/usr/bin/python3 - "$out" "$threads" "$rounds" "${BENCH_RESULTS:-}" <<'EOF'
import glob, json, os, statistics, sys
out, threads, rounds, results = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
configs = [line.split() for line in open(os.path.join(out, "configs")) if line.strip()]
rows = []
for k, (law, mu_r, build) in enumerate(configs):
    times, contacts = [], 0
    for path in sorted(glob.glob(os.path.join(out, f"c{k}_r*.json"))):
        b = next(b for b in json.load(open(path))["benchmarks"] if b["name"].startswith("BM_DemStep/"))
        times.append(b["real_time"])  # ms per step
        contacts = int(b["contacts"])
    rows.append({"law": law, "rolling_friction": float(mu_r), "build": build,
                 "ms_per_step": statistics.median(times), "ms_rounds": times,
                 "contacts": contacts})
    print(f"{law:15s} mu_r {mu_r:4s} {build:24s} {statistics.median(times):.3f} ms/step "
          f"(rounds {', '.join(f'{t:.3f}' for t in times)}), {contacts} contacts")
ms = {(r["law"], r["rolling_friction"], r["build"] == configs[0][2]): r["ms_per_step"]
      for r in rows}
ratios = {
    "hertz_over_linear": ms[("hertz-mindlin", 0.0, True)] / ms[("linear-coulomb", 0.0, True)],
    "hertz_rolling_over_hertz": ms[("hertz-mindlin", 0.1, True)] / ms[("hertz-mindlin", 0.0, True)],
    "linear_rolling_over_linear":
        ms[("linear-coulomb", 0.1, True)] / ms[("linear-coulomb", 0.0, True)],
}
if ("linear-coulomb", 0.0, False) in ms:
    ratios["linear_over_baseline"] = \
        ms[("linear-coulomb", 0.0, True)] / ms[("linear-coulomb", 0.0, False)]
for name, value in ratios.items():
    print(f"{name}: {value:.3f}")
if results:
    with open(os.path.join(results, "contact_law_cost.json"), "w") as f:
        json.dump({"threads": threads, "rounds": rounds, "rows": rows, "ratios": ratios}, f,
                  indent=1)
EOF
