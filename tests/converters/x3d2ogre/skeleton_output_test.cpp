// The conversion's SkeletonFile (what pha loads from .x3d clip files, and what the .glb is made
// from) is the model the one OGRE writer writes: core's readSkeletonXml reads exactly — bit for
// bit — the same skeleton and keys back from the written .skeleton.xml. Checked on every corpus
// humanoid and the samples.
#include "converters/x3d2ogre/conversion.h"
#include "core/ogre_xml.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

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

TEST(SkeletonOutput, ReadingTheFileBackGivesTheConversionsSkeletonOnTheCorpus) {
  if (corpusFile("x3d/JinLOA4.x3d").empty()) GTEST_SKIP() << "corpus not available";
  for (const char* f : kCorpus) {
    const std::string input = corpusFile(std::string("x3d/") + f + ".x3d");
    Diagnostics d;
    ConvertOptions opt;
    opt.clipsOnly = true;  // the skeleton is the same with or without the mesh
    const Conversion c = convertX3d(input, opt, d);
    expectIdentical(c.skeleton, readSkeletonXml(XmlDocument::parseMemory(c.skeletonXml, f)), f);
  }
}

TEST(SkeletonOutput, ReadingTheFileBackGivesTheConversionsSkeletonOnTheSamples) {
  for (const char* f : {"Mira", "Tomas"}) {
    const std::string input = std::string(HANIM_SOURCE_DIR) + "/samples/humanoids/" + f + ".x3d";
    if (!fileExists(input)) continue;
    Diagnostics d;
    const Conversion c = convertX3d(input, {}, d);
    expectIdentical(c.skeleton, readSkeletonXml(XmlDocument::parseMemory(c.skeletonXml, f)), f);
  }
}
