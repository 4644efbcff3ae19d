// The BVH reader (converters/bvh/bvh_reader.h) on BVH as written in the wild, and its errors:
// each with the line and column worked out by hand from the texts below, and its rule id.
#include "converters/bvh/bvh_reader.h"

#include "core/diagnostics.h"

#include <gtest/gtest.h>

#include <chrono>

using namespace hanim;
using namespace hanim::bvh;

namespace {

const char* kSmall =
    "HIERARCHY\n"
    "ROOT mixamorig:Hips\n"
    "{\n"
    "\tOFFSET 0 0 0\n"
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "\tJOINT mixamorig:Spine\n"
    "\t{\n"
    "\t\tOFFSET 0 10.5 -1\n"
    "\t\tCHANNELS 3 Yrotation Zrotation Xrotation\n"
    "\t\tEnd Site\n"
    "\t\t{\n"
    "\t\t\tOFFSET 0 5 0\n"
    "\t\t}\n"
    "\t}\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: .0083333\n"
    "1 2 3 10 20 30 40 50 60\n"
    "-1 -2 -3 -10 -20 -30 -40 -50 -60\n";

/// The InputError parseBvh throws for `text`, as "LINE:COL RULE".
std::string errorOf(const std::string& text) {
  try {
    parseBvh(text, "t.bvh");
  } catch (const InputError& e) {
    return std::to_string(e.diagnostic.line) + ":" + std::to_string(e.diagnostic.column) + " " + e.diagnostic.rule;
  }
  return "no error";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

}  // namespace

TEST(BvhReader, ReadsTheHierarchyChannelsAndMotion) {
  const BvhFile f = parseBvh(kSmall, "t.bvh");
  ASSERT_EQ(f.joints.size(), 2u);
  EXPECT_EQ(f.joints[0].name, "mixamorig:Hips");
  EXPECT_EQ(f.joints[1].name, "mixamorig:Spine");
  EXPECT_EQ(f.joints[1].parent, 0);
  EXPECT_EQ(f.joints[1].offset, glm::dvec3(0, 10.5, -1));
  ASSERT_EQ(f.joints[0].channels.size(), 6u);
  EXPECT_EQ(f.joints[0].channels[3], Channel::Zrotation);
  EXPECT_EQ(f.joints[0].channels[4], Channel::Xrotation);
  EXPECT_EQ(f.joints[1].channels[0], Channel::Yrotation);
  EXPECT_EQ(f.joints[1].firstChannel, 6);
  EXPECT_EQ(f.channelCount, 9);
  ASSERT_EQ(f.endSites.size(), 1u);
  EXPECT_EQ(f.endSites[0].joint, 1);
  EXPECT_EQ(f.endSites[0].offset, glm::dvec3(0, 5, 0));
  EXPECT_EQ(f.endSites[0].place.line, 10);
  EXPECT_EQ(f.joints[1].place.line, 6);
  EXPECT_EQ(f.joints[1].place.column, 2);
  EXPECT_EQ(f.frames, 2);
  EXPECT_DOUBLE_EQ(f.frameTime, 0.0083333);  // 120 fps, written without the leading 0
  EXPECT_EQ(f.value(0, 8), 60.0);
  EXPECT_EQ(f.value(1, 0), -1.0);
  EXPECT_EQ(f.framesPlace.line, 17);
}

TEST(BvhReader, CrlfSpacesAndTabsReadTheSame) {
  std::string crlf;
  for (const char* c = kSmall; *c; ++c) {
    if (*c == '\n') crlf += '\r';
    crlf += *c == '\t' ? ' ' : *c;
  }
  const BvhFile a = parseBvh(kSmall, "a.bvh"), b = parseBvh(crlf, "b.bvh");
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.joints.size(), b.joints.size());
  EXPECT_EQ(b.joints[1].name, "mixamorig:Spine");  // no '\r' in the name
  EXPECT_EQ(b.joints[1].place.line, 6);
}

