// Every sample file validates with no errors and no warnings and converts to OGRE with no
// warnings (samples/README.md). Runs once the converters library is there.
#if __has_include("converters/validator/validator.h") && __has_include("converters/x3d2ogre/conversion.h")
#include "converters/x3d2ogre/conversion.h"
#include "converters/validator/validator.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace hanim::test {
namespace {

std::vector<std::string> sampleX3dFiles() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(HANIM_SOURCE_DIR) + "/samples"))
    if (e.path().extension() == ".x3d") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(SampleConversion, EverySampleValidatesClean) {
  const auto files = sampleX3dFiles();
  ASSERT_GE(files.size(), 11u);
  for (const auto& file : files) {
    const auto report = validate::validateFile(file);
    ASSERT_EQ(report.humanoids.size(), 1u) << file;
    for (const auto& d : report.humanoids[0].diagnostics.items) EXPECT_EQ(d.severity, Severity::Note) << d.format();
  }
}

TEST(SampleConversion, EverySampleConvertsWithoutWarnings) {
  for (const auto& file : sampleX3dFiles()) {
    const bool clips = file.find("/programs/") != std::string::npos;
    x3d::ConvertOptions options;
    options.clipsOnly = clips;
    Diagnostics diags;
    const x3d::Conversion c = x3d::convertX3d(file, options, diags);
    for (const auto& d : diags.items) EXPECT_EQ(d.severity, Severity::Note) << d.format();
    if (clips) {
      EXPECT_FALSE(c.summary.clips.empty()) << file;
    } else {
      // R3.1: the stated statures.
      const double height = file.find("Mira") != std::string::npos ? 1.65 : 1.85;
      EXPECT_NEAR(c.summary.height, height, 0.01) << file;
      EXPECT_GT(c.summary.vertices, 1000u) << file;
    }
  }
}

}  // namespace
}  // namespace hanim::test
#endif
