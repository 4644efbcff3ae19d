// What every `pha` subcommand that reads a PHA program shares: the program options (--root,
// --config, --procedure, --mode, limits, --format), loading and linking with the diagnostics
// printed, the diagnostics as JSON, and the `.x3d` clip converter (converters/x3d2ogre).
#pragma once

#include "core/diagnostics.h"
#include "pha/cli/subcommand.h"
#include "pha/linker.h"
#include "pha/loader.h"
#include "pha/timeline.h"

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace hanim::pha::cli {

/// The options every subcommand that reads a PHA program shares.
struct ProgramOptions {
  std::string file;                ///< FILE.pha; "" = the `file` of the configuration
  std::string root;                ///< --root DIR; "" = configuration rootDir, else FILE's folder
  std::string config;              ///< --config FILE; "" = pha.config.xml beside FILE when it exists
  std::string procedure = "main";  ///< --procedure NAME (R4.7)
  int mode = 0;                    ///< --mode 1|2|3; 0 = the configuration's transition, else 2
  LinkLimits limits;               ///< --max-clips N, --max-depth N
  bool jsonDiagnostics = false;    ///< --format json: diagnostics as JSON on stdout
};

/// If args[i] is one of the shared options (--root, --config, --procedure, --mode, --max-clips,
/// --max-depth, --format), consumes it and its value (advancing i past them) and returns true.
/// A first argument not starting with '-' is taken as FILE. Throws UsageError on a bad value.
bool parseProgramOption(const std::vector<std::string>& args, size_t& i, ProgramOptions& options);
/// The help lines of the shared options.
std::string programOptionsHelp();

/// A loaded and linked program.
struct Linked {
  int status = 0;                    ///< 0 ok, 1 input problems (errors printed), 2 unreadable input
  Config config;                     ///< the configuration used (path "" when none)
  Program program;                   ///< every module and clip file read
  std::optional<Timeline> timeline;  ///< set when status == 0 and the entry procedure exists
  Diagnostics diagnostics;           ///< everything reported (already printed unless asked not to)
};

/// Reads the configuration, loads and links (requireEntry: whether a missing entry procedure is an
/// error, see LinkOptions). Diagnostics are printed to `err` as `FILE:LINE:COL: ...` unless
/// options.jsonDiagnostics, in which case the caller prints them (see diagnosticsJson).
Linked loadAndLink(const ProgramOptions& options, bool requireEntry, std::ostream& err);

/// {"diagnostics": [{"severity", "file", "line", "column", "message", "rule"}...],
///  "summary": {"errors", "warnings", "notes"}} as one line of JSON.
std::string diagnosticsJson(const Diagnostics& diagnostics);

/// The `.x3d` clip converter: converters/x3d2ogre's convertClipsFromX3d in this process. Its
/// conversion notes and warnings are dropped (they concern the X3D file, not the program); a failed
/// conversion throws InputError, which the loader reports at the `load` element.
X3dClipLoader x3dClipLoader();

}  // namespace hanim::pha::cli
