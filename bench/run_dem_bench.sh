#!/usr/bin/env bash
# DEM macro benchmarks: particle-steps per second of a full step on dense dry packings of
# 1 000, 10 000 and 100 000 spheres at 1 and 2 threads, the wet / dry step-cost ratio at
# 10 000 spheres, and peak memory per sphere.
#   bash bench/run_dem_bench.sh [WORKDIR]   (packings are prepared once and cached there)
# The 100 000-sphere packing is the 10 000-sphere one tiled 5 x 2 x 1 and recompacted (servo
# walls at 15 kPa and 0.2 deg friction until equilibrium, as dense as the radius growth makes
# it: about 15 minutes on 2 threads, once; a radius-growth preparation of 100 000 spheres
# takes well over an hour). LARGE=1 adds 400 000 spheres (the 100 000 tiled 1 x 2 x 2,
# recompacted at 30 deg, which locks the seams sooner but keeps fewer contacts: about 10
# minutes). QUICK=1 skips the 100 000 and 400 000 spheres.
# PENDULAR_BUILD=DIR runs the binaries of an existing build in DIR and builds nothing
# (default: build/, built first by scripts/build.sh). BENCH_RESULTS=DIR also writes one JSON
# file per configuration into DIR (bench/run_all.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-build/bench-data}
mkdir -p "$work"
if [[ -z "${PENDULAR_BUILD:-}" ]]; then bash scripts/build.sh; fi
build=${PENDULAR_BUILD:-build}
pendular=$build/apps/pendular/pendular
for n in 1000 10000; do
  if [[ ! -f "$work/packing_$n.txt" ]]; then
    /usr/bin/time -f "prepare $n spheres: %e s wall" $pendular run --quiet --no-figures \
      --set sample.spheres=$n --set capillary.mode=dry --set protocol.final_axial_strain=1e-4 \
      --set output.packing_file="$work/packing_$n.txt" -o "$work/prepare_$n"
  fi
done
recompact() { # source tiles spheres friction_deg
  if [[ ! -f "$work/packing_$3.txt" ]]; then
    /usr/bin/python3 bench/tile_packing.py "$work/packing_$1.txt" "$work/tiled_$3.txt" $2
    /usr/bin/time -f "recompact $3 spheres: %e s wall" $pendular run --quiet --no-figures \
      --threads 2 --set sample.packing_file="$work/tiled_$3.txt" --set capillary.mode=dry \
      --set contact.friction_angle=$4 \
      --set protocol.final_axial_strain=1e-4 --set output.packing_file="$work/packing_$3.txt" \
      -o "$work/prepare_$3"
  fi
}
sizes="1000 10000"
if [[ "${QUICK:-0}" != 1 ]]; then
  recompact 10000 "5 2 1" 100000 0.2
  sizes="$sizes 100000"
  if [[ "${LARGE:-0}" = 1 ]]; then
    recompact 100000 "1 2 2" 400000 30
    sizes="$sizes 400000"
  fi
fi
bench() { # packing tile threads wet
  local json=""
  if [[ -n "${BENCH_RESULTS:-}" ]]; then
    json="$BENCH_RESULTS/dem_step_$1_t$3_$([[ $4 = 1 ]] && echo wet || echo dry).json"
  fi
  PENDULAR_BENCH_PACKING="$work/packing_$1.txt" PENDULAR_BENCH_TILE=$2 OMP_NUM_THREADS=$3 \
  PENDULAR_BENCH_WET=$4 /usr/bin/time -f "%M" -o "$work/rss" "$build/bench/bench_dem_step" \
    --benchmark_format=json 2>/dev/null |
    /usr/bin/python3 bench/format_dem_bench.py "$3" "$4" "$work/rss" $json
}
for t in 1 2; do
  for n in $sizes; do bench $n 1,1,1 $t 0; done
done
bench 10000 1,1,1 2 1
