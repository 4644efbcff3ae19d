// The subcommands of the `pha` command line. Each lives in its own file (pha/cli/check.cpp,
// timeline.cpp, bake.cpp, analyze.cpp) and is described by the function declared here; the table
// of all of them is in pha/cli/pha_main.cpp, which dispatches on the first argument.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hanim::pha::cli {

/// A usage error: bad or missing option (exit status 2; printed with the usage line).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A subcommand. `run` gets the arguments after the subcommand's name and returns the exit status
/// (0 success, 1 the input has problems, 2 usage error or unreadable file; architecture.md §4).
/// It may throw UsageError (printed with the usage line, exit 2).
struct Subcommand {
  std::string name;     ///< e.g. "timeline"; unique in the table
  std::string usage;    ///< arguments after the name, e.g. "FILE.pha [--root DIR] [--json]"
  std::string summary;  ///< one line for `pha --help`
  std::function<int(const std::vector<std::string>& args)> run;
  std::string help;  ///< the options, one per line, for `pha NAME --help`; "" = none
};

Subcommand analyzeSubcommand();   ///< `pha analyze`: per-transition quality figures
Subcommand bakeSubcommand();      ///< `pha bake`: the blended program as one clip
Subcommand checkSubcommand();     ///< `pha check`: parse and link, diagnostics only
Subcommand timelineSubcommand();  ///< `pha timeline`: the flat timeline, as a table or JSON

}  // namespace hanim::pha::cli
