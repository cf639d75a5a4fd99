#!/usr/bin/env bash
# The periodic cell's step against the walled step: `pendular run` of a 4 000-step hold at
# 15 kPa (stress servo on every axis, dry) on the dense 10 000-sphere packings prepared by
# radius growth in each boundary (build/bench-data/packing_10000.txt with walls,
# build/bench-data/periodic_10000.txt in a periodic cell: the same spheres, denser without the
# walls' boundary layer), alternated over ROUNDS rounds (default 3). Prints each run's
# particle-steps per second and contacts (summary.json, series.csv), the medians, the ratio
# of the cost per particle-step (periodic / walls) and per contact.
#   bash bench/periodic_step.sh [THREADS]        (default 2)
# PENDULAR_BUILD=DIR uses that build (default build/, built first).
# BENCH_RESULTS=DIR also writes DIR/periodic_step.json (bench/run_all.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
threads=${1:-2}
rounds=${ROUNDS:-3}
if [[ -z "${PENDULAR_BUILD:-}" ]]; then bash scripts/build.sh; fi
build=${PENDULAR_BUILD:-build}
pendular=$build/apps/pendular/pendular
data=build/bench-data
walled=$data/packing_10000.txt periodic=$data/periodic_10000.txt
if [[ ! -f "$walled" ]]; then QUICK=1 PENDULAR_BUILD=$build bash bench/run_dem_bench.sh >/dev/null; fi
if [[ ! -f "$periodic" ]]; then
  $pendular run --quiet --no-figures --set sample.spheres=10000 --set capillary.mode=dry \
    --set boundary.kind=\"periodic\" --set protocol.final_axial_strain=1e-4 \
    --set output.packing_file="$periodic" -o "$data/prepare_periodic_10000" >/dev/null
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cat > "$out/hold.toml" <<'TOML'
[capillary]
mode = "dry"
[[stage]]
kind = "friction"
stress = 1.5e4
[[stage]]
kind = "hold"
steps = 4000
TOML
for ((r = 1; r <= rounds; ++r)); do
  $pendular run "$out/hold.toml" -o "$out/walls_$r" --threads "$threads" --quiet --no-figures \
    --set sample.packing_file="$walled" >/dev/null
  $pendular run "$out/hold.toml" -o "$out/periodic_$r" --threads "$threads" --quiet \
    --no-figures --set sample.packing_file="$periodic" --set boundary.kind=\"periodic\" >/dev/null
done
/usr/bin/python3 - "$out" "$rounds" "$threads" "${BENCH_RESULTS:-}" <<'PY'
import csv, json, statistics, sys
out, rounds, threads, results = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
rate, contacts = {"walls": [], "periodic": []}, {}
for r in range(1, rounds + 1):
    for k in rate:
        s = json.load(open(f"{out}/{k}_{r}/summary.json"))
        row = list(csv.DictReader(open(f"{out}/{k}_{r}/series.csv")))[-1]
        contacts[k] = int(row["n_contacts"]) + int(row["n_wall_contacts"])
        rate[k].append(s["particle_steps_per_second"])
        print(f"round {r} {k}: {s['particle_steps_per_second'] / 1e6:.2f} M particle-steps/s, "
              f"{contacts[k]} contacts, {s['wall_seconds']:.2f} s")
med = {k: statistics.median(v) for k, v in rate.items()}
ratio = med["walls"] / med["periodic"]
per_contact = ratio * contacts["walls"] / contacts["periodic"]
print(f"median walls {med['walls'] / 1e6:.2f}, periodic {med['periodic'] / 1e6:.2f} M "
      f"particle-steps/s: periodic / walls cost {ratio:.3f} per particle-step, "
      f"{per_contact:.3f} per contact ({threads} threads, {rounds} rounds)")
if results:
    json.dump({"walls_particle_steps_per_second": med["walls"],
               "periodic_particle_steps_per_second": med["periodic"], "ratio": ratio,
               "ratio_per_contact": per_contact, "contacts": contacts, "threads": threads,
               "rounds": rounds}, open(f"{results}/periodic_step.json", "w"))
PY
