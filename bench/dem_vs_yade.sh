#!/usr/bin/env bash
# pendular vs YADE 2023.02 per-step cost on the same dense packing, same law and damping
# (walls included: Kn = 2 E R in both, bench/yade_dem_step.py), same time step, measured in
# one run; prints both and the ratio. pendular runs at THREADS; YADE at 1 and at THREADS
# threads, and the faster counts (on 2 cores its second thread may not pay).
#   bash bench/dem_vs_yade.sh [PACKING_FILE] [THREADS]
# PACKING_FILE: a packing written by `pendular run --set output.packing_file=...`
# (x y z r per line with a "# box" line). Without one (or with "-"), the script prepares
# the paper's 10 000-sphere sample once (about 2 minutes) and exports it to
# build/bench-data/packing_10000.txt, reused by later runs.
# The machine's speed drifts from minute to minute, so both programs are timed ROUNDS times
# (default 3), alternately; each round gives a ratio and the script prints their median.
# Installs Debian's yade if missing (benchmark peer only: never a build or test dependency).
# PENDULAR_BUILD=DIR runs the binaries of an existing build in DIR and builds nothing
# (default: build/, built first by scripts/build.sh). The last line printed is JSON.
set -euo pipefail
cd "$(dirname "$0")/.."
packing=${1:--}
threads=${2:-2}
steps=${STEPS:-2000}
rounds=${ROUNDS:-3}
if ! command -v yade >/dev/null; then
  echo "installing Debian's yade (benchmark peer)..." >&2
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends yade >/dev/null
fi
if [[ -z "${PENDULAR_BUILD:-}" ]]; then bash scripts/build.sh; fi
build=${PENDULAR_BUILD:-build}
if [ "$packing" = "-" ]; then
  packing=build/bench-data/packing_10000.txt
  if [ ! -s "$packing" ]; then
    echo "preparing the 10 000-sphere sample (once)..." >&2
    mkdir -p build/bench-data
    "$build/apps/pendular/pendular" run examples/paper/prepare.toml -o build/bench-data/prepare \
      --threads "$threads" --quiet --no-figures --set output.packing_file="$packing" >/dev/null
  fi
fi
results=()
for round in $(seq "$rounds"); do
  # The time step both programs use: pendular's default (0.5 of the critical step).
  ours=$(PENDULAR_BENCH_PACKING="$packing" OMP_NUM_THREADS=$threads \
         "$build/bench/bench_dem_step" --benchmark_filter='BM_DemStep/' --benchmark_format=json \
         --benchmark_min_time=3)
  dt=$(echo "$ours" | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["benchmarks"][0]["dt"])')
  yade_runs=()
  for yade_threads in $(printf '%s\n' 1 "$threads" | sort -un); do
    yade_runs+=("$(PYTHONPATH=bench PACKING="$packing" STEPS=$steps DT=$dt \
      yade -j "$yade_threads" -n -x bench/yade_dem_step.py 2>/dev/null | grep '^{')")
  done
  results+=("$(/usr/bin/python3 -c '
import json, sys
runs = [json.loads(a) for a in sys.argv[2:]]
print(json.dumps({"ours": json.loads(sys.argv[1])["benchmarks"][0],
                  "theirs": min(runs, key=lambda r: r["ms_per_step"]),
                  "theirs_all": {str(r["threads"]): r["ms_per_step"] for r in runs}}))' \
    "$ours" "${yade_runs[@]}")")
done
THREADS=$threads /usr/bin/python3 - "${results[@]}" <<'PY'
import json, os, statistics, sys
rounds = [json.loads(a) for a in sys.argv[1:]]
ratios = []
for k, r in enumerate(rounds, 1):
    o, t = r["ours"], r["theirs"]
    ratio = o["items_per_second"] / t["particle_steps_per_second"]
    ratios.append(ratio)
    print(f"round {k}: pendular {o['real_time']:.3f} ms/step at {os.environ['THREADS']} threads ({o['contacts']:.0f} sphere-sphere "
          f"and {o.get('wall_contacts', 0):.0f} sphere-wall contacts, {o['rebuilds']:.0f} "
          f"neighbour rebuilds), yade {t['ms_per_step']:.3f} ms/step "
          f"({t.get('sphere_contacts', t['real_interactions'])} sphere-sphere and "
          f"{t.get('wall_contacts', '?')} sphere-wall contacts, {t.get('rebuilds', '?')} "
          f"collider runs) at its faster thread count, {t['threads']} "
          f"(ms/step by threads: {r['theirs_all']}): ratio {ratio:.1f}")
o, t = rounds[0]["ours"], rounds[0]["theirs"]
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo")
            if l.startswith("model name")), "unknown CPU")
print(f"CPU: {cpu}")
print(f"{o['spheres']:.0f} spheres; ratio pendular / yade (per-step throughput): median "
      f"{statistics.median(ratios):.1f}, range {min(ratios):.1f}-{max(ratios):.1f} "
      f"over {len(ratios)} rounds")
print(json.dumps({"ratios": ratios, "median_ratio": statistics.median(ratios),
                  "pendular_ms_per_step": [r["ours"]["real_time"] for r in rounds],
                  "yade_ms_per_step": [r["theirs"]["ms_per_step"] for r in rounds],
                  "yade_threads": [r["theirs"]["threads"] for r in rounds],
                  "spheres": int(o["spheres"]), "threads": int(os.environ["THREADS"]),
                  "cpu": cpu}))
PY
