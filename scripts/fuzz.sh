#!/usr/bin/env bash
# Fuzzes the session, config and robot-description parsers with libFuzzer (clang, with
# AddressSanitizer and UndefinedBehaviorSanitizer) from seed corpora (the shipped sessions, the
# shipped and test robots, tests/fuzz/corpus/config), SECONDS seconds each (default 600), one harness per core. A crash, a sanitizer report, a hang
# (over 10 s on one input) or a broken promise of the parser (an error without the file name,
# accepted parameters that do not validate, a non-finite number in a parsed session) is a
# finding: it is saved under build-fuzz/findings/ and the script fails.
#   ./scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
SECS=${1:-600}
./scripts/install-deps.sh clang libclang-rt-14-dev
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWALKSIM_FUZZ=ON \
  -DWALKSIM_SANITIZE=ON > /dev/null
cmake --build build-fuzz --target fuzz_session fuzz_config fuzz_robot
mkdir -p build-fuzz/findings
status=0
pids=()
declare -A seeds=([session]=assets/sessions [config]=tests/fuzz/corpus/config [robot]="assets/robots tests/assets")
for h in session config robot; do
  work=build-fuzz/corpus-$h
  mkdir -p "$work" "build-fuzz/findings/$h"
  # the grown corpus is kept between runs; the seeds are read, never written
  ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "./build-fuzz/tests/fuzz/fuzz_$h" "$work" ${seeds[$h]} -max_total_time="$SECS" -timeout=10 -rss_limit_mb=2048 \
    -max_len=16384 -artifact_prefix="build-fuzz/findings/$h/" -print_final_stats=1 > "build-fuzz/fuzz-$h.log" 2>&1 &
  pids+=($!)
done
for i in 0 1 2; do
  h=$(echo session config robot | cut -d' ' -f$((i + 1)))
  if wait "${pids[$i]}"; then
    echo "fuzz_$h: no finding ($(grep -o 'stat::number_of_executed_units: [0-9]*' "build-fuzz/fuzz-$h.log" | awk '{print $2}') inputs in ${SECS} s)"
  else
    echo "fuzz_$h: FINDING, see build-fuzz/fuzz-$h.log and build-fuzz/findings/$h/"; status=1
  fi
done
exit $status