TEST(BvhReader, JointsWithoutChannelsAndThreePositionChannels) {
  std::string t = replaced(kSmall, "CHANNELS 3 Yrotation Zrotation Xrotation", "CHANNELS 0");
  t = replaced(t, "1 2 3 10 20 30 40 50 60", "1 2 3 10 20 30");
  t = replaced(t, "-1 -2 -3 -10 -20 -30 -40 -50 -60", "0 0 0 0 0 0");
  const BvhFile f = parseBvh(t, "t.bvh");
  EXPECT_TRUE(f.joints[1].channels.empty());
  EXPECT_EQ(f.channelCount, 6);
  const BvhFile p = parseBvh(replaced(kSmall, "Yrotation Zrotation Xrotation", "Zposition Xposition Yposition"), "t");
  EXPECT_EQ(p.joints[1].channels[0], Channel::Zposition);
}

TEST(BvhReader, ErrorsCarryTheirPlaceAndRule) {
  // the frame count disagrees with the rows: at the count's keyword
  EXPECT_EQ(errorOf(replaced(kSmall, "Frames: 2", "Frames: 3")), "17:1 bvh.frames");
  EXPECT_EQ(errorOf(replaced(kSmall, "Frames: 2", "Frames: 1")), "20:1 bvh.frames");  // a row too many
  // a row with a value missing: at its first value
  EXPECT_EQ(errorOf(replaced(kSmall, "-1 -2 -3 -10 -20 -30 -40 -50 -60", "-1 -2 -3 -10 -20 -30 -40 -50")),
            "20:1 bvh.frames");
  // numbers
  EXPECT_EQ(errorOf(replaced(kSmall, "40 50 60", "40 nan 60")), "19:19 bvh.number");
  EXPECT_EQ(errorOf(replaced(kSmall, "40 50 60", "40 1e999 60")), "19:19 bvh.number");
  EXPECT_EQ(errorOf(replaced(kSmall, "40 50 60", "40 5,0 60")), "19:19 bvh.number");
  EXPECT_EQ(errorOf(replaced(kSmall, "40 50 60", "40 -2e9 60")), "19:19 bvh.number");  // beyond +-1e9
  EXPECT_EQ(errorOf(replaced(kSmall, "OFFSET 0 10.5 -1", "OFFSET 0 inf -1")), "8:12 bvh.number");
  // channels
  EXPECT_EQ(errorOf(replaced(kSmall, "CHANNELS 3 Yrotation", "CHANNELS 4 Yrotation")), "9:12 bvh.channels");
  EXPECT_EQ(errorOf(replaced(kSmall, "Zrotation Xrotation\n", "Zrotation Yrotation\n")), "9:34 bvh.channels");
  EXPECT_EQ(errorOf(replaced(kSmall, "Zrotation Xrotation\n", "Zrotation Wrotation\n")), "9:34 bvh.channels");
  // syntax
  EXPECT_EQ(errorOf(replaced(kSmall, "\t\t}\n\t}\n}\n", "\t\t}\n\t}\n")), "15:1 bvh");  // a '}' missing
  EXPECT_EQ(errorOf(replaced(kSmall, "\t\tOFFSET 0 10.5 -1\n", "")), "8:3 bvh");        // no OFFSET
  EXPECT_EQ(errorOf("HIER"), "1:1 bvh");
  EXPECT_EQ(errorOf(""), "1:1 bvh");
  EXPECT_EQ(errorOf(replaced(kSmall, "JOINT mixamorig:Spine", "JOINT mixamorig:Hips")), "6:8 bvh.name");
  // truncated in the middle of the motion
  const std::string s = kSmall;
  EXPECT_EQ(errorOf(s.substr(0, s.size() - 10)), "20:1 bvh.frames");
  EXPECT_EQ(errorOf(s.substr(0, s.find("MOTION") + 6)), "16:7 bvh");
}

TEST(BvhReader, LimitsAreCheckedBeforeAllocating) {
  // ten million frames declared: refused at once at the count, without reading or reserving them
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(errorOf(replaced(kSmall, "Frames: 2", "Frames: 10000000")), "17:9 limit");
  std::string deep = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\n";
  for (int i = 1; i <= 300; ++i) deep += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  EXPECT_EQ(errorOf(deep), std::to_string(2 + 3 * 256) + ":1 limit");  // the 257th level
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
  BvhLimits few;
  few.maxJoints = 1;
  EXPECT_THROW(parseBvh(kSmall, "t.bvh", few), InputError);
}
