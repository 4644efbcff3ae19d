#!/usr/bin/env bash
# Regenerates the pictures in docs/img from the samples with the tools of a build:
#   bash scripts/gen-doc-images.sh [BUILD_DIR]      (default: build)
# blend_turn_cosine.png, blend_turn_linear.png: `pha analyze --plot` around the sample walk's
# turn (docs/blending.md); viewer_walk.png, viewer_dance.png: `pha-view --screenshot` of the
# sample walk and of the parallel dance on the sample humanoid Mira (docs/viewer.md). pha-view
# starts its own Xvfb (DISPLAY is unset for it), so the pictures need no display and are drawn by
# the same software OpenGL everywhere. studio_walk.png, studio_dance.png: `pha-studio --screenshot`
# of the whole editor window on the sample walk and on the dance's parallel (docs/pha-studio.md).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$here/build}" && pwd)"
img="$here/docs/img"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cd "$here"  # the programs' paths as the pictures show them: relative to the repository
programs="samples/programs"
"$build/converters/x3d2ogre" samples/humanoids/Mira.x3d -o "$tmp" >/dev/null 2>&1
mira="$tmp/Mira"
analyze() { "$build/pha/pha" analyze "$programs/Walks.pha" --model "$mira.skeleton.xml" --force "$@" >/dev/null; }
analyze --from 10.5 --to 16 --plot "$img/blend_turn_cosine.png"
analyze --from 10.5 --to 16 --weight linear --plot "$img/blend_turn_linear.png"
view() { env -u DISPLAY "$build/viewer/pha-view" "$@" --model "$mira.mesh.xml" --offscreen --size 800x600 --force >/dev/null; }
view "$programs/Walks.pha" --time 3.2 --screenshot "$img/viewer_walk.png"
view "$programs/dance/Dance.pha" --root "$programs" --time 3.75 --screenshot "$img/viewer_dance.png"
studio() { env -u DISPLAY "$build/viewer/pha-studio" "$@" --model "$mira.mesh.xml" --size 1280x800 --force >/dev/null 2>&1; }
studio "$programs/Walks.pha" --time 3.2 --screenshot "$img/studio_walk.png"
studio "$programs/dance/Dance.pha" --root "$programs" --procedure walk_and_wave --time 1.5 --screenshot "$img/studio_dance.png"
ls -l "$img"/blend_turn_cosine.png "$img"/blend_turn_linear.png "$img"/viewer_walk.png "$img"/viewer_dance.png \
  "$img"/studio_walk.png "$img"/studio_dance.png
