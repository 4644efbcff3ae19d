// The PHA programs committed in the source tree that the schema test judges.
#pragma once

#include <string>
#include <vector>

namespace hanim::pha::test {

/// Every `.pha` file under samples/ and tests/ of the source tree except tests/fuzz* (fuzzer seeds
/// and findings are not programs anyone writes), sorted, as paths relative to the source tree.
std::vector<std::string> committedPhaPrograms();

/// The `.pha` files directly in `relativeDir` (relative to the source tree) whose file names start
/// with `prefix`, sorted, as paths relative to the source tree.
std::vector<std::string> programsIn(const std::string& relativeDir, const std::string& prefix = "");

/// The source tree's path of a file given relative to it.
std::string sourcePath(const std::string& relative);

}  // namespace hanim::pha::test
