// The project's own humanoids and clip files (samples/humanoids, samples/programs) must validate
// with no errors and no warnings: they are what users copy.
#include "tests/converters/validator/test_util.h"

#include <dirent.h>

using namespace hanim;
using namespace hanim::test;

namespace {
void findX3d(const std::string& dir, std::vector<std::string>& out) {
  DIR* d = opendir(dir.c_str());
  if (!d) return;
  std::vector<std::string> names;
  while (dirent* e = readdir(d)) names.push_back(e->d_name);
  closedir(d);
  std::sort(names.begin(), names.end());
  for (const std::string& n : names) {
    if (n == "." || n == "..") continue;
    const std::string p = dir + "/" + n;
    if (n.size() > 4 && n.compare(n.size() - 4, 4, ".x3d") == 0)
      out.push_back(p);
    else
      findX3d(p, out);
  }
}
}  // namespace

TEST(ValidatorSamples, ProjectHumanoidsHaveNoErrorsOrWarnings) {
  std::vector<std::string> files;
  for (const char* dir : {"/samples/humanoids", "/samples/programs"})
    findX3d(std::string(HANIM_SOURCE_DIR) + dir, files);
  if (files.empty()) GTEST_SKIP() << "no sample X3D files in samples/";
  for (const std::string& f : files) {
    const validate::FileReport r = validate::validateFile(f);
    EXPECT_EQ(countSeverity(r, Severity::Error) + countSeverity(r, Severity::Warning), 0u) << f << "\n" << dump(r);
  }
}
