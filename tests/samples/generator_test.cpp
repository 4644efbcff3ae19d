// The sample generator: deterministic output that equals the committed files (samples/README.md).
#include "samples/generator/sample_set.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

namespace hanim::test {
namespace {

const std::string kSamples = std::string(HANIM_SOURCE_DIR) + "/samples";

TEST(SampleGenerator, RunsTwiceToTheSameBytesAndMatchesTheCommittedFiles) {
  // The program itself, into a fresh folder, as a user regenerates the samples.
  TempDir dir;
  const std::string exe = std::string(HANIM_BINARY_DIR) + "/samples/hanim-sample-gen";
  RunResult r = run({exe, dir.path()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // In-process generation must give the very same bytes (no time stamps, no map-order effects).
  const auto files = samples::generateSamples();
  ASSERT_GE(files.size(), 16u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.path);
    EXPECT_EQ(readText(dir.file(f.path)), f.content) << "the program and the library disagree";
    ASSERT_TRUE(fileExists(kSamples + "/" + f.path)) << "not committed; run hanim-sample-gen samples";
    EXPECT_TRUE(readText(kSamples + "/" + f.path) == f.content)
        << "committed file is stale; regenerate with: hanim-sample-gen samples";
  }
}

TEST(SampleGenerator, CommittedLayoutOfThePhaRoot) {
  // pha-spec §12 and R4.4: the example's clip files by dotted name, and the programs
  // (the first test proves these files are the generator's output).
  for (const char* p : {"humanoids/Mira.x3d", "humanoids/Tomas.x3d", "programs/feet_movements1/Steps.x3d",
                        "programs/feet_movements2/Cool_Steps.x3d", "programs/basic_movements/turn_clips.x3d",
                        "programs/morning/Exercise.pha", "programs/dance/Dance.pha", "programs/resources.cfg"})
    EXPECT_TRUE(fileExists(kSamples + "/" + p)) << p;
}

TEST(SampleGenerator, UsageErrors) {
  const std::string exe = std::string(HANIM_BINARY_DIR) + "/samples/hanim-sample-gen";
  EXPECT_EQ(run({exe}).exitCode, 2);
  EXPECT_EQ(run({exe, "a", "b"}).exitCode, 2);
  EXPECT_EQ(run({exe, "--help"}).exitCode, 0);
}

}  // namespace
}  // namespace hanim::test
