#!/usr/bin/env bash
# The main job of the README: set up, build, then run the whole pipeline on the bundled samples:
#   1. convert the sample humanoids (X3D H-Anim) to OGRE XML with x3d2ogre (and to binary with
#      OgreXMLConverter), and the clip libraries with --clips-only;
#   2. validate the humanoids and the converted skeletons with hanim-validate;
#   3. link the original's example program (samples/programs/Walks.pha), print its timeline,
#      bake it onto a sample humanoid (OGRE, X3D, glTF) and validate the baked X3D; the same for
#      the language-2 samples (a morning routine with an intensity param, a dance variation);
#   4. write a picture of the humanoid mid-walk with pha-view (off-screen, under xvfb-run), and one
#      of the program editor pha-studio on the same program; resave the program with pha-studio
#      and check it is byte for byte the same.
# Outputs go to out/ (replaced on each run).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/install-deps.sh
build="${HANIM_BUILD_DIR:-build}"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)"
bin="$build"
out="$here/out"
rm -rf "$out"
mkdir -p "$out/models" "$out/bake"

step() { printf '\n== %s\n' "$*"; }

step "convert the sample humanoids (x3d2ogre)"
"$bin/converters/x3d2ogre" samples/humanoids/*.x3d -o "$out/models" --binary --report json > "$out/models/report.json"
ls -l "$out/models"

step "validate them (hanim-validate): X3D sources and converted OGRE skeletons"
"$bin/converters/hanim-validate" samples/humanoids/*.x3d "$out"/models/*.skeleton.xml

step "link the original's example program (pha timeline)"
"$bin/pha/pha" timeline samples/programs/Walks.pha

model_skel="$out/models/Mira.skeleton.xml"
model_mesh="${model_skel%.skeleton.xml}.mesh.xml"
step "bake it onto Mira (pha bake: OGRE, X3D, glTF) and validate the baked X3D"
"$bin/pha/pha" bake samples/programs/Walks.pha --model "$model_skel" -o "$out/bake/Walks.skeleton.xml" --format ogre
"$bin/pha/pha" bake samples/programs/Walks.pha --model "$model_mesh" -o "$out/bake/Walks.x3d" --format x3d
"$bin/converters/hanim-validate" "$out/bake/Walks.x3d"
"$bin/pha/pha" bake samples/programs/Walks.pha --model "$model_mesh" -o "$out/bake/Walks.glb" --format gltf
"$bin/pha/pha" analyze samples/programs/Walks.pha --model "$model_skel" --plot "$out/bake/Walks-analysis.png" > "$out/bake/Walks-analysis.txt"

step "language 2: the morning routine at intensity 3, and a teacher's swing variation, baked and validated"
"$bin/pha/pha" timeline samples/programs/morning/Routine.pha --arg intensity=3
"$bin/pha/pha" bake samples/programs/morning/Routine.pha --arg intensity=3 --model "$model_mesh" -o "$out/bake/Routine-3.x3d" --format x3d
"$bin/pha/pha" bake samples/programs/dance/My_Swing.pha --model "$model_mesh" -o "$out/bake/My_Swing.x3d" --format x3d
"$bin/converters/hanim-validate" "$out/bake/Routine-3.x3d" "$out/bake/My_Swing.x3d"
ls -l "$out/bake"

step "picture of the humanoid mid-walk (pha-view, off-screen)"
xvfb-run -a "$bin/viewer/pha-view" samples/programs/Walks.pha --model "$model_mesh" \
  --offscreen --time 3.2 --screenshot "$out/walk.png"
step "the program editor on the walk (pha-studio, off-screen), and the program saved unchanged"
xvfb-run -a "$bin/viewer/pha-studio" samples/programs/Walks.pha --model "$model_mesh" \
  --offscreen --time 3.2 --screenshot "$out/studio.png"
"$bin/viewer/pha-studio" samples/programs/Walks.pha --resave "$out/Walks-resaved.pha"
cmp samples/programs/Walks.pha "$out/Walks-resaved.pha" && echo "pha-studio saved Walks.pha byte for byte"
printf '\nDone: converted models in %s/models, baked program in %s/bake, pictures %s/walk.png and %s/studio.png\n' \
  "$out" "$out" "$out" "$out"
