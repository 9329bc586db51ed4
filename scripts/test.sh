#!/usr/bin/env bash
# The project's test command: set-up, configure, build (Release, warnings on), run the tests.
#   scripts/test.sh [ctest args]             the suite in build/ (BUILD_DIR overrides)
#   scripts/test.sh --sanitize [ctest args]  the whole suite again under AddressSanitizer +
#                                            UndefinedBehaviorSanitizer (-fno-sanitize-recover=all,
#                                            leak checking on) in build-asan/, clang (CI: .ci/run)
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=0
if [[ ${1:-} == --sanitize ]]; then
  sanitize=1
  shift
fi
scripts/setup.sh
# Idle OpenMP threads that spin starve the working ones when the two vCPUs are shared.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
if (( sanitize )); then
  build=${BUILD_DIR:-build-asan}
  # clang, ASan + UBSan + libFuzzer's coverage in every library: the same build the fuzz targets
  # link (scripts/fuzz.sh). MuJoCo, OpenMP, HDF5 and yaml-cpp come from Debian, uninstrumented;
  # findings inside them are suppressed by name in tests/sanitizers/ (none of the project's own
  # code is).
  scripts/configure_sanitized.sh "$build"
  supp=$PWD/tests/sanitizers
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0:strict_string_checks=1:check_initialization_order=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp}
  export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$supp/lsan.supp:print_suppressions=0}
  # Per test: the slowest sanitized test takes about a minute (docs/reliability.md); a hang is
  # caught within five.
  timeout=300
  # The MPI tests run in the plain suite only: under mpirun, Open MPI's uninstrumented runtime
  # leaks allocations from plugins it has unloaded ("<unknown module>" frames), which LeakSanitizer
  # cannot attribute to a library to suppress.
  exclude=(-E '^Mpi')
  echo "test.sh --sanitize: the MPI tests (^Mpi) are left to the plain suite" >&2
else
  exclude=()
  build=${BUILD_DIR:-build}
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  # Per test: the slowest plain test takes under 10 s; a hang is caught within two minutes.
  timeout=120
fi
cmake --build "$build" -j "$(nproc)"
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" --timeout "$timeout" "${exclude[@]}" "$@"
# What the run did not judge: the count of skipped tests and each one's GTEST_SKIP reason (from
# $build/Testing/Temporary/LastTest.log; --output-on-failure shows none), failing on a skip that is
# not on the short list in tests/allowed_skips.txt. Then every test named in README.md and docs/
# must be a test of the suite.
status=0
/usr/bin/python3 scripts/report_skips.py "$build" || status=1
# The docs cite the plain suite's tests (the sanitized build has no asan.* duplicates): checked once.
if (( ! sanitize )); then
  /usr/bin/python3 scripts/check_doc_tests.py "$build" || status=1
fi
exit "$status"
