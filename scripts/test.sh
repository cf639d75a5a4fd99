#!/usr/bin/env bash
# Builds pendular and runs the whole test suite (ctest: unit, consistency, validation,
# python, package, format). Extra arguments go to ctest, e.g. -L unit.
# PENDULAR_PRESET selects the configuration as for scripts/build.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd "$(bash scripts/build_dir.sh "${PENDULAR_PRESET:-release}")"
ctest --output-on-failure -j"$(nproc)" "$@"
