#!/usr/bin/env bash
# The tests: set up, build, run every test (under a virtual X server, so the
# SDL2 window tests run on headless machines), then, in one clang debug build
# with AddressSanitizer, UBSan and libFuzzer's coverage (PHEAGLE_FUZZ=ON), the
# core tests again and a bounded fuzz smoke of every input format
# (scripts/fuzz.sh --smoke, a few seconds per harness).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh" "$root/build"
jobs=$(nproc)
run_ctest() {
  if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
    xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir "$1" --output-on-failure -j "$jobs" "${@:2}"
  else
    ctest --test-dir "$1" --output-on-failure -j "$jobs" "${@:2}"
  fi
}
run_ctest "$root/build"
if [ "${PHEAGLE_SKIP_SANITIZE:-0}" != 1 ]; then
  # The core (framework, models, blocks, I/O, network) again with
  # AddressSanitizer and UBSan. Rendering under ASan exercises Mesa, not our
  # code, and the CLI and analysis suites repeat the core's paths, so they are
  # left to the release run above: this keeps the whole job inside CI's time.
  # The same build holds the fuzz harnesses (tests/fuzz): one cold build
  # serves both (docs/reliability.md, "Fuzzing").
  asan="$root/build-asan"
  CC=clang CXX=clang++ cmake -S "$root" -B "$asan" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DPHEAGLE_FUZZ=ON \
    -DPHEAGLE_BUILD_BENCH=OFF >/dev/null
  cmake --build "$asan" -j "$jobs" --target sim_tests fdm_tests control_tests sources_tests io_tests net_tests \
    fuzz_harnesses
  (
    export ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions="$root/tests/lsan.supp"
    run_ctest "$asan" -L "sim|fdm|control|sources|io|net"
  )
  "$root/scripts/fuzz.sh" --smoke --build "$asan"
fi
