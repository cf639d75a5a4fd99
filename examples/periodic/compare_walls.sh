#!/usr/bin/env bash
# The walled and the periodic triaxial test on samples of the same size and grading: 2 000
# spheres each prepared by radius growth to 15 kPa in its own boundary (six walls, a periodic
# cell), the friction switch, isotropic at 15 kPa, then a dry triaxial compression along Y
# at 15 kPa to 10 % axial strain. Draws q and eps_vol against the axial strain of both
# (FIGURES/periodic_vs_walls.png) and prints the table of docs/periodic-cell.md.
#   bash examples/periodic/compare_walls.sh [OUTDIR]   (default results/periodic; a few minutes)
# THREADS: per run (default 1: the two side by side); PENDULAR: the binary; FIGURES: the
# figure's folder (default OUTDIR).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-results/periodic}
if [[ -z "${PENDULAR:-}" ]]; then bash scripts/build.sh; fi
pendular=${PENDULAR:-./build/apps/pendular/pendular}
threads=${THREADS:-1}
mkdir -p "$out"
for kind in walls periodic; do
  $pendular run --quiet --no-figures --threads "$threads" -o "$out/$kind" \
    --set sample.spheres=2000 --set capillary.mode=\"dry\" --set boundary.kind=\"$kind\" \
    --set numerics.density_scaling=true --set protocol.final_axial_strain=0.10 \
    --set output.fabric_strains=[] > "$out/$kind.log" 2>&1 &
done
wait
PYTHONPATH=python /usr/bin/python3 -m pendular_figures.periodic_vs_walls "$out" "${FIGURES:-$out}"
