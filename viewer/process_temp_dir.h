// One temporary folder per pha-view process, for files made on the way (x3d2ogre's outputs, the
// built-in mannequin's material script): private to the process, so parallel runs never meet.
#pragma once

#include <string>

namespace hanim::viewer {

/// The folder `$TMPDIR/pha-view-XXXXXX` (`/tmp/...` when TMPDIR is unset or empty), made with mode
/// 0700 on the first call and removed with everything in it when the process ends normally
/// (return from main, or exit()); a process killed by a signal leaves it behind. Thread-safe.
/// Throws std::runtime_error when the folder cannot be made.
const std::string& processTempDir();

}  // namespace hanim::viewer
