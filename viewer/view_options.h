// pha-view's settings: the command line (architecture.md §4, one option table with the suite's
// shared program and blending options), pha.config.xml and resources.cfg (pha-spec R11.4, read by
// pha/config.h). Every setting of the configuration file is also an option; the option wins.
#pragma once

#include "core/cli_options.h"
#include "core/diagnostics.h"
#include "pha/config.h"
#include "pha/play_options.h"
#include "viewer/animation_source.h"
#include "viewer/skinning_mode.h"
#include "viewer/vertex_lighting.h"

#include <optional>
#include <string>
#include <vector>

namespace hanim::viewer {

/// A bad command line (exit status 2).
using UsageError = hanim::cli::UsageError;

/// The settings as given on the command line; unset values fall back to the configuration file,
/// then to the defaults documented in docs/viewer.md. The program, blending and model options
/// are the suite's shared ones (pha/play_options.h).
struct CommandLine {
  std::string config;                         ///< --config FILE, or a positional CONFIG.xml
  std::optional<std::string> program;         ///< FILE.pha (positional); wins over the config's `file`
  std::vector<std::string> models;            ///< --model FILE, repeatable (side by side)
  pha::ProgramChoice choice;                  ///< --root, --procedure, --mode, --max-clips, --max-depth
  pha::BlendSettings blend;                   ///< --weight, --slerp, --spline, --pair-only, ...
  std::optional<std::string> material;        ///< --material NAME; wins over `material`
  std::vector<std::string> resourceDirs;      ///< --resources DIR, repeatable; added before resources.cfg's
  std::string clip;                           ///< --clip NAME: play one low-level clip
  std::optional<double> from, to;             ///< --from T0 --to T1 (seconds): loop a fragment
  double speed = 1.0;                         ///< --speed F (> 0)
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
  bool jsonDiagnostics = false;  ///< --diagnostics json
  bool help = false, version = false;
};

/// The option table parseCommandLine reads with, writing into `c`; usageText() prints its help.
hanim::cli::OptionTable viewOptions(CommandLine& c);

// The groups viewOptions is made of that pha-studio's table shares (viewer/studio/studio_options.h).
/// --model (repeatable), --resources DIR (repeatable), --material NAME.
void addModelInputOptions(hanim::cli::OptionTable& t, CommandLine& c);
/// --size WxH, --skinning cpu|gpu, --shading vertex|fragment.
void addDisplayOptions(hanim::cli::OptionTable& t, CommandLine& c);
/// --offscreen, --time T, --screenshot OUT.png.
void addPictureOptions(hanim::cli::OptionTable& t, CommandLine& c);
/// --force.
void addForceOption(hanim::cli::OptionTable& t, CommandLine& c);
/// --help (-h) and --version, without a heading.
void addGeneralOptions(hanim::cli::OptionTable& t, CommandLine& c);

/// The positional arguments (mesh files, a CONFIG.xml, the program) into `c`, and --config as
/// the configuration. Throws UsageError for one more program or configuration.
void takePositionalArguments(const std::vector<std::string>& positional, CommandLine& c);

/// Parses argv. Throws UsageError naming the offending argument.
CommandLine parseCommandLine(int argc, const char* const* argv);

/// The configuration to read for `cli`: --config (or CONFIG.xml), else the nearest
/// pha.config.xml beside the program or above it (pha/config.h), else "".
std::string configFor(const CommandLine& cli);

/// The settings the viewer runs with, after merging.
struct ViewSettings {
  std::string program;              ///< PHA file to play; "" = none (--clip or a bare model)
  std::string root;                 ///< animation root ROOT (R4.4)
  std::vector<std::string> models;  ///< mesh files, resolved
  std::vector<std::string> resourceDirs;
  std::string material;  ///< "" = each submesh's own
  PlaySettings play;
  /// The entry procedure's arguments (R10.2): the configuration's `<arg>`s under --arg.
  std::vector<std::pair<std::string, std::string>> arguments;
};

/// Merges command line and configuration (option wins, R11.4); `config` null = none. Model names without a folder are
/// looked up in the resource folders (then the config's folder); the PHA file given on the command line is used as
/// given when it exists, else looked up in the root directory; the config's `file` is relative to `rootDir`. Root:
/// --root, else rootDir, else the PHA file's folder (pha::chooseRoot). Throws UsageError when a model cannot be found.
ViewSettings mergeSettings(const CommandLine& cli, const pha::Config* config);

/// The --help text.
std::string usageText();

}  // namespace hanim::viewer
