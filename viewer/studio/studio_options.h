// pha-studio's command line: the suite's shared option groups (the model inputs, program and
// blending options, display and picture options of pha-view: viewer/view_options.h,
// pha/play_options.h) and --resave; positional arguments as pha-view takes them (a .pha program,
// a pha.config.xml, mesh files).
#pragma once

#include "core/cli_options.h"
#include "viewer/view_options.h"

#include <string>

namespace hanim::studio {

struct StudioCommandLine {
  viewer::CommandLine view;  ///< the options pha-studio shares with pha-view
  std::string resave;        ///< --resave OUT.pha: open the program, save it to OUT unchanged, exit
};

hanim::cli::OptionTable studioOptions(StudioCommandLine& c);

/// Parses argv. Throws UsageError naming the offending argument (--time without --screenshot,
/// --resave without a program, a second program).
StudioCommandLine parseStudioCommandLine(int argc, const char* const* argv);

/// The --help text.
std::string studioUsageText();

}  // namespace hanim::studio
