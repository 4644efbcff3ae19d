// The options of the `pha` subcommands that blend a program on a model (bake, analyze): the
// blending settings and the model given by --model.
#pragma once

#include "core/mesh.h"
#include "core/skeleton.h"
#include "pha/blender.h"

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace hanim::pha::cli {

/// Blending options: --weight linear|cosine|circular|cubic, --slerp, --spline, --pair-only,
/// --speed-floor DEG_PER_S, --root-motion accumulate|absolute, --no-transitions.
/// If args[i] is one of them, consumes it (and its value) and returns true. Throws
/// std::invalid_argument with a message on a bad value (callers turn it into a usage error).
bool parseBlendOption(const std::vector<std::string>& args, size_t& i, BlendSettings& settings);
/// Their help lines.
std::string blendOptionsHelp();

/// The model a program is blended on, as given by --model.
struct Model {
  Skeleton skeleton;         ///< the bind pose, checked by Skeleton::validate()
  std::optional<Mesh> mesh;  ///< set when --model named a .mesh.xml (glTF bakes get the skinned mesh)
  std::string skeletonPath;  ///< the skeleton file read
};
/// Reads --model: an OGRE .skeleton.xml, or a .mesh.xml whose <skeletonlink> (NAME.skeleton, read
/// as NAME.skeleton.xml beside the mesh, or NAME.skeleton.xml itself) gives the skeleton. Throws
/// InputError (bad content or an invalid skeleton; exit 1) or std::runtime_error (a file that
/// cannot be read; exit 2).
Model loadModel(const std::string& path);
/// loadModel() for a subcommand: on failure prints the diagnostic to `err` and returns the exit
/// status (1 bad content, 2 unreadable file); 0 on success, with `model` filled.
int loadModelForCli(const std::string& path, Model& model, std::ostream& err);

}  // namespace hanim::pha::cli
