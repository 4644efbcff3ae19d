#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for SECONDS (default 60)
# with seed corpora from samples/, the project's tests and ../shared/corpus.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]      Findings land in build-fuzz/findings/<target>/.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
secs="${1:-60}"; shift || true
build=build-fuzz
CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHANIM_FUZZ=ON \
  -DHANIM_BUILD_VIEWER=OFF -DHANIM_BUILD_BENCH=OFF >/dev/null
targets=("$@")
if [ "${#targets[@]}" -eq 0 ]; then
  for f in tests/fuzz/*_fuzz.cpp; do targets+=("$(basename "$f" .cpp)"); done
fi
cmake --build "$build" --target "${targets[@]}"
shared="${HANIM_SHARED_DIR:-$here/../shared}"
for t in "${targets[@]}"; do
  seeds="$build/seeds/$t"; mkdir -p "$seeds" "$build/findings/$t" "$build/corpus-$t"
  case "$t" in
    ogre_xml_fuzz) find samples tests -name '*.skeleton.xml' -o -name '*.mesh.xml' 2>/dev/null | head -200 | xargs -r cp -t "$seeds" ;;
    pha_*) find samples tests -name '*.pha' 2>/dev/null | head -200 | xargs -r cp -t "$seeds" ;;
    *) [ -d "$shared/corpus/x3d" ] && cp "$shared"/corpus/x3d/*.x3d "$seeds"/ 2>/dev/null || true
       find samples tests -name '*.x3d' 2>/dev/null | head -200 | xargs -r cp -t "$seeds" ;;
  esac
  dict=tests/fuzz/xml.dict
  echo "fuzz: $t for ${secs}s"
  "$build/tests/fuzz/$t" -max_total_time="$secs" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
    -dict="$dict" -artifact_prefix="$build/findings/$t/" -print_final_stats=1 "$build/corpus-$t" "$seeds" \
    2>&1 | tail -n 15
done
