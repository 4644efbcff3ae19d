// The options of every tool that plays a PHA program (`pha check|timeline|bake|analyze`, pha-view,
// pha-studio), registered into each tool's option table (core/cli_options.h) from here, so a
// setting has one spelling, one meaning and one help line in the whole suite (architecture.md §4).
#pragma once

#include "core/cli_options.h"
#include "pha/blender.h"
#include "pha/config.h"
#include "pha/linker.h"

#include <string>

namespace hanim::pha {

/// Which program is linked, and how.
struct ProgramChoice {
  std::string root;                ///< --root DIR; "" = the configuration's rootDir, else the program's folder
  std::string config;              ///< --config FILE; "" = the nearest pha.config.xml (pha/config.h)
  std::string procedure = "main";  ///< --procedure NAME (R4.7)
  int mode = 0;                    ///< --mode 1|2|3 (R7.4); 0 = the configuration's transition, else 2
  LinkLimits limits;               ///< --max-clips N, --max-depth N
  /// --arg NAME=VALUE (repeatable): the entry procedure's params (R10.2).
  std::vector<std::pair<std::string, std::string>> arguments;
};

/// The entry arguments of a link: the configuration's `<arg>`s, then --arg (which wins for a name
/// given in both).
std::vector<std::pair<std::string, std::string>> entryArguments(const Config& config, const ProgramChoice& choice);

/// --root, --config, --procedure, --arg, --mode, --max-clips, --max-depth, under the heading "program".
void addProgramOptions(hanim::cli::OptionTable& table, ProgramChoice& choice);

/// --weight, --slerp, --spline, --pair-only, --speed-floor, --root-motion, --no-transitions,
/// under the heading "blending" (pha-spec §7, §8).
void addBlendOptions(hanim::cli::OptionTable& table, BlendSettings& settings);

/// --diagnostics text|json: the diagnostics as FILE:LINE:COL lines on stderr, or as one JSON
/// document on stdout (architecture.md §5). With `formatAlias`, `--format text|json` is accepted
/// as another spelling (for subcommands where --format means nothing else).
void addDiagnosticsOption(hanim::cli::OptionTable& table, bool& json, bool formatAlias);

/// --model FILE (repeatable when `repeatable`): the humanoid a program plays on.
void addModelOption(hanim::cli::OptionTable& table, std::vector<std::string>& models, bool repeatable);

}  // namespace hanim::pha
