#!/usr/bin/env bash
# The wet / dry cost of whole runs: `pendular run` of the paper's dry and wet (10 kPa suction)
# 15 kPa tests (examples/paper/{dry,wet}_15kPa.toml: friction switch, wetting, isotropic,
# triaxial) from the dense 10 000-sphere packing to 1 % axial strain, alternated over ROUNDS
# rounds (default 3); prints each run's particle-steps per second (summary.json), the medians
# and their ratio dry / wet (the wet run's cost per particle-step over the dry one's).
#   bash bench/wet_dry_run.sh [THREADS]        (default 2)
# PENDULAR_BUILD=DIR uses that build (default build/, built first); the packing is
# build/bench-data/packing_10000.txt, prepared by bench/run_dem_bench.sh if missing.
# BENCH_RESULTS=DIR also writes DIR/wet_dry_run.json (bench/run_all.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
threads=${1:-2}
rounds=${ROUNDS:-3}
if [[ -z "${PENDULAR_BUILD:-}" ]]; then bash scripts/build.sh; fi
build=${PENDULAR_BUILD:-build}
packing=build/bench-data/packing_10000.txt
if [[ ! -f "$packing" ]]; then QUICK=1 PENDULAR_BUILD=$build bash bench/run_dem_bench.sh >/dev/null; fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for ((r = 1; r <= rounds; ++r)); do
  for mode in dry wet; do
    "$build/apps/pendular/pendular" run "examples/paper/${mode}_15kPa.toml" -o "$out/${mode}_$r" \
      --threads "$threads" --quiet --no-figures --set sample.packing_file="$packing" \
      --set protocol.final_axial_strain=0.01 --set output.fabric_strains=[] >/dev/null
  done
done
/usr/bin/python3 - "$out" "$rounds" "$threads" "${BENCH_RESULTS:-}" <<'EOF'
import json, statistics, sys
out, rounds, threads, results = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
rate = {m: [] for m in ("dry", "wet")}
for r in range(1, rounds + 1):
    for m in rate:
        s = json.load(open(f"{out}/{m}_{r}/summary.json"))
        rate[m].append(s["particle_steps_per_second"])
        print(f"round {r} {m}: {s['particle_steps_per_second'] / 1e6:.2f} M particle-steps/s, "
              f"{s['steps']} steps, {s['wall_seconds']:.1f} s")
med = {m: statistics.median(v) for m, v in rate.items()}
ratio = med["dry"] / med["wet"]
print(f"median dry {med['dry'] / 1e6:.2f}, wet {med['wet'] / 1e6:.2f} M particle-steps/s: "
      f"wet / dry cost {ratio:.3f} ({threads} threads, {rounds} rounds)")
if results:
    json.dump({"dry_particle_steps_per_second": med["dry"],
               "wet_particle_steps_per_second": med["wet"], "ratio": ratio,
               "threads": threads, "rounds": rounds}, open(f"{results}/wet_dry_run.json", "w"))
EOF
