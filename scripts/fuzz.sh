#!/usr/bin/env bash
# libFuzzer campaigns on every input format (tests/fuzz/, docs/reliability.md).
#
#   scripts/fuzz.sh                  every harness, 10^6 runs each, one at a time
#   scripts/fuzz.sh --runs N [H...]  N runs of the named harnesses (sad scenario
#                                    include calibration csv_replay scenery obj)
#   scripts/fuzz.sh --smoke          the test command's bounded smoke: a few
#                                    thousand runs each, ~20 s per harness at most
#
# Builds build-fuzz/ with clang, ASan and UBSan (PHEAGLE_FUZZ=ON). The corpus
# grows in build-fuzz/corpus/<harness>/, seeded from tests/fuzz/corpus/<harness>/
# (the shipped files of each format); crashes land in build-fuzz/findings/.
# Exit status: 0 when no harness found anything, 1 otherwise; 0 with a
# message when clang or libFuzzer is missing.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=1000000
max_time=0
harnesses=()
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --smoke) runs=3000; max_time=20; shift ;;
    *) harnesses+=("$1"); shift ;;
  esac
done
[ ${#harnesses[@]} -gt 0 ] || harnesses=(sad scenario include calibration csv_replay scenery obj)

if ! command -v clang++ >/dev/null; then
  echo "fuzz: skipped: clang++ is not installed (apt-get install clang libclang-rt-14-dev)"
  exit 0
fi
if ! echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }' |
    clang++ -x c++ -fsanitize=fuzzer - -o /dev/null 2>/dev/null; then
  echo "fuzz: skipped: clang cannot link libFuzzer (apt-get install libclang-rt-14-dev)"
  exit 0
fi

out="$root/build-fuzz"
CC=clang CXX=clang++ cmake -S "$root" -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPHEAGLE_FUZZ=ON \
  -DPHEAGLE_BUILD_TESTS=OFF -DPHEAGLE_BUILD_BENCH=OFF >/dev/null
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --build "$out" -j "$(nproc)" --target "${targets[@]}"

export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
mkdir -p "$out/findings"
status=0
for h in "${harnesses[@]}"; do
  corpus="$out/corpus/$h"
  mkdir -p "$corpus"
  cp -n "$root/tests/fuzz/corpus/$h/"* "$corpus/" 2>/dev/null || true
  args=(-runs="$runs" -max_len=65536 -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$out/findings/$h-"
        -print_final_stats=1)
  [ "$max_time" = 0 ] || args+=(-max_total_time="$max_time")
  log="$out/findings/$h.log"
  start=$(date +%s)
  if nice -n 19 "$out/tests/fuzz/fuzz_$h" "${args[@]}" "$corpus" >"$log" 2>&1; then
    done_runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz $h: $done_runs runs in $(( $(date +%s) - start )) s, no finding (corpus $(ls "$corpus" | wc -l) files)"
  else
    echo "fuzz $h: FINDING (see $log and $out/findings/$h-*)"
    tail -30 "$log"
    status=1
  fi
done
exit $status
