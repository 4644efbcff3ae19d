// `pha bake`: the baked clip reproduces the live blender (within 0.01 deg and 1e-5 m at key times),
// judged by independent readers: core's OGRE XML reader + sampler, OGRE 1.12 itself, tinygltf +
// the Khronos validator, and an X3D re-reading that composes the HAnimJoint fields.
#include "pha/bake_clip.h"
#include "pha/bake_gltf.h"
#include "pha/bake_ogre.h"
#include "pha/bake_x3d.h"
#include "pha/cli/program.h"
#include "pha/linker.h"
#include "pha/loader.h"

#include "core/ogre_xml.h"
#include "core/xml_document.h"
#include "tests/pha/blend_support/blend_fixtures.h"
#include "tests/support/ogre_oracle.h"
#include "tests/support/png_image.h"
#include "tests/support/test_model.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <libxml/tree.h>
#include <tiny_gltf.h>

#include <functional>
#include <map>
#include <regex>
#include <sstream>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::blendtest;

namespace {

// A walk stride (root +0.7 m along Z, knee swinging 0 -> 40 -> 0) twice, a 90 deg turn, then a
// clip whose shoulder starts 50 deg away: root motion, an automatic transition and a given one.
Timeline program() {
  TimelineBuilder b;
  Clip walk, turn, wave;
  walk.name = "walk";
  walk.length = 1.0f;
  Track root;
  root.bone = "humanoid_root";
  for (int k = 0; k <= 4; ++k) {
    Key key;
    key.time = k * 0.25f;
    key.pose.translation = glm::vec3(0.0f, 0.9f - 0.02f * float(k % 2), 0.175f * k);
    root.keys.push_back(key);
  }
  walk.tracks.push_back(root);
  walk.tracks.push_back(rotXTrack("l_knee", {{0.0f, 0.0}, {0.5f, 40.0}, {1.0f, 0.0}}, glm::vec3(0.0f, -0.4f, 0.0f)));
  turn.name = "turn";
  turn.length = 1.0f;
  Track tr;
  tr.bone = "humanoid_root";
  for (int k = 0; k <= 2; ++k) {
    Key key;
    key.time = k * 0.5f;
    key.pose.translation = glm::vec3(0.0f, 0.9f, 0.0f);
    key.pose.rotation = rotY(45.0 * k);
    tr.keys.push_back(key);
  }
  turn.tracks.push_back(tr);
  wave.name = "wave";
  wave.length = 1.0f;
  wave.tracks.push_back(
      rotXTrack("l_shoulder", {{0.0f, 50.0}, {0.5f, 80.0}, {1.0f, 50.0}}, glm::vec3(0.2f, 0.4f, 0.0f)));
  const uint32_t w = b.clip(walk), t = b.clip(turn), v = b.clip(wave);
  b.play(w, 1.0);
  b.play(w, 1.0);
  b.play(t, 1.0, 0.3);
  b.play(v, 1.0);
  return b.build();
}

void expectClipMatchesBlender(const Clip& read, Blender& p, const std::vector<double>& times, const Skeleton& s) {
  Pose live;
  for (double t : times) {
    p.pose(t, live);
    for (const Track& tr : read.tracks) {
      const Transform got = sampleTrack(tr, float(t));
      const Transform& want = live[size_t(s.find(tr.bone))];
      ASSERT_LT(gapDeg(got.rotation, want.rotation), 0.01) << tr.bone << " at " << t;
      ASSERT_LT(glm::length(got.translation - want.translation), 1e-5) << tr.bone << " at " << t;
    }
  }
}

TEST(Bake, OgreXmlReproducesTheBlenderAtKeyTimes) {
  const Timeline tl = program();
  const Skeleton s = smallSkeleton();
  Blender p(tl, s);
  const BakeOptions o;
  const Clip baked = bakeClip(p, tl, o);
  EXPECT_EQ(baked.name, "main");  // named after the entry procedure
  EXPECT_FLOAT_EQ(baked.length, 4.0f);
  const std::vector<double> times = bakeKeyTimes(p, tl, o);
  // Key times include every clip key (e.g. 1.25 = second walk's key 0.25), the transition window
  // of the given 0.3 s boundary (mode 2: [2.85, 3.15]) and the segment starts.
  for (double t : {0.25, 1.25, 2.85, 3.0, 3.15, 4.0})
    EXPECT_TRUE(std::any_of(times.begin(), times.end(), [&](double v) { return std::fabs(v - t) < 1e-6; })) << t;
  test::TempDir dir;
  test::writeText(dir.file("baked.skeleton.xml"), bakeOgreSkeletonXml(s, baked));
  const SkeletonFile back = readSkeletonXmlFile(dir.file("baked.skeleton.xml"));
  ASSERT_EQ(back.clips.size(), 1u);
  expectClipMatchesBlender(back.clips[0], p, times, s);
  // Root motion is baked in: the end of the second stride is 1.4 m ahead.
  const Transform root = sampleTrack(*back.clips[0].track("humanoid_root"), 2.0f);
  EXPECT_NEAR(root.translation.z, 1.4, 1e-5);
}

TEST(Bake, ResampledAtFpsStaysClose) {
  const Timeline tl = program();
  const Skeleton s = smallSkeleton();
  Blender p(tl, s);
  BakeOptions o;
  o.fps = 30.0;
  const Clip baked = bakeClip(p, tl, o);
  EXPECT_EQ(baked.tracks[0].keys.size(), 121u);  // 4 s at 30 fps: 0, 1/30, ..., 4
  expectClipMatchesBlender(baked, p, bakeKeyTimes(p, tl, o), s);
  // Between keys (half a frame off) the error is bounded by the motion in 1/60 s: well under 2 deg.
  Pose live;
  double worst = 0.0;
  for (int i = 0; i < 120; ++i) {
    const double t = (i + 0.5) / 30.0;
    p.pose(t, live);
    for (const Track& tr : baked.tracks)
      worst = std::max(worst, gapDeg(sampleTrack(tr, float(t)).rotation, live[size_t(s.find(tr.bone))].rotation));
  }
  EXPECT_LT(worst, 2.0);
}

// OGRE itself (OgreXMLConverter + libOgreMain) plays the baked animation: its derived bone
// positions equal our model pose at key times.
TEST(Bake, OgreItselfPlaysTheBakedAnimation) {
  const Timeline tl = program();
  const Skeleton s = smallSkeleton();
  Blender p(tl, s);
  const Clip baked = bakeClip(p, tl, {});
  test::TempDir dir;
  test::writeText(dir.file("baked.skeleton.xml"), bakeOgreSkeletonXml(s, baked));
  std::string log;
  ASSERT_EQ(test::ogreXmlConvert(dir.file("baked.skeleton.xml"), dir.file("baked.skeleton"), &log), 0) << log;
  test::OgreOracle oracle(dir.path());
  std::vector<Transform> model(s.bones.size());
  for (double t : {0.5, 1.25, 3.0, 3.5}) {
    const std::vector<test::OgreBone> bones = oracle.pose("baked.skeleton", {{"main", float(t), 1.0f}});
    p.modelPose(t, model.data());
    for (const test::OgreBone& b : bones) {
      const int i = s.find(b.name);
      ASSERT_GE(i, 0);
      EXPECT_LT(glm::length(glm::dvec3(model[size_t(i)].translation) - b.position), 1e-4) << b.name << " at " << t;
      EXPECT_LT(deg(angleBetween(glm::dquat(model[size_t(i)].rotation), b.orientation)), 0.01) << b.name << " at " << t;
    }
  }
}

std::vector<float> floats(const std::string& s) {
  std::vector<float> v;
  std::string t = s;
  std::replace(t.begin(), t.end(), ',', ' ');
  std::istringstream in(t);
  float f;
  while (in >> f) v.push_back(f);
  return v;
}

// An X3D bake read back independently of the writer: the joints' centres and parents from the
// HAnimJoint elements, the interpolators by the joint their ROUTE drives, and the joints composed
// as X3D composes them (T(translation) T(center) R(rotation) T(-center), parent first).
struct BakedX3d {
  std::map<std::string, glm::vec3> center;
  std::map<std::string, std::string> parent;  ///< "" for a root
  std::vector<std::string> order;             ///< joints in document order
  double cycleInterval = 0.0;
  std::map<std::string, std::vector<float>> rotKeys, rotValues, posValues;  ///< by joint name
  std::vector<std::string> translated;                                      ///< joints a ROUTE sets the translation of
  size_t followRoutes = 0;                                                  ///< ROUTEs into the viewpoint FollowView

