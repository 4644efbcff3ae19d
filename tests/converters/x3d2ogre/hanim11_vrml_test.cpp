// H-Anim 1.1 humanoids in VRML97, written for these tests on the 1.1 standard's public prototype
// interfaces (Humanoid, Joint, Segment, Site; hanim.md §8): converted by x3d2ogre --binary and posed
// by OGRE itself (libOgreMain), with every expected position worked out by hand below. Each file is
// also translated to the XML encoding by tovrmlx3d and must convert to the same model.
#include "converters/x3d/scene_input.h"
#include "converters/x3d2ogre/conversion.h"
#include "tests/converters/support/model_compare.h"
#include "tests/support/ogre_oracle.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace hanim;
using namespace hanim::test;

namespace {

const std::string kTool = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";

/// The H-Anim 1.1 prototypes (interfaces of the 1.1 specification; the bodies are the usual
/// Transform/Group, which the converter does not use: it maps instances by interface).
const std::string kProtos = R"(PROTO Joint [
  exposedField SFVec3f    center           0 0 0
  exposedField MFNode     children         [ ]
  exposedField MFFloat    llimit           [ ]
  exposedField SFRotation limitOrientation 0 0 1 0
  exposedField SFString   name             ""
  exposedField SFRotation rotation         0 0 1 0
  exposedField SFVec3f    scale            1 1 1
  exposedField SFRotation scaleOrientation 0 0 1 0
  exposedField MFFloat    stiffness        [ 0 0 0 ]
  exposedField SFVec3f    translation      0 0 0
  exposedField MFFloat    ulimit           [ ]
  exposedField MFInt32    skinCoordIndex   [ ]
  exposedField MFFloat    skinCoordWeight  [ ]
]
{
  Transform {
    children IS children  center IS center  rotation IS rotation  scale IS scale
    scaleOrientation IS scaleOrientation  translation IS translation
  }
}
PROTO Segment [
  exposedField SFVec3f  centerOfMass     0 0 0
  exposedField MFNode   children         [ ]
  exposedField SFNode   coord            NULL
  exposedField MFNode   displacers       [ ]
  exposedField SFFloat  mass             0
  exposedField MFFloat  momentsOfInertia [ 0 0 0 0 0 0 0 0 0 ]
  exposedField SFString name             ""
]
{ Group { children IS children } }
PROTO Site [
  exposedField MFNode     children    [ ]
  exposedField SFString   name        ""
  exposedField SFVec3f    translation 0 0 0
  exposedField SFRotation rotation    0 0 1 0
]
{ Transform { children IS children translation IS translation rotation IS rotation } }
PROTO Humanoid [
  exposedField SFVec3f    center           0 0 0
  exposedField MFNode     humanoidBody     [ ]
  exposedField MFString   info             [ ]
  exposedField MFNode     joints           [ ]
  exposedField SFString   name             ""
  exposedField SFRotation rotation         0 0 1 0
  exposedField SFVec3f    scale            1 1 1
  exposedField SFRotation scaleOrientation 0 0 1 0
  exposedField MFNode     segments         [ ]
  exposedField MFNode     sites            [ ]
  exposedField SFVec3f    translation      0 0 0
  exposedField SFString   version          "1.1"
  exposedField MFNode     viewpoints       [ ]
]
{
  Transform {
    center IS center  rotation IS rotation  scale IS scale  translation IS translation
    children [ Group { children IS viewpoints } Group { children IS humanoidBody } ]
  }
}
)";

