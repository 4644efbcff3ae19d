// The `pha` command line: a registry of subcommands (check and timeline here; bake and analyze
// register themselves from their own files) and the option handling they share.
//
// A subcommand lives in its own pha/cli_<name>.cpp and registers itself at static-initialisation
// time:
//
//   static const bool registered = hanim::pha::cli::registerSubcommand(
//       {"bake", "FILE.pha --model SKELETON -o OUT [...]", "bake the program into one clip", runBake});
//
// (the `pha` executable links hanim_pha as a whole archive so that such files are kept).
#pragma once

#include "core/diagnostics.h"
#include "pha/linker.h"
#include "pha/loader.h"
#include "pha/timeline.h"

#include <functional>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hanim::pha::cli {

inline constexpr const char* kVersion = "0.1.0";

/// A subcommand. `run` gets the arguments after the subcommand's name and returns the exit status
/// (0 success, 1 the input has problems, 2 usage error or unreadable file; architecture.md §4).
/// It may throw UsageError (printed with the usage line, exit 2).
struct Subcommand {
  std::string name;     ///< e.g. "timeline"
  std::string usage;    ///< arguments after the name, e.g. "FILE.pha [--root DIR] [--json]"
  std::string summary;  ///< one line for `pha --help`
  std::function<int(const std::vector<std::string>& args)> run;
  std::string help;  ///< optional: the options, one per line, for `pha NAME --help`
};

/// Adds a subcommand (names are unique; a second registration of a name replaces the first).
/// Returns true so it can initialise a static.
bool registerSubcommand(Subcommand command);
/// All registered subcommands, sorted by name.
std::vector<Subcommand> subcommands();
/// The one named `name`, or nullptr.
const Subcommand* findSubcommand(const std::string& name);

/// A usage error: bad or missing option (exit status 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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

/// The `.x3d` clip converter of this build, or an empty function when the converters library
/// does not provide one.
X3dClipLoader x3dClipLoader();

}  // namespace hanim::pha::cli
