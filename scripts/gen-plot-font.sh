#!/usr/bin/env bash
# Regenerates pha/plot_font.inc (the glyph bitmaps of `pha analyze --plot`) from the Debian
# package fonts-dejavu-core with FreeType (libfreetype-dev); see scripts/gen_plot_font.cpp.
#   bash scripts/gen-plot-font.sh          rewrites pha/plot_font.inc
#   bash scripts/gen-plot-font.sh OUT.inc  writes OUT.inc instead (the test compares it)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$here/pha/plot_font.inc}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
g++ -O1 -std=c++17 $(pkg-config --cflags freetype2) "$here/scripts/gen_plot_font.cpp" \
  $(pkg-config --libs freetype2) -o "$tmp/gen_plot_font"
"$tmp/gen_plot_font" > "$tmp/plot_font.inc"
mv "$tmp/plot_font.inc" "$out"
echo "wrote $out"
