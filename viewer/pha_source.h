// AnimationSource for a PHA program: the pha library's loader and linker make the Timeline, its
// Blender blends it on the figure's skeleton (R11.1: clips attached by bone name).
#pragma once

#include "core/skeleton.h"
#include "pha/linker.h"
#include "viewer/animation_source.h"

#include <memory>
#include <string>

namespace hanim::viewer {

struct PhaProgramSpec {
  std::string file;                                            ///< the .pha file
  std::string root;                                            ///< ROOT (R4.4); "" = the file's folder
  std::string procedure = "main";                              ///< entry procedure (R4.7)
  pha::LinkLimits limits;                                      ///< --max-clips, --max-depth
  std::vector<std::pair<std::string, std::string>> arguments;  ///< --arg and the configuration's (R10.2)
};

/// Loads and links `spec` and binds it to `skeleton` with `settings`. `.x3d` clip files are
/// converted by running x3d2ogre, `.bvh` captures by running bvh2hanim with `skeleton` as its
/// --model and then x3d2ogre, so they are retargeted as `pha bake --model` retargets them
/// (viewer/x3d_clip_tool.h; the tools' diagnostics go to stderr). Throws
/// SourceError (every diagnostic) when loading or linking fails, or std::runtime_error when the
/// viewer was built without the pha library.
std::unique_ptr<AnimationSource> makePhaSource(const PhaProgramSpec& spec, const Skeleton& skeleton,
                                               const PlaySettings& settings);

}  // namespace hanim::viewer
