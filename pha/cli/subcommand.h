// The subcommands of the `pha` command line. Each lives in its own file (pha/cli/check.cpp,
// timeline.cpp, bake.cpp, analyze.cpp) and is described by the function declared here; the table
// of all of them is in pha/cli/pha_main.cpp, which dispatches on the first argument.
#pragma once

#include "core/cli_options.h"

#include <functional>
#include <string>
#include <vector>

namespace hanim::pha::cli {

/// A usage error: bad or missing option (exit status 2; printed with the usage line).
using UsageError = hanim::cli::UsageError;
using OptionTable = hanim::cli::OptionTable;

/// A subcommand. `run` gets the arguments after the subcommand's name and returns the exit status
/// (0 success, 1 the input has problems, 2 usage error, unreadable input or unwritable output;
/// architecture.md §4). It may throw UsageError (printed with the usage line, exit 2).
struct Subcommand {
  std::string name;     ///< e.g. "timeline"; unique in the table
  std::string usage;    ///< arguments after the name, e.g. "FILE.pha [options]"
  std::string summary;  ///< one line for `pha --help`
  std::function<int(const std::vector<std::string>& args)> run;
  /// The option table `run` parses with (built on throw-away settings): `pha NAME --help` prints
  /// its help(), so the help lists exactly the options the subcommand accepts.
  std::function<OptionTable()> options;
};

Subcommand analyzeSubcommand();   ///< `pha analyze`: per-transition quality figures
Subcommand bakeSubcommand();      ///< `pha bake`: the blended program as one clip
Subcommand checkSubcommand();     ///< `pha check`: parse and link, diagnostics only
Subcommand timelineSubcommand();  ///< `pha timeline`: the flat timeline, as a table or JSON

}  // namespace hanim::pha::cli
