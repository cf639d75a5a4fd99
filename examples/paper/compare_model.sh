#!/usr/bin/env bash
# Model against the DEM (the paper's figs. 11-14).
# Usage: examples/paper/compare_model.sh DEM_DRY_15 DEM_DRY_30 DEM_DRY_60 [DEM_WET ...]
#   each argument a `pendular run -o OUTDIR` folder (capillary.mode read from its
#   scenario.resolved.toml). Calibrates the model on the dry runs, then runs the model on the
#   paths of all runs and writes out/model-compare/report.md and figures/fig11..fig14.
# Environment: PENDULAR (binary, default build/apps/pendular/pendular), OUT (default out).
set -euo pipefail
PENDULAR=${PENDULAR:-build/apps/pendular/pendular}
OUT=${OUT:-out}
dry=()
wet=()
for d in "$@"; do
  if grep -Eq '^mode *= *"dry"' "$d/scenario.resolved.toml" 2>/dev/null; then dry+=("$d"); else wet+=("$d"); fi
done
if [ ${#dry[@]} -gt 0 ]; then
  "$PENDULAR" model-calibrate "${dry[@]}" -o "$OUT/model-calibration"
  scenario=(--scenario "$OUT/model-calibration/calibrated.toml")
else
  scenario=()
fi
if [ ${#wet[@]} -gt 0 ] && [ ${#dry[@]} -gt 0 ]; then
  # capillary constant F_0 (and c) from the wet runs, plastic parameters kept from the dry fit
  "$PENDULAR" model-calibrate "${wet[@]}" "${scenario[@]}" --fit f0 -o "$OUT/model-calibration-wet"
  scenario=(--scenario "$OUT/model-calibration-wet/calibrated.toml")
fi
"$PENDULAR" model-compare "$@" "${scenario[@]}" -o "$OUT/model-compare"
echo "report: $OUT/model-compare/report.md"
