#!/usr/bin/env bash
# The long fuzzing campaign: builds the sanitize preset (ASan + UBSan, build-sanitize/) and runs
# pendular_fuzz on each parser, FUZZ_RUNS inputs per target (default 100 000), one process per
# target so that a crash in one leaves the others' figures. Prints per target: inputs,
# accepted, refused, findings, seconds. Findings go to build-sanitize/fuzz-findings/ (one file
# per input; replay one with `pendular_fuzz --target T --replay FILE`). Exits 1 on a finding.
#   bash bench/fuzz.sh
#   FUZZ_RUNS=20000 FUZZ_SEED=7 FUZZ_TARGETS="scenario packing" PENDULAR_BUILD=build-sanitize \
#     bash bench/fuzz.sh        # PENDULAR_BUILD: use that build, build nothing
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ -z "${PENDULAR_BUILD:-}" ]]; then PENDULAR_PRESET=sanitize bash scripts/build.sh; fi
build=${PENDULAR_BUILD:-build-sanitize}
fuzz=$build/tests/fuzz/pendular_fuzz
[[ -x "$fuzz" ]] || { echo "fuzz: $fuzz is missing (build first)" >&2; exit 1; }
export FUZZ_RUNS=${FUZZ_RUNS:-100000}
export OMP_NUM_THREADS=1
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
findings=$build/fuzz-findings
status=0
printf '%-12s %8s %9s %8s %9s %9s\n' target inputs accepted refused findings seconds
for target in ${FUZZ_TARGETS:-scenario packing checkpoint bridge_args}; do
  set +e
  out=$("$fuzz" --target "$target" --seed "${FUZZ_SEED:-1}" --findings "$findings" 2>"$build/fuzz-$target.log")
  rc=$?
  set -e
  row=$(echo "$out" | awk -v t="$target" '$1 == t')
  if [[ -n "$row" ]]; then echo "$row"; else printf '%-12s died (status %d)\n' "$target" "$rc"; fi
  if [[ $rc -ne 0 ]]; then
    status=1
    echo "fuzz: $target: findings (status $rc): see $build/fuzz-$target.log and $findings/" >&2
  fi
done
exit $status
