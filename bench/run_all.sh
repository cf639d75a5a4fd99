#!/usr/bin/env bash
# Runs the benchmarks, writes their results as JSON into a folder, and regenerates the table
# of bench/README.md from them (bench/make_readme.py).
#   bash bench/run_all.sh            # everything: about 30 minutes the first time (packings)
#   QUICK=1 bash bench/run_all.sh    # no 100 000 spheres, no YADE: a few minutes
# PENDULAR_BUILD=DIR runs the binaries of an existing build and builds nothing (default:
# build/, built first by scripts/build.sh). BENCH_RESULTS=DIR (default build/bench-results)
# receives the JSON files; packings are prepared once into build/bench-data and reused.
# PENDULAR_COMMIT sets the commit stamp when the build's source tree has moved on since it
# was built (default: the source tree's HEAD, "+changes" if src/, apps/ or bench/ differ).
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ -z "${PENDULAR_BUILD:-}" ]]; then bash scripts/build.sh; fi
export PENDULAR_BUILD=${PENDULAR_BUILD:-build}
build=$PENDULAR_BUILD
for b in apps/pendular/pendular bench/bench_dem_step bench/bench_capillary bench/bench_model; do
  [[ -x "$build/$b" ]] || { echo "run_all: $build/$b is missing (build first)" >&2; exit 1; }
done
export BENCH_RESULTS=${BENCH_RESULTS:-build/bench-results}
rm -rf "$BENCH_RESULTS"
mkdir -p "$BENCH_RESULTS"
quick=${QUICK:-0}
start=$(date +%s)

# The stamp of every row: the commit the binaries were built from, date, CPU, cores.
src=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt" 2>/dev/null || true)
commit=${PENDULAR_COMMIT:-$(git -C "${src:-.}" rev-parse --short HEAD)}
if [[ -z "${PENDULAR_COMMIT:-}" &&
      -n "$(git -C "${src:-.}" status --porcelain --untracked-files=no -- src apps bench)" ]]; then
  commit="$commit+changes"
fi
/usr/bin/python3 - "$BENCH_RESULTS/meta.json" "$commit" "$quick" <<'PY'
import datetime, json, os, sys
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo")
            if l.startswith("model name")), "unknown CPU")
json.dump({"commit": sys.argv[2], "date": datetime.date.today().isoformat(), "cpu": cpu,
           "cores": os.cpu_count(), "quick": sys.argv[3] == "1",
           "load_start": os.getloadavg()[0]}, open(sys.argv[1], "w"))
PY

echo "== DEM step (bench/run_dem_bench.sh)"
QUICK=$quick bash bench/run_dem_bench.sh

echo "== wet / dry cost of whole runs (bench/wet_dry_run.sh)"
ROUNDS=${ROUNDS:-3} bash bench/wet_dry_run.sh 2

echo "== periodic cell / walls (bench/periodic_step.sh)"
ROUNDS=${ROUNDS:-3} bash bench/periodic_step.sh 2

echo "== contact laws (bench/contact_law_cost.sh)"
ROUNDS=${ROUNDS:-3} bash bench/contact_law_cost.sh 2

if [[ "$quick" != 1 ]]; then
  echo "== pendular vs YADE (bench/dem_vs_yade.sh)"
  ROUNDS=${ROUNDS:-3} bash bench/dem_vs_yade.sh - 2 | tee "$BENCH_RESULTS/yade.log"
  tail -n 1 "$BENCH_RESULTS/yade.log" >"$BENCH_RESULTS/dem_vs_yade.json"
fi

echo "== capillary bridges (bench_capillary)"
filter='BM_TableBuildPaperSample|BM_LawFromCache|BM_LawPrepare|BM_LawEval'
[[ "$quick" = 1 ]] || filter='.'
OMP_NUM_THREADS=2 "$build/bench/bench_capillary" --benchmark_filter="$filter" \
  --benchmark_format=json >"$BENCH_RESULTS/capillary.json"
if [[ "$quick" != 1 ]]; then
  echo "== capillary solver vs YADE's solveLiqBridge.py (bench/bridge_vs_yade.py)"
  /usr/bin/python3 bench/bridge_vs_yade.py --binary "$build/bench/bench_bridge_profiles" |
    tail -n 1 >"$BENCH_RESULTS/bridge_vs_yade.json"
fi

echo "== microstructural model (bench_model)"
OMP_NUM_THREADS=1 "$build/bench/bench_model" --benchmark_format=json >"$BENCH_RESULTS/model.json"

/usr/bin/python3 - "$BENCH_RESULTS/meta.json" "$(($(date +%s) - start))" <<'PY'
import json, os, sys
meta = json.load(open(sys.argv[1]))
meta.update(load_end=os.getloadavg()[0], seconds=int(sys.argv[2]))
json.dump(meta, open(sys.argv[1], "w"))
PY
echo "run_all: $(($(date +%s) - start)) s; results in $BENCH_RESULTS"
/usr/bin/python3 bench/make_readme.py "$BENCH_RESULTS" bench/README.md
