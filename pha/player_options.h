// Command-line options shared by `pha bake` and `pha analyze` (and usable by `pha timeline` and
// the viewer): blending settings and the model skeleton.
#pragma once

#include "core/mesh.h"
#include "core/skeleton.h"
#include "pha/blender.h"

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace hanim::pha {

/// Blending options: --weight linear|cosine|circular|cubic, --slerp, --spline, --pair-only,
/// --speed-floor DEG_PER_S, --root-motion accumulate|absolute, --no-transitions.
/// If args[i] is one of them, consumes it (and its value) and returns true. Throws
/// std::invalid_argument with a message on a bad value (callers turn it into a usage error).
bool parsePlayerOption(const std::vector<std::string>& args, size_t& i, BlendSettings& settings);
/// Their help lines.
std::string playerOptionsHelp();

/// A model as given by --model: an OGRE .skeleton.xml, or a .mesh.xml whose <skeletonlink>
/// (NAME.skeleton, read as NAME.skeleton.xml beside the mesh, or NAME.skeleton.xml itself) gives
/// the skeleton. Throws InputError (bad content, exit 1) or std::runtime_error (unreadable, exit 2).
struct Model {
  Skeleton skeleton;
  std::optional<Mesh> mesh;
  std::string skeletonPath;  ///< the skeleton file read
};
Model loadModel(const std::string& path);
/// loadModel() for the CLIs: on failure prints the diagnostic to `err` and returns the exit status
/// (1 bad content, 2 unreadable file); 0 on success.
int loadModelForCli(const std::string& path, Model& model, std::ostream& err);

/// Fills the automatic transition lengths, clamping and mode-3 starts into `timeline` (what
/// `pha timeline --json` shows as "seconds"): builds a Blender on `model`, or, when null, on the
/// skeleton of the timeline's first clip file (clips attach by bone name, R11.1). Returns the
/// Blender's diagnostics (R7.5 warnings). A timeline without clips is left as is.
Diagnostics fillTransitionLengths(Timeline& timeline, const Skeleton* model = nullptr, BlendSettings settings = {});

}  // namespace hanim::pha
