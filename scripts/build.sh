#!/usr/bin/env bash
# Installs missing dependencies, configures (Release) and builds pendular into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
preset=${PENDULAR_PRESET:-release}
[[ -f build/CMakeCache.txt ]] || cmake --preset "$preset" >/dev/null
# The filter may print nothing (grep then exits 1): only the build's own status counts, so that
# a failed build stops here instead of leaving the previous executables to be tested.
cmake --build build -j"$(nproc)" 2>&1 | { grep -Ev '^\[ *[0-9]+%\]|^-- ' || true; } ||
    { echo "pendular: build failed" >&2; exit 1; }
test -x build/apps/pendular/pendular || { echo "pendular: build failed" >&2; exit 1; }