  /// Each joint's moved centre (humanoid coordinates) at key k.
  std::map<std::string, glm::vec3> movedCentres(size_t k) const {
    std::map<std::string, glm::mat4> world;
    std::map<std::string, glm::vec3> moved;
    for (const std::string& j : order) {
      glm::quat r(1, 0, 0, 0);
      glm::vec3 tr(0.0f);
      if (auto v = rotValues.find(j); v != rotValues.end()) {
        const float* a = &v->second[k * 4];
        r = quatFromAxisAngle(glm::vec3(a[0], a[1], a[2]), a[3]);
      }
      if (auto v = posValues.find(j); v != posValues.end())
        tr = glm::vec3(v->second[k * 3], v->second[k * 3 + 1], v->second[k * 3 + 2]);
      const glm::vec3 c = center.at(j);
      const glm::mat4 local =
          glm::translate(glm::mat4(1.0f), tr + c) * glm::mat4_cast(r) * glm::translate(glm::mat4(1.0f), -c);
      const std::string& p = parent.at(j);
      world[j] = (p.empty() ? glm::mat4(1.0f) : world.at(p)) * local;
      moved[j] = glm::vec3(world[j] * glm::vec4(c, 1.0f));
    }
    return moved;
  }
};

BakedX3d readBakedX3d(const std::string& x3d) {
  XmlDocument doc = XmlDocument::parseMemory(x3d, "baked.x3d");
  BakedX3d b;
  std::map<std::string, std::vector<float>> keys, rotations, positions;  // by interpolator DEF
  std::map<std::string, std::string> target;                             // interpolator DEF -> joint name
  std::function<void(xmlNode*, const std::string&)> walk = [&](xmlNode* n, const std::string& par) {
    for (xmlNode* c = n->children; c; c = c->next) {
      if (c->type != XML_ELEMENT_NODE) continue;
      const std::string name = reinterpret_cast<const char*>(c->name);
      std::string next = par;
      if (name == "HAnimJoint" && attribute(c, "name")) {
        const std::string j = *attribute(c, "name");
        const std::vector<float> v = floats(*attribute(c, "center"));
        b.center[j] = glm::vec3(v[0], v[1], v[2]);
        b.parent[j] = par;
        b.order.push_back(j);
        next = j;
      } else if (name == "OrientationInterpolator") {
        keys[*attribute(c, "DEF")] = floats(*attribute(c, "key"));
        rotations[*attribute(c, "DEF")] = floats(*attribute(c, "keyValue"));
      } else if (name == "PositionInterpolator") {
        positions[*attribute(c, "DEF")] = floats(*attribute(c, "keyValue"));
      } else if (name == "ROUTE" && *attribute(c, "toField") != "set_fraction") {
        const std::string to = *attribute(c, "toNode");
        if (to == "FollowView") ++b.followRoutes;
        if (to.rfind("hanim_", 0) != 0) continue;
        target[*attribute(c, "fromNode")] = to.substr(std::string("hanim_").size());
        if (*attribute(c, "toField") == "translation") b.translated.push_back(target[*attribute(c, "fromNode")]);
      } else if (name == "TimeSensor") {
        b.cycleInterval = floats(*attribute(c, "cycleInterval"))[0];
      }
      walk(c, next);
    }
  };
  walk(doc.root(), "");
  for (auto [from, to] : {std::pair{&keys, &b.rotKeys}, {&rotations, &b.rotValues}, {&positions, &b.posValues}})
    for (auto& [def, v] : *from)
      if (target.count(def)) (*to)[target[def]] = v;
  return b;
}

// X3D: re-read the document, compose every HAnimJoint as X3D does from the interpolators' key
// values, and compare each joint's moved centre with our model pose.
TEST(Bake, X3dHumanoidReproducesTheBlender) {
  const Timeline tl = program();
  const Skeleton s = smallSkeleton();
  Blender p(tl, s);
  const Clip baked = bakeClip(p, tl, {});
  const BakedX3d x = readBakedX3d(bakeX3d(s, baked, "Test"));
  EXPECT_NEAR(x.cycleInterval, 4.0, 1e-6);
  ASSERT_EQ(x.center.size(), s.bones.size());
  ASSERT_EQ(x.rotKeys.size(), baked.tracks.size());
  EXPECT_EQ(x.translated, std::vector<std::string>{"humanoid_root"});  // R3.7: only the root translates
  EXPECT_EQ(x.followRoutes, 1u);                                       // the viewpoint follows
  const std::vector<float>& keys = x.rotKeys.begin()->second;
  std::vector<Transform> model(s.bones.size());
  for (size_t k = 0; k < keys.size(); k += 7) {
    const double t = keys[k] * 4.0;
    p.modelPose(t, model.data());
    const std::map<std::string, glm::vec3> moved = x.movedCentres(k);
    for (size_t b = 0; b < s.bones.size(); ++b)
      EXPECT_LT(glm::length(moved.at(s.bones[b].name) - model[b].translation), 1e-5) << s.bones[b].name << " at " << t;
  }
}

// A non-root joint whose baked translation is more than float noise: the X3D rotates it only and
// says so, naming the joint (R3.7); noise of 1e-6 m is left out silently.
TEST(Bake, X3dLeavesOutTranslationsOfNonRootJointsAndNamesThem) {
  const Skeleton s = smallSkeleton();
  Clip c;
  c.name = "stretch";
  c.length = 1.0f;
  c.tracks.push_back(rotXTrack("l_knee", {{0.0f, 0.0}, {1.0f, 30.0}}, glm::vec3(0.0f, -0.45f, 0.0f)));  // 5 cm
  c.tracks.push_back(rotXTrack("l_elbow", {{0.0f, 0.0}, {1.0f, 30.0}}, glm::vec3(0.0f, -0.300001f, 0.0f)));
  Diagnostics report;
  X3dBakeModel model;
  model.skeleton = &s;
  model.diagnosticsFile = "stretch.pha";
  const BakedX3d x = readBakedX3d(bakeX3d(model, c, &report));
  ASSERT_EQ(report.items.size(), 1u) << report.format();
  EXPECT_EQ(report.items[0].rule, "anim.translation");
  EXPECT_EQ(report.items[0].node, "l_knee");
  EXPECT_NE(report.items[0].message.find("0.05 m"), std::string::npos) << report.items[0].message;
  EXPECT_TRUE(x.translated.empty());
  EXPECT_EQ(x.rotKeys.size(), 2u);
}

// glTF: the .glb (with the test mesh: a vertex with 6 weights, bones listed child-first) passes the
// Khronos validator with no errors, and its animation re-read with tinygltf matches the blender.
TEST(Bake, GlbPassesTheKhronosValidatorAndMatches) {
  const Skeleton s = test::testSkeleton();
  const std::vector<Clip> clips = test::testClips();
  TimelineBuilder b;
  const uint32_t c0 = b.clip(clips[0]);
  b.play(c0, 1.0);
  b.play(c0, 1.5);
  const Timeline tl = b.build();
  Blender p(tl, s);
  const Clip baked = bakeClip(p, tl, {});
  const Mesh mesh = test::testMesh();
  const std::string glb = bakeGlb(s, baked, &mesh);
  test::TempDir dir;
  test::writeText(dir.file("baked.glb"), glb);
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(glb.data()),
                                          unsigned(glb.size())))
      << err;
  ASSERT_EQ(m.animations.size(), 1u);
  ASSERT_EQ(m.skins.size(), 1u);
  EXPECT_EQ(m.animations[0].name, "main");
  auto floatsOf = [&](int accessor) {
    const tinygltf::Accessor& a = m.accessors[size_t(accessor)];
    const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
    const float* f = reinterpret_cast<const float*>(m.buffers[0].data.data() + v.byteOffset + a.byteOffset);
    return std::vector<float>(f, f + v.byteLength / 4);
  };
  Pose live;
  for (const tinygltf::AnimationChannel& ch : m.animations[0].channels) {
    if (ch.target_path != "rotation") continue;
    const tinygltf::AnimationSampler& smp = m.animations[0].samplers[size_t(ch.sampler)];
    const std::vector<float> in = floatsOf(smp.input), out = floatsOf(smp.output);
    for (size_t k = 0; k < in.size(); ++k) {
      p.pose(in[k], live);
      const glm::quat q(out[k * 4 + 3], out[k * 4], out[k * 4 + 1], out[k * 4 + 2]);
      EXPECT_LT(gapDeg(q, live[size_t(ch.target_node)].rotation), 0.01);
    }
  }
  const std::string validator = std::string(HANIM_SOURCE_DIR) + "/.tools/node_modules/gltf-validator";
  if (!test::fileExists(validator + "/package.json"))
    GTEST_SKIP() << "gltf-validator not installed (scripts/install-deps.sh)";
  const test::RunResult r =
      test::run({"node", std::string(HANIM_SOURCE_DIR) + "/tests/pha/blend_support/validate_gltf.js", validator,
                 dir.file("baked.glb")});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("errors 0"), std::string::npos) << r.out;
}

