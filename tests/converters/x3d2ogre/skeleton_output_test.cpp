// The converter's SkeletonFile is built from the skeleton stylesheet's result tree plus the C++
// clips instead of re-parsing the output (converters/x3d_skeleton_output.h, issue 3 speed). It must
// be exactly — bit for bit — what core's readSkeletonXml reads from the written .skeleton.xml:
// checked on every corpus humanoid and the samples. An edited stylesheet that writes an unusual
// tree makes the converter read the output back instead, with the same result.
#include "converters/x3d2ogre/conversion.h"
#include "core/ogre_xml.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <cstring>

using namespace hanim;
using namespace hanim::x3d;
using namespace hanim::test;

namespace {

bool sameBits(const Transform& a, const Transform& b) {
  return std::memcmp(&a.translation, &b.translation, sizeof a.translation) == 0 &&
         std::memcmp(&a.rotation, &b.rotation, sizeof a.rotation) == 0 &&
         std::memcmp(&a.scale, &b.scale, sizeof a.scale) == 0;
}

void expectIdentical(const SkeletonFile& ours, const SkeletonFile& reader, const std::string& what) {
  EXPECT_EQ(ours.cumulative, reader.cumulative);
  ASSERT_EQ(ours.skeleton.bones.size(), reader.skeleton.bones.size()) << what;
  for (size_t i = 0; i < ours.skeleton.bones.size(); ++i) {
    EXPECT_EQ(ours.skeleton.bones[i].name, reader.skeleton.bones[i].name) << what;
    EXPECT_EQ(ours.skeleton.bones[i].parent, reader.skeleton.bones[i].parent) << what;
    EXPECT_TRUE(sameBits(ours.skeleton.bones[i].bind, reader.skeleton.bones[i].bind))
        << what << " bone " << ours.skeleton.bones[i].name;
  }
  ASSERT_EQ(ours.clips.size(), reader.clips.size()) << what;
  size_t keys = 0, differing = 0;
  for (size_t c = 0; c < ours.clips.size(); ++c) {
    const Clip &a = ours.clips[c], &b = reader.clips[c];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(std::memcmp(&a.length, &b.length, sizeof a.length), 0) << what << " " << a.name;
    ASSERT_EQ(a.tracks.size(), b.tracks.size()) << what << " " << a.name;
    for (size_t t = 0; t < a.tracks.size(); ++t) {
      EXPECT_EQ(a.tracks[t].bone, b.tracks[t].bone);
      ASSERT_EQ(a.tracks[t].keys.size(), b.tracks[t].keys.size()) << what << " " << a.name << " " << a.tracks[t].bone;
      for (size_t k = 0; k < a.tracks[t].keys.size(); ++k) {
        ++keys;
        const Key &x = a.tracks[t].keys[k], &y = b.tracks[t].keys[k];
        differing += std::memcmp(&x.time, &y.time, sizeof x.time) != 0 || !sameBits(x.pose, y.pose);
      }
    }
  }
  EXPECT_EQ(differing, 0u) << what << ": " << differing << " of " << keys << " keys differ from the reader's";
}

const char* const kCorpus[] = {"BoxMan",
                               "DiamondManLOA0",
                               "DiamondManLOA1",
                               "HAnim1SpecificationLOA3Animation",
                               "HAnim2SpecificationLOA3Invisible",
                               "HAnimModelHandRight",
                               "JinLOA4",
                               "JoeHAnimKick1a",
                               "JoeKick",
                               "JohnJoint",
                               "KoreanCharacter09Ru",
                               "KoreanCharacterMotionAnnexD01Jin",
                               "WinterAndSpringTest"};

}  // namespace

TEST(SkeletonOutput, EqualsTheReadersSkeletonFileOnTheCorpus) {
  if (corpusFile("x3d/JinLOA4.x3d").empty()) GTEST_SKIP() << "corpus not available";
  for (const char* f : kCorpus) {
    const std::string input = corpusFile(std::string("x3d/") + f + ".x3d");
    Diagnostics d;
    ConvertOptions opt;
    opt.clipsOnly = true;  // the skeleton is the same with or without the mesh
    const Conversion c = convertX3d(input, opt, d);
    EXPECT_TRUE(c.skeletonFromTree) << f;
    expectIdentical(c.skeleton, readSkeletonXml(XmlDocument::parseMemory(c.skeletonXml, f)), f);
  }
}

TEST(SkeletonOutput, EqualsTheReadersSkeletonFileOnTheSamples) {
  for (const char* f : {"Mira", "Tomas"}) {
    const std::string input = std::string(HANIM_SOURCE_DIR) + "/samples/humanoids/" + f + ".x3d";
    if (!fileExists(input)) continue;
    Diagnostics d;
    const Conversion c = convertX3d(input, {}, d);
    EXPECT_TRUE(c.skeletonFromTree) << f;
    expectIdentical(c.skeleton, readSkeletonXml(XmlDocument::parseMemory(c.skeletonXml, f)), f);
  }
}

// A user's stylesheet that writes an unusual tree (here: an extra element beside
// the placeholder in <keyframes>) is not trusted: the output is read back with the reader.
TEST(SkeletonOutput, UnusualTreeIsReadBack) {
  const std::string input = corpusFile("x3d/JoeKick.x3d");
  if (input.empty()) GTEST_SKIP() << "corpus not available";
  TempDir dir;
  const std::string xslt = std::string(HANIM_SOURCE_DIR) + "/xslt";
  for (const char* f : {"skeleton.xsl", "mesh.xsl"}) writeText(dir.file(f), readText(xslt + "/" + f));
  std::string sk = readText(dir.file("skeleton.xsl"));
  const size_t at = sk.find("<h:keyframes clip=\"{");
  ASSERT_NE(at, std::string::npos) << "the skeleton stylesheet has no keyframes placeholder";
  sk.insert(at, "<note-for-tools/>");
  writeText(dir.file("skeleton.xsl"), sk);
  Diagnostics d;
  ConvertOptions opt;
  opt.clipsOnly = true;
  opt.xsltDir = dir.path();
  const Conversion c = convertX3d(input, opt, d);
  EXPECT_FALSE(c.skeletonFromTree);
  EXPECT_NE(c.skeletonXml.find("<note-for-tools/>"), std::string::npos);
  expectIdentical(c.skeleton, readSkeletonXml(XmlDocument::parseMemory(c.skeletonXml, "edited")), "edited");
  ConvertOptions plain;
  plain.clipsOnly = true;
  Diagnostics d2;
  const Conversion p = convertX3d(input, plain, d2);
  expectIdentical(c.skeleton, p.skeleton, "edited vs default stylesheet");
}
