#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/*_fuzz.cpp, clang, ASan + UBSan) in build-fuzz/ and runs
# each for SECONDS (default 60) with seeds from tests/fuzz/seeds/, samples/, the project's tests and
# ../shared/corpus, and a dictionary per format (tests/fuzz/dict/).
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]        e.g. scripts/fuzz.sh 600 pha_link_fuzz
# A crash, leak, timeout or out-of-memory input lands in build-fuzz/findings/<target>/ and the
# script exits 1: fix it, then keep the input in tests/fuzz-regressions/<harness>/ (the normal
# suite replays it). Each target's final statistics (runs, coverage) are printed.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
secs="${1:-60}"; shift || true
build=build-fuzz
CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHANIM_FUZZ=ON \
  -DHANIM_BUILD_VIEWER=OFF -DHANIM_BUILD_BENCH=OFF -DHANIM_BUILD_TESTS=ON >/dev/null
targets=("$@")
if [ "${#targets[@]}" -eq 0 ]; then
  for f in tests/fuzz/*_fuzz.cpp; do targets+=("$(basename "$f" .cpp)"); done
fi
cmake --build "$build" --target "${targets[@]}"
shared="${HANIM_SHARED_DIR:-$here/../shared}"
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
export LSAN_OPTIONS="suppressions=$here/tests/lsan.supp:print_suppressions=0"
export TMPDIR="${TMPDIR:-/tmp}"
found=0
for t in "${targets[@]}"; do
  h="${t%_fuzz}"
  seeds="$build/seeds/$t"; rm -rf "$seeds"; mkdir -p "$seeds" "$build/findings/$t" "$build/corpus-$t"
  cp tests/fuzz/seeds/"$h"/* "$seeds"/ 2>/dev/null || true
  cp tests/fuzz-regressions/"$h"/* "$seeds"/ 2>/dev/null || true
  case "$h" in
    ogre_xml) dict=ogre; find tests -path tests/fuzz -prune -o -path tests/fuzz-regressions -prune -o \( -name "*.skeleton.xml" -o -name "*.mesh.xml" \) -size -64k -print | head -100 | xargs -r cp -t "$seeds" || true ;;
    pha_parser|pha_edit) dict=pha; find samples tests -path tests/fuzz -prune -o -path tests/fuzz-regressions -prune -o -name "*.pha" -print | head -200 | xargs -r cp -t "$seeds" || true ;;
    pha_link) dict=pha ;;
    pha_expression) dict=expression ;;
    bvh_reader) dict=bvh
       # the reader's own seeds and the corpus's captures (cut to -max_len by libFuzzer)
       [ -d "$shared/corpus/bvh" ] && find "$shared/corpus/bvh" -name '*.bvh' -exec cp -t "$seeds" {} + ;;
    vrml_reader|gzip_input) dict=vrml
       # the reader's own seeds (tests/fuzz/seeds/), the corpus's VRML, and the project's test files
       [ -d "$shared/corpus/x3d" ] && find "$shared/corpus/x3d" \( -name '*.wrl' -o -name '*.x3dv' \) -size -64k -exec cp -t "$seeds" {} +
       find samples tests -path tests/fuzz -prune -o -path tests/fuzz-regressions -prune -o \( -name "*.wrl" -o -name "*.x3dv" \) -size -64k -print | head -100 | xargs -r cp -t "$seeds" || true ;;
    *) dict=x3d
       # small inputs: the targets convert or validate a whole scene per run
       [ -d "$shared/corpus/x3d" ] && find "$shared/corpus/x3d" -name '*.x3d' -size -16k -exec cp -t "$seeds" {} +
       find samples tests -path tests/fuzz -prune -o -path tests/fuzz-regressions -prune -o -name "*.x3d" -size -16k -print | head -200 | xargs -r cp -t "$seeds" || true ;;
  esac
  # Per target: the longest input, and libFuzzer's entropic scheduling off where its bookkeeping
  # was most of the time (x3d_convert: 45 % of the profile, twice the runs per second off, the same
  # coverage after 60 s; docs/reliability.md).
  maxlen=65536 extra=()
  case "$h" in
    x3d_convert) maxlen=16384 extra=(-entropic=0) ;;
    validator) maxlen=16384 ;;
  esac
  before=$(ls "$build/findings/$t" | grep -cv '^slow-unit-' || true)
  echo "== fuzz: $t for ${secs}s ($(ls "$seeds" | wc -l) seeds, dictionary $dict)"
  set +e
  "$build/tests/fuzz/$t" -max_total_time="$secs" -max_len="$maxlen" "${extra[@]}" -timeout=10 -rss_limit_mb=2048 \
    -dict="tests/fuzz/dict/$dict.dict" -artifact_prefix="$build/findings/$t/" -print_final_stats=1 \
    -close_fd_mask=3 "$build/corpus-$t" "$seeds" > "$build/findings/$t.log" 2>&1
  rc=$?
  set -e
  grep -E "^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::peak_rss_mb|stat::new_units_added)" "$build/findings/$t.log" || true
  grep -E "cov: [0-9]+" "$build/findings/$t.log" | tail -n 1 | sed -E 's/.*(cov: [0-9]+ ft: [0-9]+ corp: [^ ]+).*/final \1/'
  # crash-, leak-, timeout- and oom- inputs are findings; libFuzzer's slow-unit- reports are not
  after=$(ls "$build/findings/$t" | grep -cv '^slow-unit-' || true)
  if [ "$rc" -ne 0 ] || [ "$after" -gt "$before" ]; then
    found=1
    echo "fuzz: $t FOUND A PROBLEM (exit $rc); see $build/findings/$t.log and $build/findings/$t/"
    grep -E "ERROR|SUMMARY|Test unit written" "$build/findings/$t.log" | head -n 10
  fi
done
exit "$found"
