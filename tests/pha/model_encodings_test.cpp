// A --model in another X3D encoding (core/model_input.h, through the converter): `pha bake` of the
// sample walk on Tomas given as the sample's XML and as its gzipped ClassicVRML translation by
// tovrmlx3d (view3dscene's converter, an independent writer) gives the same skeleton and baked
// clip, to the float precision tovrmlx3d's number printing allows (docs/x3d2ogre.md "Input").
#include "core/clip.h"
#include "core/ogre_xml.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hanim;

namespace {

const std::string kSource = HANIM_SOURCE_DIR;
const std::string kPha = std::string(HANIM_BINARY_DIR) + "/pha/pha";

}  // namespace

TEST(ModelEncodings, BakeOnAGzippedClassicVrmlModelEqualsTheXmlModel) {
  if (!test::fileExists(kPha)) GTEST_SKIP() << "pha not built";
  if (test::run({"sh", "-c", "command -v tovrmlx3d"}).exitCode != 0) GTEST_SKIP() << "tovrmlx3d not installed";
  test::TempDir dir;
  const std::string xml = kSource + "/samples/humanoids/Tomas.x3d";
  const test::RunResult t =
      test::run({"sh", "-c", "tovrmlx3d \"$0\" --encoding classic | gzip -c > \"$1\"", xml, dir.file("Tomas.x3dv.gz")});
  ASSERT_EQ(t.exitCode, 0) << t.err;
  const std::string program = kSource + "/samples/programs/Walks.pha";
  for (const auto& [model, out] : {std::pair<std::string, std::string>{xml, dir.file("xml.skeleton.xml")},
                                   {dir.file("Tomas.x3dv.gz"), dir.file("classic.skeleton.xml")}}) {
    const test::RunResult r = test::run({kPha, "bake", program, "--model", model, "-o", out});
    ASSERT_EQ(r.exitCode, 0) << model << "\n" << r.err;
  }
  const SkeletonFile a = readSkeletonXmlFile(dir.file("xml.skeleton.xml"));
  const SkeletonFile b = readSkeletonXmlFile(dir.file("classic.skeleton.xml"));
  ASSERT_EQ(a.skeleton.bones.size(), b.skeleton.bones.size());
  ASSERT_GT(a.skeleton.bones.size(), 10u);
  for (size_t i = 0; i < a.skeleton.bones.size(); ++i) {
    EXPECT_EQ(a.skeleton.bones[i].name, b.skeleton.bones[i].name);
    EXPECT_LT(glm::length(a.skeleton.bones[i].bind.translation - b.skeleton.bones[i].bind.translation), 1e-5f)
        << a.skeleton.bones[i].name;
  }
  ASSERT_EQ(a.clips.size(), b.clips.size());
  ASSERT_FALSE(a.clips.empty());
  for (size_t c = 0; c < a.clips.size(); ++c) {
    EXPECT_EQ(a.clips[c].name, b.clips[c].name);
    EXPECT_NEAR(a.clips[c].length, b.clips[c].length, 1e-5f);
    ASSERT_EQ(a.clips[c].tracks.size(), b.clips[c].tracks.size());
    for (size_t k = 0; k < a.clips[c].tracks.size(); ++k)
      for (float f : {0.25f, 0.5f, 0.75f}) {
        const Transform x = sampleTrack(a.clips[c].tracks[k], f * a.clips[c].length);
        const Transform y = sampleTrack(b.clips[c].tracks[k], f * b.clips[c].length);
        EXPECT_LT(glm::length(x.translation - y.translation), 1e-4f) << a.clips[c].tracks[k].bone;
        EXPECT_NEAR(std::abs(glm::dot(x.rotation, y.rotation)), 1.0f, 1e-5f) << a.clips[c].tracks[k].bone;
      }
  }
}
