// AnimationSource for a PHA program: the pha library's loader and linker make the Timeline, its
// Blender blends it on the figure's skeleton (R11.1: clips attached by bone name).
#pragma once

#include "core/diagnostics.h"
#include "core/skeleton.h"
#include "pha/clip_cache.h"
#include "pha/clip_file_cache.h"
#include "pha/linker.h"
#include "pha/root_files.h"
#include "viewer/animation_source.h"

#include <memory>
#include <string>
#include <vector>

namespace hanim::viewer {

/// What makePhaSource keeps from one call to the next when a spec names it (an editor's preview
/// loads and links again after every edit): the clip files read (by path and version, so a file
/// changed on disk is read again) and the clips bound to each skeleton. Not thread-safe.
class PhaSourceCache {
 public:
  pha::ClipFileCache clipFiles;
  /// The bindings to `skeleton` with rotation keys stored as `keys` (one cache per distinct
  /// skeleton and key format, made on first use).
  std::shared_ptr<pha::BoundClipCache> bindings(const Skeleton& skeleton,
                                                pha::RotationKeys keys = pha::RotationKeys::Exact);
  /// Forgets the bindings of clips no source plays any more (pha::BoundClipCache::dropUnused);
  /// returns how many.
  size_t dropUnused();

 private:
  std::vector<std::shared_ptr<pha::BoundClipCache>> bound_;
};

struct PhaProgramSpec {
  std::string file;                                            ///< the .pha file
  std::string root;                                            ///< ROOT (R4.4); "" = the file's folder
  std::string procedure = "main";                              ///< entry procedure (R4.7)
  pha::LinkLimits limits;                                      ///< --max-clips, --max-depth
  std::vector<std::pair<std::string, std::string>> arguments;  ///< --arg and the configuration's (R10.2)
  /// Where the program, its modules and OGRE XML clip files are read from (pha::LoadOptions::files:
  /// e.g. a pha::OverlayFiles with an editor's unsaved texts); null = the disk. Not owned.
  const pha::RootFiles* files = nullptr;
  /// Clip files and bindings kept across calls; null = every call reads and binds every clip.
  std::shared_ptr<PhaSourceCache> cache;
};

/// Loads and links `spec` and binds it to `skeleton` with `settings`. `.x3d` clip files are
/// converted by running x3d2ogre, `.bvh` captures by running bvh2hanim with `skeleton` as its
/// --model and then x3d2ogre, so they are retargeted as `pha bake --model` retargets them
/// (viewer/x3d_clip_tool.h; the tools' diagnostics go to stderr). Throws
/// SourceError (every diagnostic) when loading or linking fails, or std::runtime_error when the
/// viewer was built without the pha library. On success the warnings and notes of the load and
/// link are added to `report` when given.
std::unique_ptr<AnimationSource> makePhaSource(const PhaProgramSpec& spec, const Skeleton& skeleton,
                                               const PlaySettings& settings, Diagnostics* report = nullptr);

}  // namespace hanim::viewer
