// The PHA linker (pha-spec.md §4 R4.7/R4.11, D4.1/D4.2/D4.6/D4.10/D4.11, §5 R5.3, §6): resolves
// every name of every module read (pha/name_resolution.h), rejects recursion, and flattens the
// entry procedure into a Timeline with all rescaling (R6.2), repeats, transition ownership (R6.5,
// D6.1-D6.3), seconds (R6.1) and playback rates (R6.3) worked out.
#pragma once

#include "core/diagnostics.h"
#include "pha/loader.h"
#include "pha/timeline.h"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hanim::pha {

/// Resource limits of a link. Checked BEFORE anything is expanded: the number of clip instances
/// and the nesting depth are computed from the call graph first (saturating arithmetic), so
/// `repeat="1000000000"` fails in microseconds without allocating.
struct LinkLimits {
  /// Most clip instances the entry procedure may expand to (>= 1). Default 1,000,000.
  uint64_t maxClipInstances = 1'000'000;
  /// Deepest procedure nesting: the entry procedure is level 1, each procedure call one more;
  /// parallels do not count. Default 256; the CLI allows up to 10,000. The expansion keeps its own
  /// stack (one frame per level, on the heap), so deep nesting costs memory, not C++ stack.
  uint32_t maxDepth = 256;
};

struct LinkOptions {
  /// The entry procedure of the entry module (`--procedure`); default "main" (R4.7). Only the entry
  /// module's own procedures can be named (unqualified).
  std::string procedure = "main";
  /// When false (pha check), an entry module without this procedure is not an error: it is a
  /// library module, and only its names and recursion are checked (D4.11). When true (pha timeline),
  /// it is an error.
  bool requireEntry = true;
  /// Stored in Timeline::mode (1|2|3, R7.4); the linker lays out modes 1 and 2 identically.
  int mode = 2;
  LinkLimits limits;
  /// Values of the entry procedure's params (R10.2, `--arg NAME=VALUE`, repeatable), as written.
  std::vector<std::pair<std::string, std::string>> arguments;
};

/// Links `program`. Every problem is added to `diags` (errors with file:line:col and the rule; notes
/// for candidates and call chains). Checked, in every procedure of every module (D4.11):
/// - R4.11/D4.1/D4.6/D4.10, R4.7 each call name resolves to exactly one procedure or clip, and
///   never to `main` (resolveCall, pha/name_resolution.h, says how and what is reported);
/// - R5.3 no procedure calls itself through any chain (the error shows the whole chain with the
///   place of every call);
/// and for the entry procedure: the limits above, and that every clip instance gets a finite,
/// positive length. Returns the Timeline when the entry procedure exists and nothing is wrong,
/// nullopt otherwise.
std::optional<Timeline> link(const Program& program, const LinkOptions& options, Diagnostics& diags);

}  // namespace hanim::pha
