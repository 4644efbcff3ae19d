// What every `pha` subcommand that reads a PHA program shares: FILE and the program options
// (pha/play_options.h), loading and linking with the diagnostics printed, the diagnostics as JSON,
// and the `.x3d` clip converter (converters/x3d2ogre).
#pragma once

#include "core/diagnostics.h"
#include "core/model_input.h"
#include "pha/cli/subcommand.h"
#include "pha/linker.h"
#include "pha/loader.h"
#include "pha/play_options.h"
#include "pha/timeline.h"

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace hanim::pha::cli {

/// The options every subcommand that reads a PHA program shares.
struct ProgramOptions {
  std::string file;              ///< FILE.pha; "" = the `file` of the configuration
  ProgramChoice choice;          ///< --root, --config, --procedure, --mode, --max-clips, --max-depth
  bool jsonDiagnostics = false;  ///< --diagnostics json: diagnostics as JSON on stdout
  /// The model the program is played on (bake, analyze), not owned: `.bvh` clip files are
  /// retargeted onto it as bvh2hanim --model does; null = they keep the capture's own skeleton.
  const Skeleton* clipModel = nullptr;
};

/// Registers the program options and --diagnostics (with --format as its alias when
/// `formatAlias`) into `table`.
void addProgramCommandOptions(OptionTable& table, ProgramOptions& options, bool formatAlias);
/// Takes FILE from the positional arguments: at most one (UsageError for more).
void takeProgramFile(const std::vector<std::string>& positional, ProgramOptions& options);

/// A loaded and linked program.
struct Linked {
  int status = 0;                    ///< 0 ok, 1 input problems (errors printed), 2 unreadable input
  Config config;                     ///< the configuration used (path "" when none)
  Program program;                   ///< every module and clip file read
  std::optional<Timeline> timeline;  ///< set when status == 0 and the entry procedure exists
  Diagnostics diagnostics;           ///< everything reported (already printed unless asked not to)
};

/// Reads the configuration (--config, else the nearest pha.config.xml: pha/config.h), loads and links (requireEntry:
/// whether a missing entry procedure is an error, see LinkOptions). Diagnostics are printed to `err` as `FILE:LINE:COL:
/// ...` unless options.jsonDiagnostics, in which case the caller prints them (see diagnosticsJson).
Linked loadAndLink(const ProgramOptions& options, bool requireEntry, std::ostream& err);

/// {"diagnostics": [{"severity", "file", "line", "column", "message", "rule"}...],
///  "summary": {"errors", "warnings", "notes"}} as one line of JSON.
std::string diagnosticsJson(const Diagnostics& diagnostics);

/// The X3D model converter of core/model_input.h: converters/x3d2ogre's convertX3d in this
/// process, its outputs written to the folder asked for.
X3dModelConverter x3dModelConverter();

/// The `.x3d` clip converter: converters/x3d2ogre's convertClipsFromX3d in this process; `.bvh`
/// clip files through converters/bvh2hanim first (the capture's humanoid, retargeted onto `model`
/// when given: bvh2hanim --model MODEL --clips-only). Its conversion notes and warnings are dropped
/// (they concern the clip file, not the program); a failed conversion throws InputError, which the
/// loader reports at the `load` element. `model` is not owned and must outlive the loader.
X3dClipLoader x3dClipLoader(const Skeleton* model = nullptr);

}  // namespace hanim::pha::cli
