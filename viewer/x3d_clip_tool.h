// `.x3d` clip files (pha-spec R4.4) and X3D models for the viewer: converted by the converter
// program x3d2ogre, run as a child process, so that pha-view links neither the converters nor
// libxslt.
#pragma once

#include "core/model_input.h"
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

/// A clip loader for pha::LoadOptions::x3dClips. For FILE (FOLDER/STEM.x3d) it runs
///   x3d2ogre --clips-only FILE -o TMP --name STEM --force
/// (x3d2ogre from findX3d2ogre(), at each call; TMP a fresh folder inside processTempDir(),
/// removed afterwards) and reads TMP/STEM.skeleton.xml with core's reader. The tool's diagnostics
/// (its FILE:LINE:COL lines on stderr) are written to `diagnostics`, which must outlive the loader
/// — all of them, except the one a failure is thrown as. Throws:
///   - hanim::InputError when the tool exits with 1 or 2 (the file has problems or cannot be
///     read): the tool's first error as it printed it (place, message, rule), so FILE, or the file
///     it names; "x3d2ogre cannot convert its clips (exit status N)" at FILE when it printed none;
///   - std::runtime_error when no x3d2ogre is found or it cannot be started, when it runs longer
///     than 300 s (it is killed), ends otherwise (a signal, another status), or writes no
///     skeleton file.
/// The PHA loader reports either at the program's `load` element.
pha::X3dClipLoader x3dClipTool(std::ostream& diagnostics);

/// The X3D model converter of core/model_input.h for the viewer: runs
///   x3d2ogre FILE -o OUT --name STEM --force
/// and fails as x3dClipTool does; the tool's other diagnostics are written to `diagnostics`.
X3dModelConverter x3dModelTool(std::ostream& diagnostics);

}  // namespace hanim::viewer
