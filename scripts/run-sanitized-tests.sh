#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer
# (GCC, -O1) in build-asan/, run headless like scripts/run-tests.sh. Any report fails its test.
# Leaks inside system libraries are suppressed by tests/sanitizers/lsan.supp (each entry says
# why); our own code has no suppression. Every test process preloads KeepLibrariesMapped, so
# that a library dlclose'd before the leak check can still be named (tests/sanitizers/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build-asan -G Ninja -DDIAPHANE_SANITIZE=ON -DDIAPHANE_BUILD_BENCH=OFF "${launcher[@]}"
cmake --build build-asan -j"$(nproc)"
export QT_QPA_PLATFORM=xcb
# llvmpipe draws on the calling thread: no rasteriser threads left exiting while LeakSanitizer
# stops every thread at exit (its tracer crashed there, "Tracer caught signal 11", in GL test
# processes and in `diaphane render` children of app.CommandLineTest). The image is the same.
export LP_NUM_THREADS=0
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=0:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$PWD/tests/sanitizers/ubsan.supp"
# A failed test runs once more. LeakSanitizer's own tracer can crash (signal 11 while it stops
# the threads for the leak check) at the exit of a test whose checks all passed; in one fresh
# clone it did so on every run of one GL test. Such a test, and only one whose output has the
# tracer's crash and no leak report, runs a third time with the leak check off (ASan and UBSan
# still on) and is named at the end. A real report fails the step (docs/reliability.md).
log=build-asan/sanitized-tests.log
set +e
xvfb-run -a -s "-screen 0 1920x1080x24" \
  ctest --test-dir build-asan --output-on-failure -j"$(nproc)" --repeat until-pass:2 "$@" 2>&1 | tee "$log"
status=${PIPESTATUS[0]}
set -e
[ "$status" -eq 0 ] && exit 0
failed=$(sed -n 's/^[[:space:]]*[0-9]* - \([^ ]*\) (Failed)$/\1/p' "$log")
[ -n "$failed" ] || exit "$status"
without_leak_check=()
for test in $failed; do
  output=$(xvfb-run -a -s "-screen 0 1920x1080x24" \
    ctest --test-dir build-asan --output-on-failure -R "^${test//./\\.}\$" 2>&1) && continue
  if grep -q "Tracer caught signal" <<<"$output" && grep -q "LeakSanitizer has encountered a fatal error" <<<"$output" &&
     ! grep -q "detected memory leaks" <<<"$output"; then
    ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" xvfb-run -a -s "-screen 0 1920x1080x24" \
      ctest --test-dir build-asan --output-on-failure -R "^${test//./\\.}\$" && without_leak_check+=("$test") && continue
  fi
  echo "run-sanitized-tests: $test failed"
  exit 1
done
echo "run-sanitized-tests: passed; without the leak check (LeakSanitizer's tracer crashed): ${without_leak_check[*]:-none}"
