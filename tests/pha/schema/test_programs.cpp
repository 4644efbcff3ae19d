#include "tests/pha/schema/test_programs.h"

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

namespace hanim::pha::test {

std::string sourcePath(const std::string& relative) { return std::string(HANIM_SOURCE_DIR) + "/" + relative; }

std::vector<std::string> committedPhaPrograms() {
  std::vector<std::string> r;
  const fs::path source(HANIM_SOURCE_DIR);
  for (const char* top : {"samples", "tests"}) {
    const fs::path dir = source / top;
    if (!fs::is_directory(dir)) continue;
    for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
      const std::string relative = fs::relative(it->path(), source).generic_string();
      if (it->is_directory() && relative.rfind("tests/fuzz", 0) == 0) {
        it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file() && it->path().extension() == ".pha") r.push_back(relative);
    }
  }
  std::sort(r.begin(), r.end());
  return r;
}

std::vector<std::string> programsIn(const std::string& relativeDir, const std::string& prefix) {
  std::vector<std::string> r;
  const fs::path dir = fs::path(HANIM_SOURCE_DIR) / relativeDir;
  if (!fs::is_directory(dir)) return r;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && e.path().extension() == ".pha" && name.rfind(prefix, 0) == 0)
      r.push_back(relativeDir + "/" + name);
  }
  std::sort(r.begin(), r.end());
  return r;
}

}  // namespace hanim::pha::test
