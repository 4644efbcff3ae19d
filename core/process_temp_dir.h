// One temporary folder per process of the suite, for files made on the way (converted models and
// clip files, the viewer's built-in mannequin's material script): private to the process, so
// parallel runs never meet.
#pragma once

#include <string>

namespace hanim {

/// The folder `$TMPDIR/hanim-XXXXXX` (`/tmp/...` when TMPDIR is unset or empty), made with mode
/// 0700 on the first call and removed with everything in it when the process ends normally
/// (return from main, or exit()); a process killed by a signal leaves it behind. Thread-safe.
/// Throws std::runtime_error when the folder cannot be made.
const std::string& processTempDir();

}  // namespace hanim
