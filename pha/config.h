// The configuration of a program, the same for every tool that plays one (pha, pha-view,
// pha-studio): `pha.config.xml` (pha-spec R11.4) found beside the program or above it, the
// `resources.cfg` beside it, and the one rule for ROOT (architecture.md §4): --root, else the
// configuration's rootDir, else the program's folder.
#pragma once

#include "core/diagnostics.h"

#include <string>
#include <vector>

namespace hanim::pha {

/// Settings read from `pha.config.xml`. Each element carries its value in a `value` attribute
/// (`<phaConfig><rootDir value="."/><model value="Man.mesh"/>...</phaConfig>`; its only
/// attribute, whatever its name, or its text are accepted too). The root element's name is not
/// checked; unknown elements are warnings, so settings added later do not break older tools.
/// Empty string / 0 = not set.
struct Config {
  std::string path;                       ///< the file read, "" when none
  std::string rootDir;                    ///< the animation root, resolved against the file's folder
  std::string model;                      ///< mesh file name (no path: looked up in resourceDirs)
  std::string material;                   ///< material name
  int transition = 0;                     ///< blend mode 1|2|3 (R7.4); 0 = not set
  std::string file;                       ///< the PHA file, resolved against rootDir (else the folder)
  std::vector<std::string> resourceDirs;  ///< FileSystem folders of resources.cfg beside it, resolved
  /// `<arg name="NAME" value="VALUE"/>` (repeatable): values of the entry procedure's params
  /// (pha-spec R10.2), as `--arg NAME=VALUE` gives them; the command line's win.
  std::vector<std::pair<std::string, std::string>> arguments;
};

/// Reads a configuration file and the resources.cfg beside it. Problems (not XML, a `transition`
/// other than 1/2/3, a missing value) are errors in `diags` (rule R11.4); returns what was valid.
Config readConfig(const std::string& path, Diagnostics& diags);

/// Parses resources.cfg (OGRE's format: `[Section]` lines, `FileSystem=DIR`, `#` comments).
/// Relative folders are resolved against the file's folder; other resource kinds are warnings.
std::vector<std::string> readResourcesCfg(const std::string& path, Diagnostics& diags);

/// The nearest `pha.config.xml` in the folder of `programFile` or one of its parents, "" when
/// there is none (the search stops at the file system's root).
std::string findConfig(const std::string& programFile);

/// ROOT and where it came from, for messages that tell how to change it.
struct RootChoice {
  std::string root;    ///< the folder ("." for the current one)
  std::string origin;  ///< "--root", "rootDir of CONFIG" or "the program's folder"
};
/// --root (`cliRoot`) wins, then the configuration's rootDir, then the program's folder.
RootChoice chooseRoot(const std::string& cliRoot, const Config& config, const std::string& programFile);

/// "ROOT is 'R' (ORIGIN); give --root DIR or set rootDir in pha.config.xml": what an error about a
/// missing module or clip file adds.
std::string rootHint(const std::string& root, const std::string& origin);

}  // namespace hanim::pha