/// Kick: 1.1 names (HumanoidRoot), offsets in center, a shin segment under l_knee with one
/// triangle, and a 2 s clip turning l_knee about +X from 0 to pi/2.
const std::string kKick = "#VRML V2.0 utf8\n# H-Anim 1.1 test humanoid: a kicking leg\n" + kProtos + R"(
DEF Kicker Humanoid {
  name "kicker"
  info [ "authorName=the tests" ]
  humanoidBody [
    DEF hanim_HumanoidRoot Joint {
      name "HumanoidRoot" center 0 1 0
      children [
        DEF hanim_l_hip Joint {
          name "l_hip" center 0.1 0.9 0
          children [
            DEF hanim_l_knee Joint {
              name "l_knee" center 0.1 0.5 0
              children [
                Segment {
                  name "l_calf"
                  children Shape {
                    geometry IndexedFaceSet {
                      coord Coordinate { point [ 0.1 0.5 0, 0.1 0.1 0, 0.15 0.1 0 ] }
                      coordIndex [ 0 1 2 -1 ]
                      solid FALSE
                    }
                  }
                }
                Site { name "l_knee_pt" translation 0.1 0.5 0.05 }
              ]
            }
          ]
        }
      ]
    }
  ]
}
DEF Kick TimeSensor { cycleInterval 2 loop TRUE }
DEF KneeTurn OrientationInterpolator { key [ 0 1 ] keyValue [ 1 0 0 0, 1 0 0 1.5707963267948966 ] }
ROUTE Kick.fraction_changed TO KneeTurn.set_fraction
ROUTE KneeTurn.value_changed TO hanim_l_knee.set_rotation
)";

/// Wave: what older files do. Joint offsets in translation (no center); names carrying the DEF
/// prefix (sarge_HumanoidRoot); a placeholder Joint {} outside the humanoid; skinCoordIndex on a
/// joint of a humanoid without skin; a 4 s clip turning the elbow about +Z from 0 to pi/2.
const std::string kWave = "#VRML V2.0 utf8\n# H-Anim 1.1 test humanoid: an arm, older-file style\n" + kProtos + R"(
Joint { }
DEF Sarge Humanoid {
  name "sarge"
  humanoidBody DEF sarge_root Joint {
    name "sarge_HumanoidRoot" translation 0 1 0
    children DEF sarge_shoulder Joint {
      name "sarge_l_shoulder" translation 0.2 0.4 0
      children DEF sarge_elbow Joint {
        name "sarge_l_elbow" translation 0.3 0 0
        skinCoordIndex [ 0 1 ] skinCoordWeight [ 1 1 ]
        children Segment {
          name "sarge_l_forearm"
          children Shape {
            geometry IndexedFaceSet {
              coord Coordinate { point [ 0 0 0, 0.3 0 0, 0.3 0.05 0 ] }
              coordIndex [ 0 1 2 -1 ]
              solid FALSE
            }
          }
        }
      }
    }
  }
}
DEF Wave TimeSensor { cycleInterval 4 }
DEF ElbowTurn OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 0, 0 0 1 1.5707963267948966 ] }
ROUTE Wave.fraction_changed TO ElbowTurn.set_fraction
ROUTE ElbowTurn.value_changed TO sarge_elbow.set_rotation
)";

struct Converted {
  TempDir dir;
  RunResult run;
  std::string out() const { return dir.file("out"); }
};

std::unique_ptr<Converted> convert(const std::string& name, const std::string& text) {
  auto c = std::make_unique<Converted>();
  writeText(c->dir.file(name + ".wrl"), text);
  c->run = run({kTool, c->dir.file(name + ".wrl"), "-o", c->out(), "--binary"});
  EXPECT_EQ(c->run.exitCode, 0) << c->run.err;
  return c;
}

glm::dvec3 bonePosition(OgreOracle& ogre, const std::string& skeleton, const std::string& clip, float t,
                        const std::string& bone) {
  for (const OgreBone& b : ogre.pose(skeleton, {{clip, t, 1.0f}}))
    if (b.name == bone) return b.position;
  ADD_FAILURE() << "no bone " << bone;
  return glm::dvec3(NAN);
}

/// True when some skinned vertex of the mesh is within 1e-5 of `p`.
bool hasVertex(const std::vector<std::vector<glm::vec3>>& submeshes, const glm::dvec3& p) {
  for (const auto& s : submeshes)
    for (const glm::vec3& v : s)
      if (glm::length(glm::dvec3(v) - p) < 1e-5) return true;
  return false;
}

bool haveTovrmlx3d() { return run({"sh", "-c", "command -v tovrmlx3d"}).exitCode == 0; }

