#!/usr/bin/env bash
# Installs missing dependencies, configures and builds pendular.
#   PENDULAR_PRESET=release (default) | ci | portable | avx2 | sanitize   (CMakePresets.json)
# Each preset builds into its own folder (build/ for release and ci, build-<preset>/ for the
# others: scripts/build_dir.sh); the preset is applied at every call, so switching presets
# never reuses another configuration's cache. A failed build fails this script.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
preset=${PENDULAR_PRESET:-release}
dir=$(bash scripts/build_dir.sh "$preset")
cmake --preset "$preset" >/dev/null
set +e
cmake --build "$dir" -j"$(nproc)" 2>&1 | grep -Ev '^\[ *[0-9]+%\]|^-- '
status=${PIPESTATUS[0]}
set -e
if [[ $status -ne 0 ]]; then
  echo "pendular: build failed (preset $preset, $dir)" >&2
  exit 1
fi
test -x "$dir/apps/pendular/pendular" || { echo "pendular: build failed" >&2; exit 1; }
