// The options of the `pha` subcommands that blend a program on a model (bake, analyze): the
// blending settings and the model given by --model.
#pragma once

#include "core/mesh.h"
#include "core/skeleton.h"
#include "pha/blender.h"
#include "pha/cli/program.h"

#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace hanim::pha::cli {

/// The options every subcommand that blends a program on a model takes.
struct BlendCommandOptions {
  ProgramOptions program;           ///< FILE and the program options (pha/cli/program.h)
  BlendSettings settings;           ///< the blending options; --mode is added by loadBlendInputs
  std::vector<std::string> models;  ///< --model FILE (exactly one, see requireModel)
  bool force = false;               ///< --force: an existing output is replaced
};
/// Registers --model, the blending options (pha/play_options.h), the program options, --diagnostics
/// (--format as its alias when `formatAlias`) and --force into `table`.
void addBlendCommandOptions(OptionTable& table, BlendCommandOptions& options, bool formatAlias);
/// The one --model given; throws UsageError when there is none or more than one.
const std::string& requireModel(const BlendCommandOptions& options);

/// The model a program is blended on, as given by --model.
struct Model {
  Skeleton skeleton;         ///< the bind pose, checked by Skeleton::validate()
  std::optional<Mesh> mesh;  ///< set when --model named a .mesh.xml (glTF bakes get the skinned mesh)
  std::string skeletonPath;  ///< the skeleton file read
  std::string meshPath;      ///< the mesh file read ("" for a skeleton alone)
  std::string sourceDir;     ///< the given file's folder (its .material files and textures)
};
/// Reads --model in any form of core/model_input.h (OGRE XML or binary, an X3D humanoid converted
/// in this process): a skeleton, or a mesh whose <skeletonlink> (NAME.skeleton, read as
/// NAME.skeleton.xml beside the mesh, or NAME.skeleton.xml itself) gives the skeleton. Throws
/// InputError (bad content or an invalid skeleton; exit 1; [io]: exit 2) or std::runtime_error (a
/// file that cannot be read; exit 2). The converter's notes go to `report`.
Model loadModel(const std::string& path, Diagnostics& report);
/// loadModel() for a subcommand: on failure prints the diagnostic to `err` and returns the exit
/// status (1 bad content, 2 unreadable file); 0 on success, with `model` filled.
int loadModelForCli(const std::string& path, Model& model, std::ostream& err);

/// What a blending subcommand works on: the model and the linked program.
struct BlendInputs {
  Model model;
  Linked linked;  ///< linked.timeline is set when loadBlendInputs returns 0
};
/// The steps `pha bake` and `pha analyze` share before they blend, each printing why it stops to
/// std::cerr: `output` ("" = none) must not exist unless options.force (else exit status 2), the
/// model must load (loadModelForCli), the program must link with its entry procedure
/// (loadAndLink); --mode, when given, goes into options.settings.mode. Returns 0 with `inputs`
/// filled, else the exit status.
int loadBlendInputs(BlendCommandOptions& options, const std::string& output, BlendInputs& inputs);
/// Runs the blending `work` of a subcommand and turns what it throws into the exit status, printed
/// to std::cerr: std::invalid_argument (the program cannot be blended on this model) as
/// "error: cannot ACTION: ..." -> 1, std::runtime_error (such as an output that cannot be written)
/// as "error: ..." -> 2. Returns 0 when `work` returns.
int runBlendWork(const std::string& action, const std::function<void()>& work);

}  // namespace hanim::pha::cli