/// The converter on the .wrl and on tovrmlx3d's XML translation of it: the same model.
void expectSameAsXmlTranslation(const std::string& name, const std::string& text) {
  if (!haveTovrmlx3d()) GTEST_SKIP() << "tovrmlx3d not installed (scripts/install-deps.sh: view3dscene)";
  TempDir dir;
  writeText(dir.file(name + ".wrl"), text);
  const RunResult t = run({"tovrmlx3d", dir.file(name + ".wrl"), "--encoding", "xml"});
  ASSERT_EQ(t.exitCode, 0) << t.err;
  writeText(dir.file(name + ".x3d"), t.out);
  Diagnostics dw, dx;
  const x3d::Conversion w = x3d::convertX3d(dir.file(name + ".wrl"), {}, dw);
  const x3d::Conversion x = x3d::convertX3d(dir.file(name + ".x3d"), {}, dx);
  expectSameModel(w, x, 1e-6);
  EXPECT_EQ(ruleCounts(dw), ruleCounts(dx)) << dw.format() << "---\n" << dx.format();
}

}  // namespace

// Kick (H-Anim 1.1): l_knee turns about +X by (pi/2) t/2 around its center (0.1, 0.5, 0).
// The shin vertex (0.1, 0.1, 0) is (0, -0.4, 0) from the knee; turned by a about X it is
// (0, -0.4 cos a, -0.4 sin a): t = 1 s, a = pi/4: (0.1, 0.5 - 0.282843, -0.282843); t = 2 s,
// a = pi/2: (0.1, 0.5, -0.4). (0.15, 0.1, 0) likewise, 0.05 further in x. The knee's own vertex
// stays.
TEST(Hanim11Vrml, KickPosesInOgreAsWorkedOut) {
  auto c = convert("kick", kKick);
  // HumanoidRoot is the 1.1 name of humanoid_root (a note), nothing else to say but the site.
  EXPECT_NE(c->run.err.find("[name.alias]"), std::string::npos) << c->run.err;
  EXPECT_EQ(c->run.err.find("warning"), std::string::npos) << c->run.err;
  OgreOracle ogre(c->out());
  EXPECT_EQ(ogre.animations("kick.skeleton"), std::vector<std::string>{"Kick"});
  const glm::dvec3 knee = bonePosition(ogre, "kick.skeleton", "Kick", 1.0f, "l_knee");
  EXPECT_NEAR(glm::length(knee - glm::dvec3(0.1, 0.5, 0)), 0.0, 1e-6);
  EXPECT_NEAR(glm::length(bonePosition(ogre, "kick.skeleton", "Kick", 0.0f, "humanoid_root") - glm::dvec3(0, 1, 0)),
              0.0, 1e-6);
  const auto rest = ogre.skinnedPositions("kick.mesh", {{"Kick", 0.0f, 1.0f}});
  EXPECT_TRUE(hasVertex(rest, {0.1, 0.1, 0}));
  EXPECT_TRUE(hasVertex(rest, {0.15, 0.1, 0}));
  const double d = 0.4 * std::sqrt(0.5);
  const auto half = ogre.skinnedPositions("kick.mesh", {{"Kick", 1.0f, 1.0f}});
  EXPECT_TRUE(hasVertex(half, {0.1, 0.5 - d, -d}));
  EXPECT_TRUE(hasVertex(half, {0.15, 0.5 - d, -d}));
  EXPECT_TRUE(hasVertex(half, {0.1, 0.5, 0}));
  const auto end = ogre.skinnedPositions("kick.mesh", {{"Kick", 2.0f, 1.0f}});
  EXPECT_TRUE(hasVertex(end, {0.1, 0.5, -0.4}));
  EXPECT_TRUE(hasVertex(end, {0.15, 0.5, -0.4}));
}

