// viewer/x3d_clip_tool: `.x3d` clip files converted by running x3d2ogre as a child process.
#include "viewer/x3d_clip_tool.h"

#include "core/diagnostics.h"
#include "core/process_temp_dir.h"
#include "tests/converters/bvh2hanim/test_figure.h"
#include "tests/support/test_util.h"
#include "viewer/mannequin.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>

namespace hanim::viewer {
namespace {

using hanim::test::fileExists;
using hanim::test::TempDir;
using hanim::test::writeText;

const std::string kX3d2ogre = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";

const std::string kBvh2hanim = std::string(HANIM_BINARY_DIR) + "/converters/bvh2hanim";

/// Sets HANIM_X3D2OGRE (or another variable) for one test and puts back what was there.
class ToolOverride {
 public:
  explicit ToolOverride(const std::string& value, std::string variable = "HANIM_X3D2OGRE")
      : variable_(std::move(variable)) {
    if (const char* v = std::getenv(variable_.c_str())) before_ = v;
    ::setenv(variable_.c_str(), value.c_str(), 1);
  }
  ~ToolOverride() {
    if (before_)
      ::setenv(variable_.c_str(), before_->c_str(), 1);
    else
      ::unsetenv(variable_.c_str());
  }

 private:
  std::string variable_;
  std::optional<std::string> before_;
};

size_t entriesIn(const std::string& dir) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(X3dClipTool, ConvertsTheSampleStepsLikeTheConverterItself) {
  const std::string steps = std::string(HANIM_SOURCE_DIR) + "/samples/programs/feet_movements1/Steps.x3d";
  if (!fileExists(kX3d2ogre) || !fileExists(steps)) GTEST_SKIP() << "x3d2ogre or the samples missing";
  const ToolOverride tool(kX3d2ogre);
  std::ostringstream diagnostics;
  const SkeletonFile clips = x3dClipTool(diagnostics)(steps);
  EXPECT_EQ(diagnostics.str(), "");  // the sample converts cleanly
  // what x3d2ogre --clips-only writes, read by the same reader
  TempDir dir;
  ASSERT_EQ(test::run({kX3d2ogre, "--clips-only", steps, "-o", dir.path()}).exitCode, 0);
  const SkeletonFile direct = readSkeletonXmlFile(dir.file("Steps.skeleton.xml"));
  ASSERT_EQ(clips.clips.size(), direct.clips.size());
  ASSERT_GE(clips.clips.size(), 2u);
  for (size_t i = 0; i < clips.clips.size(); ++i) {
    EXPECT_EQ(clips.clips[i].name, direct.clips[i].name);
    EXPECT_EQ(clips.clips[i].length, direct.clips[i].length);
    EXPECT_EQ(clips.clips[i].tracks.size(), direct.clips[i].tracks.size());
  }
  EXPECT_EQ(clips.skeleton.bones.size(), direct.skeleton.bones.size());
  EXPECT_EQ(entriesIn(processTempDir()), 0u);  // each conversion's folder is removed
}

// The failure reads as the converter library's own would (the PHA loader reports it the same way
// with or without a process in between); a file name with a space needs no shell quoting.
TEST(X3dClipTool, AFileTheToolRejectsIsAnInputErrorWithTheToolsDiagnostic) {
  if (!fileExists(kX3d2ogre)) GTEST_SKIP() << "x3d2ogre missing";
  const ToolOverride tool(kX3d2ogre);
  TempDir dir;
  const std::string bad = dir.file("Broken Clips.x3d");
  writeText(bad, "<X3D><Scene><Transform/></Scene></X3D>\n");
  std::ostringstream diagnostics;
  try {
    x3dClipTool(diagnostics)(bad);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.file, bad);
    EXPECT_EQ(e.diagnostic.rule, "humanoid.missing");
    EXPECT_EQ(e.diagnostic.severity, Severity::Error);
    EXPECT_EQ(std::string(e.what()), e.diagnostic.message);
    EXPECT_EQ(e.diagnostic.message.rfind("no humanoid in this file", 0), 0u) << e.diagnostic.message;
  }
  EXPECT_EQ(diagnostics.str(), "");  // the only line became the error
  EXPECT_EQ(entriesIn(processTempDir()), 0u);
}

TEST(X3dClipTool, TheToolsNotesReachTheUser) {
  if (!fileExists(kX3d2ogre)) GTEST_SKIP() << "x3d2ogre missing";
  const ToolOverride tool(kX3d2ogre);
  TempDir dir;
  const std::string fig = dir.file("Fig.x3d");
  writeText(fig, R"(<X3D profile='Immersive' version='3.3'><Scene>
<HAnimHumanoid name='fig'>
  <HAnimJoint DEF='R' containerField='skeleton' name='humanoid_root' center='0 1 0'>
    <HAnimJoint name='l_ankle' center='0.1 0.1 0'/>
  </HAnimJoint>
</HAnimHumanoid>
<TimeSensor DEF='Bob' cycleInterval='2'/>
<PositionInterpolator DEF='P' key='0 0.5 1' keyValue='0 0 0 0 0.1 0 0 0 0'/>
<ROUTE fromNode='Bob' fromField='fraction_changed' toNode='P' toField='set_fraction'/>
<ROUTE fromNode='P' fromField='value_changed' toNode='R' toField='set_translation'/>
</Scene></X3D>
)");
  std::ostringstream diagnostics;
  const SkeletonFile clips = x3dClipTool(diagnostics)(fig);
  ASSERT_EQ(clips.clips.size(), 1u);
  EXPECT_EQ(clips.clips[0].name, "Bob");
  EXPECT_FLOAT_EQ(clips.clips[0].length, 2.0f);
  EXPECT_EQ(clips.skeleton.find("l_talocrural"), 1);  // the 1.x name mapped, and said so:
  EXPECT_EQ(diagnostics.str(), fig +
                                   ":4:5: note: joint 'l_ankle' is an H-Anim 1.x/alias name; its bone is named "
                                   "'l_talocrural' [name.alias]\n");
}

TEST(X3dClipTool, TheEnvironmentOverridesTheLookupAndAMissingToolIsSaid) {
  const ToolOverride tool("/nonexistent/x3d2ogre");
  EXPECT_EQ(findX3d2ogre(), "/nonexistent/x3d2ogre");
  std::ostringstream diagnostics;
  try {
    x3dClipTool(diagnostics)("any.x3d");
    FAIL() << "no error";
  } catch (const InputError&) {
    FAIL() << "not the file's fault";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x3d2ogre"), std::string::npos) << e.what();
  }
}

// A capture (R4.4: .bvh) goes through bvh2hanim and then x3d2ogre: without a model its own
// humanoid with one clip named after the file, (frames - 1) frame times long; with one, the
// model's skeleton carrying the motion, the retargeting said in bvh2hanim's notes, which call the
// model file the viewer writes "the figure's model". Every folder made is removed with the loader.
TEST(X3dClipTool, ACaptureIsConvertedByBvh2hanimOntoTheModelGiven) {
  if (!fileExists(kX3d2ogre) || !fileExists(kBvh2hanim)) GTEST_SKIP() << "x3d2ogre or bvh2hanim missing";
  const ToolOverride tool(kX3d2ogre), bvh(kBvh2hanim, "HANIM_BVH2HANIM");
  TempDir dir;
  hanim::test::TestFigureOptions o;
  o.frames = 31;
  o.frameTime = 0.01;
  const std::string capture = dir.file("Jump.bvh");
  writeText(capture, hanim::test::testFigureBvh(o));
  std::ostringstream own;
  const SkeletonFile plain = x3dClipTool(own)(capture);
  ASSERT_EQ(plain.clips.size(), 1u);
  EXPECT_EQ(plain.clips[0].name, "Jump");
  EXPECT_NEAR(plain.clips[0].length, 0.3, 1e-6);  // 30 frame times of 0.01 s
  EXPECT_EQ(plain.skeleton.bones[0].name, "humanoid_root");
  EXPECT_GE(plain.skeleton.find("l_elbow"), 0);                              // the Biovision LeftElbow
  EXPECT_NE(own.str().find(capture + ":"), std::string::npos) << own.str();  // its notes: units, sites
  EXPECT_EQ(own.str().find("retargeted"), std::string::npos) << own.str();

  const Mannequin m = makeMannequin(MannequinDetail::small());
  std::ostringstream notes;
  {
    const pha::X3dClipLoader load = x3dClipTool(notes, &m.skeleton);
    const SkeletonFile on = load(capture);
    ASSERT_EQ(on.skeleton.bones.size(), m.skeleton.bones.size());
    for (size_t b = 0; b < on.skeleton.bones.size(); ++b) {
      EXPECT_EQ(on.skeleton.bones[b].name, m.skeleton.bones[b].name);
      // through bvh2hanim's X3D, positions written to 6 decimals (metres)
      EXPECT_LE(glm::length(on.skeleton.bones[b].bind.translation - m.skeleton.bones[b].bind.translation), 1e-6f);
    }
    ASSERT_EQ(on.clips.size(), 1u);
    EXPECT_EQ(on.clips[0].name, "Jump");
    EXPECT_NEAR(on.clips[0].length, 0.3, 1e-6);
    EXPECT_NE(on.clips[0].track("l_shoulder"), nullptr);
    EXPECT_EQ(load(capture).clips.size(), 1u);   // the model file is written once and used again
    EXPECT_GE(entriesIn(processTempDir()), 1u);  // the model's folder, while the loader lives
  }
  EXPECT_NE(notes.str().find(capture + ": note: retargeted onto the figure's model: the root's translation "
                                       "scaled by "),
            std::string::npos)
      << notes.str();
  EXPECT_EQ(notes.str().find(processTempDir()), std::string::npos) << notes.str();
  EXPECT_EQ(entriesIn(processTempDir()), 0u);
}

TEST(X3dClipTool, ACaptureBvh2hanimRejectsIsAnInputErrorAtItsLine) {
  if (!fileExists(kX3d2ogre) || !fileExists(kBvh2hanim)) GTEST_SKIP() << "x3d2ogre or bvh2hanim missing";
  const ToolOverride tool(kX3d2ogre), bvh(kBvh2hanim, "HANIM_BVH2HANIM");
  TempDir dir;
  const std::string bad = dir.file("Bad Capture.bvh");
  writeText(bad, "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 4 Xrotation\n");
  const Mannequin m = makeMannequin(MannequinDetail::small());
  std::ostringstream diagnostics;
  try {
    x3dClipTool(diagnostics, &m.skeleton)(bad);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.file, bad);
    EXPECT_EQ(e.diagnostic.line, 5);
    EXPECT_EQ(e.diagnostic.column, 10);
    EXPECT_EQ(e.diagnostic.rule, "bvh.channels");
    EXPECT_EQ(e.diagnostic.message, "CHANNELS 4: a joint has 0, 3 or 6 channels");
  }
  EXPECT_EQ(diagnostics.str(), "");
  EXPECT_EQ(entriesIn(processTempDir()), 0u);
}

TEST(X3dClipTool, AMissingBvh2hanimIsSaid) {
  const ToolOverride bvh("/nonexistent/bvh2hanim", "HANIM_BVH2HANIM");
  EXPECT_EQ(findBvh2hanim(), "/nonexistent/bvh2hanim");
  std::ostringstream diagnostics;
  try {
    x3dClipTool(diagnostics)("any.bvh");
    FAIL() << "no error";
  } catch (const InputError&) {
    FAIL() << "not the file's fault";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/bvh2hanim"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hanim::viewer