// The X3D bake plays in an X3D browser (viewers.md §6): view3dscene renders the humanoid at two
// times and the pictures differ (the animation is routed), and neither is empty.
TEST(Bake, X3dPlaysInView3dscene) {
  if (test::run({"sh", "-c", "command -v view3dscene && command -v xvfb-run"}).exitCode != 0)
    GTEST_SKIP() << "view3dscene or xvfb-run not installed (scripts/install-deps.sh)";
  const Timeline tl = program();
  const Skeleton s = smallSkeleton();
  Blender p(tl, s);
  test::TempDir dir;
  test::writeText(dir.file("baked.x3d"), bakeX3d(s, bakeClip(p, tl, {}), "Test"));
  std::vector<std::string> shots;
  for (const char* t : {"0", "0.5"}) {
    const std::string out = dir.file(std::string("shot") + t + ".png");
    const test::RunResult r = test::run(
        {"xvfb-run", "-a", "view3dscene", dir.file("baked.x3d"), "--screenshot", t, out, "--geometry", "200x300"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_TRUE(test::fileExists(out)) << r.err;
    shots.push_back(test::readText(out));
    EXPECT_EQ(r.err.find("Error"), std::string::npos) << r.err;
  }
  EXPECT_NE(shots[0], shots[1]);
  EXPECT_GT(shots[0].size(), 1000u);  // an empty 200x300 view3dscene frame is 840 bytes (measured)
}

// A PHA root of our own in a temporary folder: lib/Clips.skeleton.xml with program()'s clips and
// a main.pha that plays them (walk twice, turn with transition 0.3, wave); model = smallSkeleton().
struct CliRoot {
  test::TempDir dir;
  std::string pha = std::string(HANIM_BINARY_DIR) + "/pha/pha";
  CliRoot() {
    const Timeline tl = program();
    std::vector<Clip> clips;
    for (const ClipRef& r : tl.clips) clips.push_back(*r.clip);
    test::run({"mkdir", "-p", dir.file("lib")});
    test::writeText(dir.file("lib/Clips.skeleton.xml"), writeSkeletonXml(smallSkeleton(), clips));
    test::writeText(dir.file("model.skeleton.xml"), writeSkeletonXml(smallSkeleton(), {}));
    test::writeText(dir.file("main.pha"),
                    "<?xml version=\"1.0\"?>\n<pha tickLength=\"1\">\n  <load src=\"lib.Clips\"/>\n"
                    "  <procedure name=\"main\">\n    <call name=\"walk\" duration=\"1\" repeat=\"2\"/>\n"
                    "    <call name=\"turn\" duration=\"1\" transition=\"0.3\"/>\n"
                    "    <call name=\"wave\" duration=\"1\"/>\n  </procedure>\n</pha>\n");
  }
  test::RunResult bake(std::vector<std::string> extra) {
    std::vector<std::string> a{pha, "bake", dir.file("main.pha"), "--model", dir.file("model.skeleton.xml")};
    a.insert(a.end(), extra.begin(), extra.end());
    return test::run(a);
  }
};

// The CLI: each format, deterministic bytes, no overwrite without --force, usage errors exit 2,
// and the OGRE output equals the library's bake of the same program.
TEST(Bake, Cli) {
  CliRoot root;
  if (!test::fileExists(root.pha)) GTEST_SKIP() << "pha not built";
  for (const char* out : {"walk.skeleton.xml", "walk.x3d", "walk.glb"}) {
    const test::RunResult r = root.bake({"-o", root.dir.file(out)});
    EXPECT_EQ(r.exitCode, 0) << out << r.err;
    EXPECT_TRUE(test::fileExists(root.dir.file(out)));
  }
  ASSERT_TRUE(test::fileExists(root.dir.file("walk.skeleton.xml")));
  const std::string first = test::readText(root.dir.file("walk.skeleton.xml"));
  EXPECT_NE(first.find("<animation name=\"main\""), std::string::npos);
  const SkeletonFile back = readSkeletonXmlFile(root.dir.file("walk.skeleton.xml"));
  ASSERT_EQ(back.clips.size(), 1u);
  Blender p(program(), smallSkeleton());
  expectClipMatchesBlender(back.clips[0], p, {0.25, 1.5, 2.9, 3.0, 3.6}, smallSkeleton());
  test::RunResult r = root.bake({"-o", root.dir.file("walk.skeleton.xml")});
  EXPECT_EQ(r.exitCode, 2);  // exists, no --force
  r = root.bake({"-o", root.dir.file("walk.skeleton.xml"), "--force"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(test::readText(root.dir.file("walk.skeleton.xml")), first);  // deterministic
  r = root.bake({"-o", root.dir.file("x.out"), "--format", "fbx"});
  EXPECT_EQ(r.exitCode, 2);
  r = root.bake({"-o", root.dir.file("x.out"), "--weight", "smooth"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--weight"), std::string::npos);
  r = test::run({root.pha, "bake", root.dir.file("main.pha"), "--model", root.dir.file("none.skeleton.xml"), "-o",
                 root.dir.file("y.skeleton.xml")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_FALSE(test::fileExists(root.dir.file("y.skeleton.xml")));
}

// ---- the sample program on the sample humanoids ----

const std::string kSource = HANIM_SOURCE_DIR;
const std::string kPha = std::string(HANIM_BINARY_DIR) + "/pha/pha";
const std::string kValidator = std::string(HANIM_BINARY_DIR) + "/converters/hanim-validate";

/// The sample humanoids converted by this build's x3d2ogre, once for the whole run: FOLDER/Mira.*
/// and FOLDER/Tomas.* (.mesh.xml, .skeleton.xml, .material). "" when x3d2ogre or pha is missing.
const std::string& convertedSamples() {
  static test::TempDir dir;
  static const std::string path = [] {
    const std::string x3d2ogre = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";
    if (!test::fileExists(x3d2ogre) || !test::fileExists(kPha)) return std::string();
    for (const char* h : {"Mira", "Tomas"}) {
      const test::RunResult r = test::run({x3d2ogre, kSource + "/samples/humanoids/" + h + ".x3d", "-o", dir.path()});
      if (r.exitCode != 0) {
        ADD_FAILURE() << h << ": " << r.err;
        return std::string();
      }
    }
    return dir.path();
  }();
  return path;
}

/// `pha bake` of samples/programs/Walks.pha on MODEL into OUT.
test::RunResult bakeWalks(const std::string& model, const std::string& out) {
  return test::run({kPha, "bake", kSource + "/samples/programs/Walks.pha", "--root", kSource + "/samples/programs",
                    "--model", model, "-o", out, "--force"});
}

/// The diffuse colour of every material of an OGRE .material script, read with a regular
/// expression (not with core's reader, which the bake uses).
std::map<std::string, glm::vec3> scriptDiffuse(const std::string& script) {
  std::map<std::string, glm::vec3> d;
  const std::regex re(R"(material\s+(\S+)[^}]*?diffuse\s+(\S+)\s+(\S+)\s+(\S+))");
  for (std::sregex_iterator it(script.begin(), script.end(), re), end; it != end; ++it)
    d[(*it)[1]] = glm::vec3(std::stof((*it)[2]), std::stof((*it)[3]), std::stof((*it)[4]));
  return d;
}

/// Elements named `name` anywhere below `n`, in document order.
void elements(xmlNode* n, const std::string& name, std::vector<xmlNode*>& out) {
  for (xmlNode* c = n->children; c; c = c->next) {
    if (c->type != XML_ELEMENT_NODE) continue;
    if (name == reinterpret_cast<const char*>(c->name)) out.push_back(c);
    elements(c, name, out);
  }
}

std::vector<xmlNode*> elements(const XmlDocument& doc, const std::string& name) {
  std::vector<xmlNode*> v;
  elements(doc.root(), name, v);
  return v;
}

// Walks.pha baked to X3D on each sample humanoid, from its mesh and from its skeleton alone:
// hanim-validate finds nothing at all, and the file holds the model's own humanoid (its name, its
// joints, its LOA, no sites), the mesh as the skin with the .material's colours (one Shape per
// submesh), or one mannequin shape per segment, and a translation routed to the root only.
TEST(BakeSamples, X3dOfTheWalkOnEachSampleHumanoidValidatesClean) {
  const std::string models = convertedSamples();
  if (models.empty() || !test::fileExists(kValidator)) GTEST_SKIP() << "x3d2ogre, pha or hanim-validate not built";
  test::TempDir dir;
  for (const auto& [humanoid, loa, joints] : {std::tuple{"Mira", 2, 71}, {"Tomas", 1, 18}})
    for (const std::string kind : {"mesh", "skeleton"}) {
      const std::string what = std::string(humanoid) + " " + kind;
      const std::string out = dir.file(std::string(humanoid) + "-" + kind + ".x3d");
      const test::RunResult bake = bakeWalks(models + "/" + humanoid + "." + kind + ".xml", out);
      ASSERT_EQ(bake.exitCode, 0) << what << bake.err;
      const test::RunResult v = test::run({kValidator, out});
      EXPECT_EQ(v.exitCode, 0) << what << v.out << v.err;
      EXPECT_NE(v.out.find("0 errors, 0 warnings, 0 notes"), std::string::npos) << what << v.out << v.err;

      const XmlDocument doc = XmlDocument::parseFile(out);
      const std::vector<xmlNode*> humanoids = elements(doc, "HAnimHumanoid");
      ASSERT_EQ(humanoids.size(), 1u) << what;
      EXPECT_EQ(*attribute(humanoids[0], "name"), humanoid);
      EXPECT_EQ(*attribute(humanoids[0], "loa"), std::to_string(loa));
      EXPECT_EQ(*attribute(humanoids[0], "version"), "2.0");
      size_t defined = 0, listed = 0, segments = 0;
      for (xmlNode* j : elements(doc, "HAnimJoint")) (attribute(j, "USE") ? listed : defined) += 1;
      for (xmlNode* g : elements(doc, "HAnimSegment")) segments += attribute(g, "USE") ? 0 : 1;
      EXPECT_EQ(defined, size_t(joints)) << what;
      EXPECT_EQ(listed, size_t(joints)) << what;    // the joints list
      EXPECT_EQ(segments, size_t(joints)) << what;  // every joint of the samples is standard
      EXPECT_TRUE(elements(doc, "HAnimSite").empty()) << what;
      const BakedX3d x = readBakedX3d(test::readText(out));
      EXPECT_EQ(x.translated, std::vector<std::string>{"humanoid_root"}) << what;
      EXPECT_EQ(x.followRoutes, 1u) << what;
      std::vector<xmlNode*> skin;
      for (xmlNode* shape : elements(doc, "Shape"))
        if (attribute(shape, "containerField").value_or("") == "skin") skin.push_back(shape);
      if (kind == "skeleton") {
        EXPECT_TRUE(skin.empty()) << what;
        EXPECT_GE(elements(doc, "Shape").size(), size_t(joints)) << what;  // at least one per segment
        continue;
      }
      // the skin: one Shape per submesh, with the colours of the .material beside the mesh
      const Mesh mesh = readMeshXmlFile(models + "/" + humanoid + ".mesh.xml");
      const auto diffuse = scriptDiffuse(test::readText(models + "/" + humanoid + ".material"));
      ASSERT_EQ(skin.size(), mesh.submeshes.size()) << what;
      for (size_t i = 0; i < skin.size(); ++i) {
        std::vector<xmlNode*> m;
        elements(skin[i], "Material", m);
        ASSERT_EQ(m.size(), 1u);
        const std::vector<float> c = floats(*attribute(m[0], "diffuseColor"));
        const glm::vec3 want = diffuse.at(mesh.submeshes[i].material);
        EXPECT_LT(glm::length(glm::vec3(c[0], c[1], c[2]) - want), 1e-3) << what << " " << mesh.submeshes[i].material;
      }
      EXPECT_EQ(elements(doc, "Coordinate").size(), 1u + skin.size());  // skinCoord, then a USE per Shape
      // The clips rotate only (R3.7): played on Tomas, whose proportions differ, every joint but
      // the root keeps Tomas's own offsets, so no joint translates in either bake.
      EXPECT_EQ(bake.err.find("[anim.translation]"), std::string::npos) << humanoid << "\n" << bake.err;
    }
}

/// Pixels of `a` that differ from `b` by more than 24 in the sum of the three channels.
size_t differingPixels(const test::RgbImage& a, const test::RgbImage& b) {
  size_t n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const uint8_t *p = a.at(x, y), *q = b.at(x, y);
      n += std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 24;
    }
  return n;
}

/// Pixels that differ from the background (the colour of the top left corner), and their box.
struct Figure {
  size_t pixels = 0;
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};

Figure figureOf(const test::RgbImage& img) {
  Figure f;
  const uint8_t* bg = img.at(0, 0);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.at(x, y);
      if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) <= 24) continue;
      ++f.pixels;
      f.x0 = std::min(f.x0, x);
      f.y0 = std::min(f.y0, y);
      f.x1 = std::max(f.x1, x);
      f.y1 = std::max(f.y1, y);
    }
  return f;
}

// The X3D bakes play in view3dscene (viewers.md §6): at 1 s and at 12 s of the walk (the figure
// has walked metres away by then) the skinned figure is in the picture, inside the frame (the
// viewpoint follows it), covering a plausible part of it, in two different poses.
TEST(BakeSamples, X3dShowsTheSkinnedFigureInTwoPosesInView3dscene) {
  if (test::run({"sh", "-c", "command -v view3dscene && command -v xvfb-run"}).exitCode != 0)
    GTEST_SKIP() << "view3dscene or xvfb-run not installed (scripts/install-deps.sh)";
  const std::string models = convertedSamples();
  if (models.empty()) GTEST_SKIP() << "x3d2ogre or pha not built";
  test::TempDir dir;
  const int w = 240, h = 320;
  for (const char* humanoid : {"Mira", "Tomas"}) {
    const std::string x3d = dir.file(std::string(humanoid) + ".x3d");
    ASSERT_EQ(bakeWalks(models + "/" + humanoid + ".mesh.xml", x3d).exitCode, 0);
    std::vector<test::RgbImage> shots;
    for (const char* t : {"1", "12"}) {
      const std::string png = dir.file(std::string(humanoid) + "-" + t + ".png");
      const test::RunResult r = test::run({"xvfb-run", "-a", "view3dscene", x3d, "--screenshot", t, png, "--geometry",
                                           std::to_string(w) + "x" + std::to_string(h)});
      ASSERT_EQ(r.exitCode, 0) << r.err;
      EXPECT_EQ(r.err.find("Error"), std::string::npos) << r.err;
      shots.push_back(test::decodePng(test::readText(png)));
      ASSERT_EQ(shots.back().width, w);
      ASSERT_EQ(shots.back().height, h);
      const Figure f = figureOf(shots.back());
      std::printf("%s at %s s: %zu figure pixels in x %d..%d, y %d..%d\n", humanoid, t, f.pixels, f.x0, f.x1, f.y0,
                  f.y1);
      EXPECT_GT(f.pixels, size_t(w * h / 50)) << humanoid << " at " << t;  // not an empty or far-away view
      EXPECT_LT(f.pixels, size_t(w * h / 4)) << humanoid << " at " << t;
      EXPECT_GT(f.x0, 0);  // the whole figure inside the frame
      EXPECT_GT(f.y0, 0);
      EXPECT_LT(f.x1, w - 1);
      EXPECT_LT(f.y1, h - 1);
    }
    const size_t moved = differingPixels(shots[0], shots[1]);
    std::printf("%s: %zu pixels differ between 1 s and 12 s\n", humanoid, moved);
    EXPECT_GT(moved, figureOf(shots[0]).pixels / 10) << humanoid;  // another pose, not the same picture
  }
}

// The numbers of the X3D bake of the walk on each sample humanoid, checked by composing its
// joints from the interpolators (readBakedX3d) at key times against the blender: its local pose
// with every joint but the root kept at the model's own bind offset and the root's trajectory
// moved by the difference of the model's and the clips' root bind positions (R3.7), put together
// by the skeleton's forward kinematics. On Mira, whose proportions the clips were authored with,
// that is the blender's model pose itself.
TEST(BakeSamples, X3dOnTheSampleHumanoidsReproducesTheBlender) {
  const std::string models = convertedSamples();
  if (models.empty()) GTEST_SKIP() << "x3d2ogre or pha not built";
  LoadOptions lo;
  lo.x3dClips = pha::cli::x3dClipLoader();
  Diagnostics d;
  Program prog = loadProgram(kSource + "/samples/programs/Walks.pha", lo, d);
  const auto tl = link(prog, {}, d);
  ASSERT_TRUE(tl) << d.format();
  for (const std::string humanoid : {"Mira", "Tomas"}) {
    const Skeleton s = readSkeletonXmlFile(models + "/" + humanoid + ".skeleton.xml").skeleton;
    const Mesh mesh = readMeshXmlFile(models + "/" + humanoid + ".mesh.xml");
    Blender p(*tl, s);
    const Clip baked = bakeClip(p, *tl, {});
    X3dBakeModel model;
    model.name = humanoid;
    model.skeleton = &s;
    model.mesh = &mesh;
    Diagnostics report;
    const BakedX3d x = readBakedX3d(bakeX3d(model, baked, &report));
    EXPECT_TRUE(report.items.empty()) << humanoid << "\n" << report.format();
    // the clips' root bind position, from the clip file's own skeleton
    glm::vec3 clipRoot(0.0f);
    for (const ClipFile& f : tl->files)
      if (f.data && f.data->skeleton.find("humanoid_root") >= 0) {
        clipRoot = f.data->skeleton.bones[size_t(f.data->skeleton.find("humanoid_root"))].bind.translation;
        break;
      }
    const int root = s.find("humanoid_root");
    ASSERT_GE(root, 0);
    const glm::vec3 rootOffset = s.bones[size_t(root)].bind.translation - clipRoot;
    EXPECT_NEAR(x.cycleInterval, 25.68, 1e-6);
    const std::vector<float>& keys = x.rotKeys.at("humanoid_root");
    Pose local;
    std::vector<Transform> pose(s.bones.size());
    double worst = 0.0, worstModel = 0.0;
    for (size_t k = 0; k < keys.size(); k += 5) {
      const double t = keys[k] * 25.68;
      p.pose(t, local);
      std::vector<Transform> rotated(local.begin(), local.end());
      for (size_t b = 0; b < s.bones.size(); ++b)
        if (s.bones[b].parent >= 0) rotated[b].translation = s.bones[b].bind.translation;
      rotated[size_t(root)].translation += rootOffset;
      const std::vector<Transform> want = s.toModel(rotated);
      p.modelPose(t, pose.data());
      const std::map<std::string, glm::vec3> moved = x.movedCentres(k);
      for (size_t b = 0; b < s.bones.size(); ++b) {
        worst = std::max(worst, double(glm::length(moved.at(s.bones[b].name) - want[b].translation)));
        worstModel = std::max(worstModel, double(glm::length(moved.at(s.bones[b].name) - pose[b].translation)));
      }
    }
    std::printf(
        "%s: joint positions within %.3g m of the rotations on its own proportions, %.3g m of the blender's "
        "model pose (%zu keys)\n",
        humanoid.c_str(), worst, worstModel, (keys.size() + 4) / 5);
    EXPECT_LT(worst, 2e-5) << humanoid;
    if (humanoid == "Mira") {
      EXPECT_LT(worstModel, 2e-5);
    }
  }
}

// The glTF bake of the walk on each sample humanoid carries the materials of the .material file
// beside the mesh, and passes the Khronos validator with no errors and no warnings.
TEST(BakeSamples, GlbCarriesTheMaterialsOfTheMaterialFile) {
  const std::string models = convertedSamples();
  if (models.empty()) GTEST_SKIP() << "x3d2ogre or pha not built";
  const std::string validator = kSource + "/.tools/node_modules/gltf-validator";
  test::TempDir dir;
  for (const char* humanoid : {"Mira", "Tomas"}) {
    const std::string glb = dir.file(std::string(humanoid) + ".glb");
    const test::RunResult bake = bakeWalks(models + "/" + humanoid + ".mesh.xml", glb);
    ASSERT_EQ(bake.exitCode, 0) << bake.err;
    tinygltf::TinyGLTF loader;
    tinygltf::Model m;
    std::string err, warn;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, glb)) << err;
    const auto diffuse = scriptDiffuse(test::readText(models + "/" + humanoid + ".material"));
    ASSERT_EQ(m.materials.size(), diffuse.size()) << humanoid;
    ASSERT_EQ(m.meshes.size(), 1u);
    for (const tinygltf::Primitive& prim : m.meshes[0].primitives) {
      ASSERT_GE(prim.material, 0) << humanoid;
      const tinygltf::Material& mat = m.materials[size_t(prim.material)];
      const std::vector<double>& f = mat.pbrMetallicRoughness.baseColorFactor;
      const glm::vec3 want = diffuse.at(mat.name);
      EXPECT_LT(glm::length(glm::vec3(float(f[0]), float(f[1]), float(f[2])) - want), 1e-6) << mat.name;
      EXPECT_EQ(f[3], 1.0) << mat.name;
    }
    if (!test::fileExists(validator + "/package.json")) continue;
    const test::RunResult r =
        test::run({"node", kSource + "/tests/pha/blend_support/validate_gltf.js", validator, glb});
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("errors 0 warnings 0"), std::string::npos) << humanoid << r.out;
  }
}

// Textures: a model whose .material names a PNG beside it and a GIF. The X3D draws the PNG on the
// textured submesh (ImageTexture by its path from the output's folder, then its bare name; the
// skin's texture coordinates with t = 1 - v); the glTF embeds the PNG and leaves the GIF out with
// a warning [gltf.texture]; the Khronos validator accepts the .glb.
TEST(Bake, X3dAndGlbCarryTheTexturesThatExist) {
  CliRoot root;
  if (!test::fileExists(root.pha)) GTEST_SKIP() << "pha not built";
  test::run({"mkdir", "-p", root.dir.file("model"), root.dir.file("out")});
  const Skeleton s = test::testSkeleton();
  Mesh mesh = test::testMesh();
  mesh.submeshes[1].geometry.uvs.assign(1, {glm::vec2(0.0f, 0.0f), glm::vec2(1.0f, 0.0f), glm::vec2(0.5f, 1.0f)});
  test::writeText(root.dir.file("model/model.skeleton.xml"), writeSkeletonXml(s, {}));
  test::writeText(root.dir.file("model/model.mesh.xml"), writeMeshXml(mesh, s.bones.size()));
  auto material = [](const std::string& name, const std::string& diffuse, const std::string& texture) {
    return "material " + name + "\n{\n  technique\n  {\n    pass\n    {\n      diffuse " + diffuse +
           "\n      texture_unit\n      {\n        texture " + texture + "\n      }\n    }\n  }\n}\n";
  };
  test::writeText(root.dir.file("model/model.material"), material("test/skin", "0.9 0.7 0.5 1", "skin.png") +
                                                             material("test/cloth", "0.2 0.3 0.4 1", "cloth.gif"));
  test::RgbImage img;
  img.width = img.height = 2;
  img.rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  const std::string png = test::encodePng(img);
  test::writeText(root.dir.file("model/skin.png"), png);
  test::writeText(root.dir.file("model/cloth.gif"), std::string("GIF89a\x01\x00\x01\x00\x00\x00\x00;", 14));
  auto bake = [&](const std::string& out) {
    return test::run({root.pha, "bake", root.dir.file("main.pha"), "--model", root.dir.file("model/model.mesh.xml"),
                      "-o", root.dir.file(out)});
  };
  // X3D: both textures exist, both submeshes have texture coordinates
  test::RunResult r = bake("out/walk.x3d");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const XmlDocument doc = XmlDocument::parseFile(root.dir.file("out/walk.x3d"));
  const std::vector<xmlNode*> textures = elements(doc, "ImageTexture");
  ASSERT_EQ(textures.size(), 2u);
  EXPECT_EQ(*attribute(textures[0], "url"), "\"../model/skin.png\" \"skin.png\"");
  EXPECT_EQ(*attribute(textures[1], "url"), "\"../model/cloth.gif\" \"cloth.gif\"");
  const std::vector<xmlNode*> texCoords = elements(doc, "TextureCoordinate");
  ASSERT_EQ(texCoords.size(), 2u);  // DEF'd in the first Shape, USEd in the second
  const std::vector<float> st = floats(*attribute(texCoords[0], "point"));
  const size_t points = mesh.submeshes[0].geometry.positions.size() + mesh.submeshes[1].geometry.positions.size();
  ASSERT_EQ(st.size(), 2 * points);
  for (size_t v = 0; v < mesh.submeshes[0].geometry.positions.size(); ++v) {
    EXPECT_NEAR(st[2 * v], mesh.submeshes[0].geometry.uvs[0][v].x, 1e-5);
    EXPECT_NEAR(st[2 * v + 1], 1.0 - mesh.submeshes[0].geometry.uvs[0][v].y, 1e-5);  // X3D's t points up
  }
  EXPECT_EQ(*attribute(texCoords[1], "USE"), "SkinTexCoord");
  // glTF: the PNG embedded, the GIF left out with a warning
  r = bake("out/walk.glb");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("cloth.gif: warning: texture is neither PNG nor JPEG"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[gltf.texture]"), std::string::npos) << r.err;
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, root.dir.file("out/walk.glb"))) << err;
  ASSERT_EQ(m.images.size(), 1u);
  const tinygltf::BufferView& view = m.bufferViews[size_t(m.images[0].bufferView)];
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(m.buffers[0].data.data()) + view.byteOffset, view.byteLength),
            png);
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.materials[0].name, "test/skin");
  EXPECT_EQ(m.materials[0].pbrMetallicRoughness.baseColorTexture.index, 0);
  EXPECT_EQ(m.materials[1].pbrMetallicRoughness.baseColorTexture.index, -1);
  EXPECT_NEAR(m.materials[1].pbrMetallicRoughness.baseColorFactor[2], 0.4, 1e-6);
  const std::string validator = kSource + "/.tools/node_modules/gltf-validator";
  if (!test::fileExists(validator + "/package.json")) GTEST_SKIP() << "gltf-validator not installed";
  r = test::run(
      {"node", kSource + "/tests/pha/blend_support/validate_gltf.js", validator, root.dir.file("out/walk.glb")});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("errors 0 warnings 0"), std::string::npos) << r.out;
}

}  // namespace

