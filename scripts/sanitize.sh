#!/usr/bin/env bash
# Builds walksim with AddressSanitizer and UndefinedBehaviorSanitizer (build-asan/) and runs
# every test under them (but the allocation count, which stands in for malloc); any finding
# fails the run. Slower than the plain suite (physics runs two to three times slower), so CI
# runs the plain one; run this before a release.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWALKSIM_SANITIZE=ON \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake --build build-asan
# llvmpipe and Qt keep some memory to the end of the process: leaks are not findings here
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j"$(nproc)"
