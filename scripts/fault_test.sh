#!/usr/bin/env bash
# Fault injection: a wet run killed with SIGKILL at random moments and resumed (and killed
# again) must end in the state of the uninterrupted run, bit for bit, with the same series.
#   bash scripts/fault_test.sh [BUILD_DIR]            (default build)
# Suction mode with the exact (table-backed Laplace-Young) bridges, on 2 threads: one
# reference run, then FAULT_KILLS (10) runs killed and resumed; then one volume-mode run the
# same way, with an empty table cache; then one suction run resumed on 1 thread instead of 2.
# Every fourth kill waits for a checkpoint being written (its .tmp file) instead
# of a delay. Checkpoints come every 500 steps and every second of wall time, so resumes
# start from steps that depend on the machine's speed. The kill delays are fractions of the
# reference's duration drawn from bash's RANDOM seeded with FAULT_SEED (1): the same
# fractions each time, not the same steps.
# Exits 1 on any mismatch; the last line says PASS or FAIL. The runs go in a temporary folder
# under BUILD_DIR (or FAULT_WORK_DIR), removed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build}/apps/pendular/pendular
[[ -x "$bin" ]] || { echo "fault_test: $bin is missing (build first)" >&2; exit 2; }
kills=${FAULT_KILLS:-10}
RANDOM=${FAULT_SEED:-1}
# On a real disk, so that a checkpoint's fsync leaves the .tmp file there long enough to be
# caught (tmpfs makes it instant).
work=$(mktemp -d "${FAULT_WORK_DIR:-$PWD/${1:-build}}/fault-test.XXXXXX")
pid=""
trap '[[ -n "$pid" ]] && kill -KILL "$pid" 2>/dev/null; rm -rf "$work"' EXIT
export PENDULAR_CACHE_DIR="$work/cache"
# Waiting threads sleep rather than spin: the kill loop and other jobs share the cores (the
# results do not depend on it).
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
threads=(--threads 2)
resume_threads=(--threads 2)
note=""
scenario=(--set sample.spheres=800 --set protocol.final_axial_strain=0.006
          --set capillary.model='"exact"' --set output.fabric_strains=[]
          --set output.checkpoint.every=500 --set output.checkpoint.seconds=1)
flags=(--quiet --no-figures)

now_ms() { echo $(($(date +%s%N) / 1000000)); }
secs() { printf '%d.%02d' $(($1 / 1000)) $(($1 % 1000 / 10)); }
hash_of() {
  /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["state_hash"])' "$1"
}
newest_checkpoint() { compgen -G "$1/checkpoint_*.pndl" | sort | tail -n 1 || true; }
step_of() { basename "$1" | sed -E 's/checkpoint_0*([0-9]+).*/\1/'; }
# Uniform on [0, $1) ms, in `delay`: RANDOM read in this shell (a $(...) subshell reseeds it).
random_delay() { delay=$((RANDOM * $1 / 32768)); }
# SIGKILL, then reap it at once, quietly (else bash reports the killed job on stderr); its
# exit status in `rc`.
kill_now() {
  kill -KILL "$1" 2>/dev/null || true
  rc=0
  { wait "$1"; } 2>/dev/null || rc=$?
  pid=""
}

# Waits until `pid` ends or `ms` milliseconds pass; returns 0 if it is still running.
alive_after() {
  local pid=$1 until=$(($(now_ms) + $2))
  while kill -0 "$pid" 2>/dev/null; do
    (($(now_ms) >= until)) && return 0
    sleep 0.01
  done
  return 1
}
# Waits (spinning: a write lasts milliseconds) until `pid` has a checkpoint's .tmp file open
# in `dir`; returns 0 if it is still running.
alive_in_checkpoint() {
  local pid=$1 dir=$2
  while kill -0 "$pid" 2>/dev/null; do
    compgen -G "$dir/*.pndl.tmp" >/dev/null && return 0
  done
  return 1
}

