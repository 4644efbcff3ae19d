// The suite's one output policy (architecture.md §4), the same in every tool: an existing output
// is replaced only with --force, missing output folders are made, an output file's extension
// matches its format (or picks it when no --format is given), and every problem is an
// OutputError with the same message and rule id, exit status 2.
#pragma once

#include "core/diagnostics.h"

#include <string>
#include <vector>

namespace hanim {

/// Exit status of a usage error, an unreadable input or an output that cannot be written.
inline constexpr int kExitUsage = 2;

/// An output that cannot be written as asked: it exists and --force was not given [io.exists], a
/// folder that cannot be made [io], an extension that does not fit the format [io.extension].
class OutputError : public InputError {
 public:
  using InputError::InputError;
};

/// The message of [io.exists], the same in every tool.
inline constexpr const char* kOutputExists = "the output exists; use --force to replace it";

/// Before writing the file `path`: throws OutputError [io.exists] when it exists and !force (the
/// message names --force), and makes its missing parent folders (OutputError [io] when that
/// fails). Writing is still atomic (core/atomic_file.h).
void prepareOutputFile(const std::string& path, bool force);

/// Before writing into the folder `dir`: makes it and its missing parents; OutputError [io] when
/// `dir` is a file or cannot be made.
void prepareOutputFolder(const std::string& dir);

/// An output format and the file name endings that hold it ("ogre" -> {".skeleton.xml"}).
struct OutputFormat {
  std::string name;
  std::vector<std::string> extensions;  ///< the first is the one suggested
};

/// The format of output `path`: `requested` when given (throws OutputError [io.extension] when the
/// path ends in another format's extension, or in none of `requested`'s); else the format whose
/// extension ends the path (throws OutputError [io.extension] naming the extensions when none
/// does). `option` is how the tool names the path in messages ("-o").
const OutputFormat& outputFormatOf(const std::string& path, const std::string& requested,
                                   const std::vector<OutputFormat>& formats, const std::string& option);

/// The suite's version (CMake's project version), the same for every tool.
const char* suiteVersion();
/// What `TOOL --version` prints: "TOOL VERSION (H-Anim/OGRE suite)".
std::string versionLine(const std::string& tool);

}  // namespace hanim
