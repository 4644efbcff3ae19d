// Running another program of the suite (or an outside tool such as ffmpeg or OgreXMLConverter)
// as a child process and waiting for it: an argument vector, never a shell, so file names with
// spaces, quotes or `$` reach the program as they are; and reading back the diagnostics a tool
// of the suite prints.
//
//   ProcessResult r = runProcess("x3d2ogre", {"--clips-only", file, "-o", dir, "--force"});
//   if (!r.started) ...        // not found or not executable: r.error says why
//   else if (r.exitStatus != 0) // r.err holds what it printed on stderr
//
// The child gets /dev/null as stdin and the parent's environment. posix_spawn, so it is safe in
// a process with threads. Not async-signal-safe; one call blocks its thread until the child ends.
#pragma once

#include "core/diagnostics.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hanim {

struct ProcessOptions {
  /// Kill the child (SIGKILL) when it runs longer than this, seconds. 0 (default) = no limit;
  /// negative values count as 0.
  double timeoutSeconds = 0.0;
  /// true (default): the child's stdout and stderr are captured into ProcessResult::out / err.
  /// false: both go to /dev/null.
  bool captureOutput = true;
  /// Most bytes kept of each captured stream (default 16 MiB); the rest is read and dropped, so a
  /// talkative child never blocks, and ProcessResult::truncated is set.
  size_t maxOutputBytes = size_t(16) << 20;
  /// The child's working directory; "" (default) = the parent's.
  std::string workingDirectory;
};

struct ProcessResult {
  /// false: the program could not be started (not found on PATH, not executable, a bad working
  /// directory, or no pipe/process available); `error` says why and nothing else is set.
  bool started = false;
  std::string error;
  /// The exit status 0..255 when the child exited by itself; -1 when a signal ended it.
  int exitStatus = -1;
  /// The signal that ended the child (SIGKILL after a timeout), else 0.
  int signal = 0;
  /// true when the child was killed because it passed ProcessOptions::timeoutSeconds.
  bool timedOut = false;
  /// Its stdout and stderr (empty when captureOutput is false).
  std::string out, err;
  /// true when a stream passed ProcessOptions::maxOutputBytes and was cut there.
  bool truncated = false;

  /// started, exited by itself, and with status 0.
  bool succeeded() const { return started && exitStatus == 0; }
};

/// Runs `program` with `args` (argv[1...]; argv[0] is `program`) and waits for it to end.
/// `program` containing a '/' is used as a path; otherwise it is looked up in $PATH. Returns once
/// the child has exited and its captured outputs are closed (a process it started that keeps them
/// open keeps the call waiting, up to the timeout). Never throws for anything the child does;
/// throws std::bad_alloc only.
ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         const ProcessOptions& options = {});

/// The first executable regular file named `name` in the folders of $PATH (an empty entry is the
/// current folder), or "" when there is none or $PATH is unset. `name` must be a bare file name.
std::string findOnPath(const std::string& name);

/// One line of diagnostics a tool of the suite printed (Diagnostic::format(), architecture.md §4),
/// read back: file, line, column, severity, message and rule (node and suggestion are not
/// printed, so stay empty). The place is everything before the first ": error: ", ": warning: "
/// or ": note: " (none when the line starts with "error: " ...); a trailing ":N" of it is the
/// line, ":N:M" line and column; a trailing " [ID]" of the message, ID without spaces, is the
/// rule. A trailing '\r' or '\n' is ignored. Returns nullopt for a line not in that form.
std::optional<Diagnostic> parseDiagnosticLine(std::string_view line);

/// The absolute path of the running executable (/proc/self/exe, symlinks resolved), or "" when
/// the system does not say.
std::string runningExecutable();

}  // namespace hanim
