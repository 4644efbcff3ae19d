// Clip files the viewer cannot read itself (pha-spec R4.4) and X3D models: `.x3d` files (any X3D
// encoding) converted by the converter program x3d2ogre, `.bvh` motion captures by bvh2hanim and
// then x3d2ogre, each run as a child process, so that pha-view links neither the converters nor
// libxslt.
#pragma once

#include "core/model_input.h"
#include "core/skeleton.h"
#include "pha/clip_source.h"

#include <iosfwd>
#include <string>

namespace hanim::viewer {

/// The x3d2ogre to run, first found of:
///   1. $HANIM_X3D2OGRE when set and not empty (a path, or a name looked up in $PATH), as is;
///   2. ../converters/x3d2ogre from the running executable's folder (the build tree:
///      build/viewer/pha-view next to build/converters/x3d2ogre);
///   3. x3d2ogre in the running executable's own folder (an installed suite);
///   4. x3d2ogre on $PATH.
/// Returns "" when none of 2-4 exists (1 is taken without looking).
std::string findX3d2ogre();

/// The bvh2hanim to run, found as findX3d2ogre() finds x3d2ogre: $HANIM_BVH2HANIM, then
/// ../converters/bvh2hanim from the running executable's folder, its own folder, $PATH.
std::string findBvh2hanim();

/// A clip loader for pha::LoadOptions::x3dClips. For an X3D FILE (FOLDER/STEM.x3d) it runs
///   x3d2ogre --clips-only FILE -o TMP --name STEM --force
/// (x3d2ogre from findX3d2ogre(), at each call; TMP a fresh folder inside processTempDir(),
/// removed afterwards) and reads TMP/STEM.skeleton.xml with core's reader. For a motion capture
/// FILE (FOLDER/STEM.bvh) it runs
///   bvh2hanim --clips-only FILE -o TMP --name STEM --force [--model MODEL.skeleton.xml]
///   x3d2ogre --clips-only TMP/STEM.x3d -o TMP --name STEM --force
/// where MODEL.skeleton.xml is `model` written by core's OGRE skeleton writer (once per loader,
/// in a folder of its own removed with the loader), so the capture is retargeted onto `model` as
/// `pha bake --model` retargets it; without a model it keeps the capture's own skeleton, as in
/// `pha check`. `model` must outlive the loader. The tools' diagnostics (their FILE:LINE:COL lines
/// on stderr) are written to `diagnostics`, which must outlive the loader — all of them, except
/// the one a failure is thrown as; in bvh2hanim's, MODEL.skeleton.xml is called "the figure's
/// model", and x3d2ogre's notes on bvh2hanim's output are left out (they are about a file the
/// user never sees). Throws:
///   - hanim::InputError when a tool exits with 1 or 2 on FILE (it has problems or cannot be
///     read): the tool's first error as it printed it (place, message, rule), so FILE, or the file
///     it names; "TOOL cannot convert its clips (exit status N)" at FILE when it printed none;
///   - std::runtime_error when a tool is not found or cannot be started, when it runs longer than
///     300 s (it is killed), ends otherwise (a signal, another status), or writes no output file,
///     and when x3d2ogre rejects bvh2hanim's output.
/// The PHA loader reports either at the program's `load` element.
pha::X3dClipLoader x3dClipTool(std::ostream& diagnostics, const Skeleton* model = nullptr);

/// The X3D model converter of core/model_input.h for the viewer: runs
///   x3d2ogre FILE -o OUT --name STEM --force
/// and fails as x3dClipTool does; the tool's other diagnostics are written to `diagnostics`.
X3dModelConverter x3dModelTool(std::ostream& diagnostics);

}  // namespace hanim::viewer