declare -A ref_hash ref_dir ref_ms
reference() {
  local mode=$1 out="$work/ref-$1" t0
  t0=$(now_ms)
  "$bin" run "${flags[@]}" "${threads[@]}" "${scenario[@]}" --set capillary.mode="\"$mode\"" \
    -o "$out" >/dev/null
  ref_ms[$mode]=$(($(now_ms) - t0))
  ref_dir[$mode]=$out
  ref_hash[$mode]=$(hash_of "$out/summary.json")
  echo "fault_test: $mode reference: $(secs "${ref_ms[$mode]}") s, state_hash ${ref_hash[$mode]}"
}

# Run `k` of `mode`: started, killed at least once, resumed (and maybe killed again) until it
# completes, then compared with the reference. Returns 1 on a mismatch.
trial() {
  local mode=$1 k=$2 out="$work/$1-$2" t0 rc ckpt delay hash tmp
  local attempt=0 killed=0 log=""
  t0=$(now_ms)
  while :; do
    ckpt=$(newest_checkpoint "$out")
    if [[ -z "$ckpt" ]]; then
      "$bin" run "${flags[@]}" "${threads[@]}" "${scenario[@]}" \
        --set capillary.mode="\"$mode\"" -o "$out" >/dev/null 2>"$out.stderr" &
      log+=" start;"
    else
      "$bin" run --resume "$out" "${flags[@]}" "${resume_threads[@]}" >/dev/null \
        2>"$out.stderr" &
      log+=" resume at $(step_of "$ckpt");"
    fi
    pid=$!
    rc=""
    # The first attempt is always killed, the later ones half the time and sooner.
    if ((attempt == 0)) && ((k % 4 == 0)); then
      random_delay "${ref_ms[$mode]}"
      if alive_after "$pid" "$delay" &&
        alive_in_checkpoint "$pid" "$out"; then
        kill_now "$pid"
        killed=1
        tmp=$(compgen -G "$out/*.pndl.tmp" | head -n 1 || true)
        if [[ -n "$tmp" ]]; then
          log+=" killed writing checkpoint $(step_of "$tmp");"
        else
          log+=" killed just after writing a checkpoint;"
        fi
      fi
    elif ((attempt == 0 || RANDOM % 2 == 0)); then
      random_delay $((attempt == 0 ? ref_ms[$mode] : ref_ms[$mode] / 2))
      if alive_after "$pid" "$delay"; then
        kill_now "$pid"
        killed=1
        log+=" killed at $(secs "$delay") s;"
      fi
    fi
    if [[ -z "$rc" ]]; then
      rc=0
      { wait "$pid"; } 2>/dev/null || rc=$?
      pid=""
    fi
    attempt=$((attempt + 1))
    if ((rc == 0 && !killed)); then # it ended before the kill: again, with another delay
      rm -rf "$out"
      attempt=0
      log+=" ended first;"
      continue
    fi
    ((rc == 0)) && break
    if ((rc != 137)); then
      log+=" exit $rc: $(tail -n 1 "$out.stderr");"
      break
    fi
  done
  hash=none
  [[ -f "$out/summary.json" ]] && hash=$(hash_of "$out/summary.json")
  local verdict=PASS
  if [[ "$hash" != "${ref_hash[$mode]}" ]]; then
    verdict="FAIL (state_hash $hash)"
  elif ! cmp -s "$out/series.csv" "${ref_dir[$mode]}/series.csv"; then
    verdict="FAIL (series.csv differs)"
  fi
  echo "fault_test: $mode run $k$note:$log $verdict in $(secs $(($(now_ms) - t0))) s"
  [[ $verdict == PASS ]]
}

passed=0
total=0
tally() { total=$((total + 1)); if "$@"; then passed=$((passed + 1)); fi; }
reference suction
for ((k = 1; k <= kills; k++)); do tally trial suction "$k"; done
reference volume
# With a cache of its own, empty: its first attempt builds the tables again, and the kill may
# land while they are built or written to the cache.
PENDULAR_CACHE_DIR="$work/cold-cache" tally trial volume 1
# Resumed on another thread count than it was started and checkpointed with (docs/usage.md:
# the result does not depend on it).
resume_threads=(--threads 1)
note=" (resumed on 1 thread)"
tally trial suction "$((kills + 1))"
if ((passed == total)); then
  echo "fault_test: PASS ($passed/$total killed runs resumed into the reference state)"
  exit 0
fi
echo "fault_test: FAIL ($passed/$total killed runs resumed into the reference state)"
exit 1
