#!/usr/bin/env bash
# The test command of the README (and of CI): installs what is missing, then
#   1. builds the Release configuration in build/ and runs every test suite with ctest;
#   2. builds the same with AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/ and runs
#      the whole suite again there (HANIM_TEST_SANITIZE=0 skips it);
#   3. builds the libFuzzer targets with clang in build-fuzz/ and runs each for
#      HANIM_TEST_FUZZ_SECONDS (default 60; 0 skips it) — scripts/fuzz.sh, which fails on any finding.
# Extra arguments are passed to both ctest runs (e.g. -R Ogre).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/install-deps.sh
jobs="$(nproc)"

run_suite() {  # build-dir, extra cmake args...
  local dir="$1"; shift
  cmake -S . -B "$dir" -G Ninja "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
  (cd "$dir" && ctest -j "$jobs" --output-on-failure --timeout 900 "${ctest_args[@]}")
}

ctest_args=("$@")
echo "== Release build and tests ($here/build)"
run_suite "${HANIM_BUILD_DIR:-build}" -DCMAKE_BUILD_TYPE=Release

if [ "${HANIM_TEST_SANITIZE:-1}" = "1" ]; then
  echo "== ASan+UBSan build and tests ($here/build-asan)"
  # tests/asan.supp: reports inside system libraries (by the library calling the interceptor)
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:suppressions=$here/tests/asan.supp"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  export LSAN_OPTIONS="suppressions=$here/tests/lsan.supp:print_suppressions=0"
  run_suite build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHANIM_SANITIZE=ON -DHANIM_BUILD_BENCH=OFF
fi

fuzz_seconds="${HANIM_TEST_FUZZ_SECONDS:-60}"
if [ "$fuzz_seconds" != "0" ]; then
  echo "== libFuzzer targets, ${fuzz_seconds}s each ($here/build-fuzz)"
  bash scripts/fuzz.sh "$fuzz_seconds"
fi
