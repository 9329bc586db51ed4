#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) in the sanitized build, build-asan/ (scripts/configure_sanitized.sh:
# clang, ASan + UBSan, leak checking on; the sanitized suite shares its objects) and
# runs each on its committed seed corpus (fuzz/corpus/<target>/).
#   scripts/fuzz.sh --smoke            every target for 20 s (CI: .ci/run)
#   scripts/fuzz.sh --runs 1000000     every target for 1M executions (the benchmark; with
#                                      --seconds S as well, whichever comes first)
#   scripts/fuzz.sh --seconds S [T...] the named targets (default all) for S seconds each
#   NO_BUILD=1 scripts/fuzz.sh ...    run the targets as built
# Prints one line per target: executions, executions per second, new coverage units, findings.
# A finding (crash, sanitizer report, leak, uncaught non-InputError exception, hang over 10 s,
# out of memory) stops that target, leaves its input in build-asan/artifacts/<target>/ and makes
# the script exit 1. New inputs go to build-asan/corpus/<target>/, never into fuzz/corpus/.
# The hang limit (-timeout=10) is wall-clock time: on an oversubscribed machine, or at a low
# priority (nice, a niced autogroup), a starved target can report a false timeout; rerun the input
# alone (build-asan/fuzz/<target> INPUT) to tell, and run the benchmark at normal priority.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=-1
seconds=0
while [[ ${1:-} == --* ]]; do
  case $1 in
    --smoke) seconds=20; shift ;;
    --runs) runs=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    *) echo "usage: scripts/fuzz.sh --smoke | --runs N | --seconds S [target ...]" >&2; exit 2 ;;
  esac
done
if (( runs < 0 && seconds == 0 )); then
  echo "usage: scripts/fuzz.sh --smoke | --runs N | --seconds S [target ...]" >&2
  exit 2
fi
all=(fuzz_env_config fuzz_train_config fuzz_robot_config fuzz_task_model fuzz_notation
     fuzz_policy_file fuzz_checkpoint)
targets=("$@")
(( ${#targets[@]} )) || targets=("${all[@]}")

# The sanitized suite's build (scripts/test.sh --sanitize): after it, only the targets link.
build=${BUILD_DIR:-build-asan}
if [[ -z ${NO_BUILD:-} ]]; then  # NO_BUILD=1: run the targets as built
  scripts/configure_sanitized.sh "$build"
  cmake --build "$build" -j "$(nproc)" --target "${targets[@]}" >/dev/null
fi

supp=$PWD/tests/sanitizers
# Findings inside uninstrumented Debian libraries (HDF5) are suppressed by name (lsan.supp).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$supp/lsan.supp:print_suppressions=0}
export SA_SOURCE_DIR=$PWD

declare -A extra_seeds=([fuzz_policy_file]=models/policies)
status=0
printf '%-20s %12s %10s %8s %6s %s\n' target executions exec/s seconds new findings
for t in "${targets[@]}"; do
  work=$build/corpus/$t
  art=$build/artifacts/$t/
  log=$build/logs/$t.log
  mkdir -p "$work" "$art" "$(dirname "$log")"
  args=(-timeout=10 -rss_limit_mb=2560 -print_final_stats=1 -artifact_prefix="$art")
  (( runs >= 0 )) && args+=(-runs="$runs")
  (( seconds > 0 )) && args+=(-max_total_time="$seconds")
  [[ -f fuzz/dict/$t.dict ]] && args+=(-dict=fuzz/dict/$t.dict)
  seeds=(fuzz/corpus/"$t")
  [[ -n ${extra_seeds[$t]:-} ]] && seeds+=("${extra_seeds[$t]}")
  start=$(date +%s)
  rc=0
  "$build/fuzz/$t" "${args[@]}" "$work" "${seeds[@]}" >"$log" 2>&1 || rc=$?
  wall=$(( $(date +%s) - start ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  added=$(sed -n 's/^stat::new_units_added: *//p' "$log" | tail -1)
  findings=$(find "$art" -type f | wc -l)
  if (( rc != 0 )) && (( findings == 0 )); then findings=1; fi
  printf '%-20s %12s %10s %8s %6s %s\n' "$t" "${execs:-?}" "${rate:-?}" "$wall" "${added:-?}" "$findings"
  if (( rc != 0 || findings != 0 )); then
    status=1
    echo "  $t: exit $rc, see $log and $art" >&2
    grep -m3 -E "ERROR|SUMMARY|terminate|deadly" "$log" | sed 's/^/  /' >&2 || true
  fi
done
exit $status
