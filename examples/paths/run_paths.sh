#!/usr/bin/env bash
# One run per stress path of the [[stage]] list (docs/stress-paths.md) from one prepared
# 1 000-sphere dry sample at 15 kPa: oedometric, triaxial extension along X, constant p,
# true triaxial (b = 0.5), strain cycles, triaxial unloading-hold-reloading. Each run draws
# its stress_path.png; the overview of all six goes to OUTDIR/paths.png.
#   bash examples/paths/run_paths.sh [OUTDIR]   (default results/paths; about 5 minutes)
# THREADS: per run (default 1: two runs side by side); PENDULAR: the binary; BOUNDARY=periodic
# runs every path in a periodic cell (prepared in the cell; docs/periodic-cell.md).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-results/paths}
bash scripts/build.sh
pendular=${PENDULAR:-./build/apps/pendular/pendular}
threads=${THREADS:-1}
boundary=(--set boundary.kind=\"${BOUNDARY:-walls}\")
mkdir -p "$out"
if [[ ! -f "$out/packing.txt" ]]; then
  $pendular run examples/paths/prepare.toml -o "$out/prepare" --threads "$threads" --quiet \
    --no-figures --set output.packing_file="$out/packing.txt" "${boundary[@]}"
fi
paths=(oedometric extension constant_p true_triaxial cyclic unload_hold)
pids=()
for p in "${paths[@]}"; do
  $pendular run "examples/paths/$p.toml" -o "$out/$p" --threads "$threads" --quiet \
    --set sample.packing_file="$out/packing.txt" "${boundary[@]}" > "$out/$p.log" 2>&1 &
  pids+=($!)
  while (( $(jobs -rp | wc -l) >= 2 )); do sleep 1; done
done
for pid in "${pids[@]}"; do wait "$pid"; done
PYTHONPATH=python /usr/bin/python3 -m pendular_figures.paths_overview "$out" "$out/paths.png"
