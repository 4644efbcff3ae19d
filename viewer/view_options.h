// pha-view's settings: the command line (architecture.md §4), pha.config.xml and resources.cfg
// (pha-spec R11.4). Every setting of the configuration file is also an option; the option wins.
#pragma once

#include "core/diagnostics.h"
#include "viewer/animation_source.h"
#include "viewer/skinning_mode.h"
#include "viewer/vertex_lighting.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hanim::viewer {

/// A bad command line (exit status 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The settings as given on the command line; unset optionals fall back to the configuration
/// file, then to the defaults documented in docs/viewer.md.
struct CommandLine {
  std::string config;                         ///< CONFIG.xml (first positional ending in .xml)
  std::optional<std::string> program;         ///< FILE.pha (positional); wins over the config's `file`
  std::vector<std::string> models;            ///< --model M.mesh.xml, repeatable (side by side)
  std::optional<std::string> root;            ///< --root DIR; wins over `rootDir`
  std::optional<std::string> material;        ///< --material NAME; wins over `material`
  std::optional<int> blendMode;               ///< --transition 1|2|3 (also --mode); wins over `transition`
  std::vector<std::string> resourceDirs;      ///< --resources DIR, repeatable; added before resources.cfg's
  std::string clip;                           ///< --clip NAME: play one low-level clip
  std::string procedure;                      ///< --procedure NAME (default main)
  std::optional<double> from, to;             ///< --from T0 --to T1 (seconds): loop a fragment
  double speed = 1.0;                         ///< --speed F (> 0)
  bool noTransitions = false;                 ///< --no-transitions (key T at start)
  Interpolation interpolation;                ///< --rotation lerp|slerp, --translation linear|spline
  bool offscreen = false;                     ///< --offscreen
  std::optional<double> time;                 ///< --time T (seconds) for --screenshot
  std::string screenshot;                     ///< --screenshot OUT.png
  std::string framesDir;                      ///< --frames DIR
  double fps = 30.0;                          ///< --fps N for --frames (> 0, <= 1000)
  bool force = false;                         ///< --force: replace existing output files
  bool bench = false;                         ///< --bench
  int benchFrames = 300;                      ///< --bench-frames N
  SkinningMode skinning = SkinningMode::Gpu;  ///< --skinning cpu|gpu (gpu falls back per model)
  Shading shading = Shading::Vertex;          ///< --shading vertex|fragment
  int width = 1024, height = 768;             ///< --size WxH (window; the bench uses 800x600 unless given)
  bool sizeGiven = false;
  bool help = false, version = false;
};

/// Parses argv. Throws UsageError naming the offending argument.
CommandLine parseCommandLine(int argc, const char* const* argv);

/// pha.config.xml as read (R11.4): each value in the element's `value` attribute (or its only
/// attribute, whatever its name, or its text).
struct ConfigFile {
  std::string path;
  std::optional<std::string> rootDir, model, material, file;
  std::optional<int> transition;
  std::vector<std::string> resourceDirs;  ///< from resources.cfg beside the config, resolved
};

/// Reads CONFIG.xml and the resources.cfg in its folder (absent = no folders). Paths in both are
/// relative to the config's folder. Throws InputError (file:line, rule R11.4) on unreadable XML,
/// a `transition` other than 1, 2 or 3; unknown elements are warnings in `report`.
ConfigFile readConfigFile(const std::string& path, Diagnostics& report);

/// Parses resources.cfg (OGRE's format: `[Section]` lines, `FileSystem=DIR`, `#` comments).
/// Relative folders are resolved against the file's folder. Other resource kinds (Zip=...) are
/// warnings.
std::vector<std::string> readResourcesCfg(const std::string& path, Diagnostics& report);

/// The settings the viewer runs with, after merging.
struct ViewSettings {
  std::string program;              ///< PHA file to play; "" = none (--clip or a bare model)
  std::string root;                 ///< animation root ROOT (R4.4)
  std::vector<std::string> models;  ///< mesh files, resolved
  std::vector<std::string> resourceDirs;
  std::string material;  ///< "" = each submesh's own
  PlaySettings play;
};

/// Merges command line and config (option wins, R11.4). Model names without a folder are looked
/// up in the resource folders (then the config's folder); the PHA file given on the command line
/// is used as given when it exists, else looked up in the root directory; the config's `file` is
/// relative to `rootDir`. Root defaults to the PHA file's folder. Throws UsageError when a model
/// cannot be found.
ViewSettings mergeSettings(const CommandLine& cli, const ConfigFile* config);

/// The --help text.
std::string usageText();

}  // namespace hanim::viewer
