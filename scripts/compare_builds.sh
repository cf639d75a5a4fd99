#!/usr/bin/env bash
# Runs a short dry and a short wet experiment with the pendular binary of each build folder
# given (default: build build-portable build-avx2) and compares their state hashes
# (summary.json): every configuration must give the same numbers, bit for bit.
#   bash scripts/compare_builds.sh [BUILD_DIR ...]
set -euo pipefail
cd "$(dirname "$0")/.."
dirs=("$@")
((${#dirs[@]})) || dirs=(build build-portable build-avx2)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
short=(--quiet --no-figures --threads 2 --set sample.spheres=400
       --set protocol.final_axial_strain=0.005 --set numerics.density_scaling=true)
status=0
for mode in dry suction volume; do
  ref=""
  for d in "${dirs[@]}"; do
    bin="$d/apps/pendular/pendular"
    [[ -x "$bin" ]] || { echo "compare_builds: $bin is missing" >&2; exit 1; }
    PENDULAR_CACHE_DIR="$work/cache" "$bin" run "${short[@]}" --set capillary.mode=$mode \
      -o "$work/$mode-${d//\//_}" >/dev/null
    hash=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["state_hash"])' \
      "$work/$mode-${d//\//_}/summary.json")
    echo "$mode  $d  state_hash $hash"
    if [[ -z "$ref" ]]; then
      ref=$hash
    elif [[ "$hash" != "$ref" ]]; then
      echo "compare_builds: $mode run of $d differs from ${dirs[0]}" >&2
      status=1
    fi
  done
done
exit $status
