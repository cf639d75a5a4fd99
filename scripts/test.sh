#!/usr/bin/env bash
# Builds pendular and runs the whole test suite (ctest: unit, consistency, validation,
# python, package, format). Extra arguments go to ctest, e.g. -L unit.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" "$@"
