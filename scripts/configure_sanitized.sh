#!/usr/bin/env bash
# Configures the one sanitized build that serves both the sanitized suite (scripts/test.sh
# --sanitize) and the libFuzzer targets (scripts/fuzz.sh): clang with AddressSanitizer +
# UndefinedBehaviorSanitizer (-fno-sanitize-recover=all) in every library, plus libFuzzer's
# coverage instrumentation (-DSA_FUZZ=ON: -fsanitize=fuzzer-no-link), so the fuzz targets link
# the libraries the tests ran instead of compiling the project a second time.
#   scripts/configure_sanitized.sh BUILD_DIR
# -O1 (ASan's own recommendation): the sanitized code still runs the suite in minutes, and it
# compiles in about half the time of -O3 (ppo/learner.cc: 58 s against 127 s on 2 busy cores).
# -DSA_PPO_NATIVE=OFF: one instruction set for every translation unit. The learner's -march=native
# file instantiates Eigen's templates (GEMM kernels, aligned allocation) with AVX under the same
# names as the baseline files' instances, and the linker keeps one of each: at -O1, where less is
# inlined, the IK ran the learner's AVX kernel on 16-byte aligned buffers and an Eigen matrix
# allocated by one instance was freed by the other (UBSan misaligned load, ASan bad-free). The
# learner's baseline path (its SSE2 fallback) is what this build checks.
# -g1: line numbers in the reports.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: scripts/configure_sanitized.sh BUILD_DIR}
generator=()
# Ninja when the folder is new or already Ninja's (a folder keeps the generator it was made with).
if command -v ninja >/dev/null && { [[ ! -f $build/CMakeCache.txt ]] || [[ -f $build/build.ninja ]]; }; then
  generator=(-G Ninja)
fi
cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DSA_SANITIZE=ON -DSA_FUZZ=ON -DSA_PPO_NATIVE=OFF \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS=-g1 -DCMAKE_C_FLAGS=-g1 \
  "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELEASE=-O1 -DNDEBUG" >/dev/null
