// Where `pha-view --clip NAME` finds its clip.
#pragma once

#include "viewer/clip_source.h"
#include "viewer/model_loader.h"

#include <string>

namespace hanim::viewer {

/// An unqualified NAME is an animation of the model's own skeleton file. A dotted NAME is
/// `module.clip` as in a PHA call (R4.4, D4.10): the module part, longest first, names the first of
/// ROOT/dir/File.skeleton.xml, File.skeleton (binary, through OgreXMLConverter), File.x3d
/// (converted by x3d2ogre --clips-only) and File.bvh (a capture: bvh2hanim retargets it onto the
/// model's skeleton, viewer/x3d_clip_tool.h; its one clip is named File) that exists, and the rest
/// is the animation in it; when no such file exists the model's skeleton is tried with the whole
/// NAME. Throws InputError (rule R11.1) naming where it
/// looked.
ClipSource resolveClip(const std::string& name, const std::string& root, const ViewerModel& model);

}  // namespace hanim::viewer