namespace {

// The language-2 samples (pha-spec §10): the morning routine at each intensity, worked out by hand
// from Routine.pha (reps = 2 + 2i squats of max(1, 4 - i) ticks; arm circles 2 ticks x i from i = 2,
// else a 2-tick idle; idle 2 + warm_up 16 + bow 3 + idle 4 around them), and the teacher's swing
// variation; both baked onto Tomas to X3D, and the baked files validate clean.
TEST(BakeSamples, Language2SamplesLinkAsWorkedOutAndBakeValidatorClean) {
  const std::string models = convertedSamples();
  if (models.empty() || !test::fileExists(kValidator)) GTEST_SKIP() << "x3d2ogre, pha or hanim-validate not built";
  LoadOptions lo;
  lo.x3dClips = pha::cli::x3dClipLoader();
  lo.root = kSource + "/samples/programs";  // what the library gets from its pha.config.xml in the tools
  struct Want {
    int intensity;
    double ticks;
    size_t squats, circles;
  };
  for (const Want w : {Want{1, 2 + 16 + 4 * 3 + 2 + 3 + 4, 4, 0}, Want{2, 2 + 16 + 6 * 2 + 2 * 2 + 3 + 4, 6, 2},
                       Want{3, 2 + 16 + 8 * 1 + 2 * 3 + 3 + 4, 8, 3}}) {
    Diagnostics d;
    Program p = loadProgram(kSource + "/samples/programs/morning/Routine.pha", lo, d);
    LinkOptions o;
    o.arguments = {{"intensity", std::to_string(w.intensity)}};
    const auto tl = link(p, o, d);
    ASSERT_TRUE(tl) << d.format();
    EXPECT_DOUBLE_EQ(tl->ticks, w.ticks) << w.intensity;
    size_t squats = 0, circles = 0;
    for (const ClipInstance& in : tl->instances) {
      squats += tl->refOf(in).name == "body_movements.Body.squat";
      // the routine's own arm circles (the warm-up has some too)
      circles += tl->refOf(in).name == "exercises.Exercises.arm_circles" &&
                 tl->procedures[tl->paths[in.path].procedure] == "morning.Routine.main";
      if (tl->refOf(in).name == "body_movements.Body.squat") EXPECT_DOUBLE_EQ(in.ticks, std::max(1, 4 - w.intensity));
    }
    EXPECT_EQ(squats, w.squats) << w.intensity;
    EXPECT_EQ(circles, w.circles) << w.intensity;
  }
  // My_Swing: Swing's main (idle 2, Shim_Sham 12, bow 4) with each of the 2 rounds of Shim_Sham
  // (Half_Break 4 + wave 2 = 6 own ticks, x 12/12) dancing the override: super's steps and turn
  // (1 + 1 + 2 = 4 own ticks) in 3 of its 4 ticks, then a 1-tick squat.
  Diagnostics d;
  Program p = loadProgram(kSource + "/samples/programs/dance/My_Swing.pha", lo, d);
  const auto tl = link(p, {}, d);
  ASSERT_TRUE(tl) << d.format();
  std::string seq;
  for (const ClipInstance& in : tl->instances) {
    const std::string& n = tl->refOf(in).name;
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s%s:%g", seq.empty() ? "" : " ", n.substr(n.rfind('.') + 1).c_str(), in.ticks);
    seq += buf;
  }
  EXPECT_EQ(seq,
            "idle:2 left_step:0.75 right_step:0.75 turn_left:1.5 squat:1 wave:2 left_step:0.75 right_step:0.75 "
            "turn_left:1.5 squat:1 wave:2 bow:4");
  test::TempDir dir;
  for (const auto& [program, args] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"morning/Routine.pha", {"--arg", "intensity=3"}}, {"dance/My_Swing.pha", {}}}) {
    std::vector<std::string> argv = {kPha,
                                     "bake",
                                     kSource + "/samples/programs/" + program,
                                     "--model",
                                     models + "/Tomas.mesh.xml",
                                     "-o",
                                     dir.file("baked.x3d"),
                                     "--force"};
    argv.insert(argv.end(), args.begin(), args.end());
    const test::RunResult bake = test::run(argv);
    ASSERT_EQ(bake.exitCode, 0) << program << bake.err;
    const test::RunResult v = test::run({kValidator, dir.file("baked.x3d")});
    EXPECT_EQ(v.exitCode, 0) << program << v.out << v.err;
    EXPECT_NE(v.out.find("0 errors, 0 warnings, 0 notes"), std::string::npos) << program << v.out;
  }
}

}  // namespace