// Wave (older-file style): the offsets are translations, so the joints sit at the running sums:
// root (0, 1, 0), shoulder (0.2, 1.4, 0), elbow (0.5, 1.4, 0); the forearm's vertex (0.3, 0, 0) in
// the elbow's frame is at (0.8, 1.4, 0). The elbow turns about +Z by (pi/2) t/4: at t = 2 s by
// pi/4, (0.3, 0, 0) -> (0.3 cos 45°, 0.3 sin 45°, 0) = (0.212132, 0.212132, 0), so
// (0.712132, 1.612132, 0); at t = 4 s by pi/2: (0, 0.3, 0), so (0.5, 1.7, 0). (0.3, 0.05, 0) at
// t = 4 s: (-0.05, 0.3, 0) -> (0.45, 1.7, 0).
TEST(Hanim11Vrml, OlderFileStyleConvertsAsBrowsersDrawIt) {
  auto c = convert("wave", kWave);
  // The prefixed names are taken as the standard joints, each with a warning naming the plain name.
  for (const char* plain : {"name it 'HumanoidRoot'", "name it 'l_shoulder'", "name it 'l_elbow'"})
    EXPECT_NE(c->run.err.find(plain), std::string::npos) << plain << "\n" << c->run.err;
  // The skin indices of a humanoid without skin: one warning, ignored; nothing fails.
  EXPECT_NE(c->run.err.find("[skin.no-coord]"), std::string::npos) << c->run.err;
  EXPECT_EQ(c->run.err.find("error"), std::string::npos) << c->run.err;
  OgreOracle ogre(c->out());
  EXPECT_NEAR(glm::length(bonePosition(ogre, "wave.skeleton", "Wave", 0.0f, "l_shoulder") - glm::dvec3(0.2, 1.4, 0)),
              0.0, 1e-6);
  EXPECT_NEAR(glm::length(bonePosition(ogre, "wave.skeleton", "Wave", 0.0f, "l_elbow") - glm::dvec3(0.5, 1.4, 0)), 0.0,
              1e-6);
  EXPECT_TRUE(hasVertex(ogre.skinnedPositions("wave.mesh", {{"Wave", 0.0f, 1.0f}}), {0.8, 1.4, 0}));
  const double h = 0.3 * std::sqrt(0.5);
  EXPECT_TRUE(hasVertex(ogre.skinnedPositions("wave.mesh", {{"Wave", 2.0f, 1.0f}}), {0.5 + h, 1.4 + h, 0}));
  const auto end = ogre.skinnedPositions("wave.mesh", {{"Wave", 4.0f, 1.0f}});
  EXPECT_TRUE(hasVertex(end, {0.5, 1.7, 0}));
  EXPECT_TRUE(hasVertex(end, {0.45, 1.7, 0}));
}

TEST(Hanim11Vrml, KickConvertsAsItsXmlTranslation) { expectSameAsXmlTranslation("kick", kKick); }
TEST(Hanim11Vrml, WaveConvertsAsItsXmlTranslation) { expectSameAsXmlTranslation("wave", kWave); }

// gzip is told by the content, in the x3d2ogre command: the kick gzipped as kick.wrl.gz, and
// gzipped under a plain .x3d name (as archives store files), gives the bytes of the plain .wrl's
// outputs, named by the stem.
TEST(Hanim11Vrml, GzippedUnderAnyNameConvertsToTheSameOutputs) {
  TempDir dir;
  for (const char* sub : {"plain", "gz", "named"}) std::filesystem::create_directories(dir.file(sub));
  writeText(dir.file("plain/kick.wrl"), kKick);
  writeText(dir.file("gz/kick.wrl.gz"), x3d::gzip(kKick));
  writeText(dir.file("named/kick.x3d"), x3d::gzip(kKick));
  for (const char* in : {"plain/kick.wrl", "gz/kick.wrl.gz", "named/kick.x3d"}) {
    const RunResult r =
        run({kTool, dir.file(in), "-o", dir.file(std::string(in).substr(0, std::string(in).find('/')) + "/out")});
    ASSERT_EQ(r.exitCode, 0) << in << "\n" << r.err;
  }
  for (const char* out : {"kick.skeleton.xml", "kick.mesh.xml", "kick.material"}) {
    SCOPED_TRACE(out);
    const std::string plain = readText(dir.file(std::string("plain/out/") + out));
    ASSERT_FALSE(plain.empty());
    EXPECT_EQ(readText(dir.file(std::string("gz/out/") + out)), plain);
    EXPECT_EQ(readText(dir.file(std::string("named/out/") + out)), plain);
  }
}
