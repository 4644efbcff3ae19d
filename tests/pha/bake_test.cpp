// `pha bake`: the baked clip reproduces the live blender (within 0.01 deg and 1e-5 m at key times),
// judged by independent readers: core's OGRE XML reader + sampler, OGRE 1.12 itself, tinygltf +
// the Khronos validator, and an X3D re-reading that composes the HAnimJoint fields.
#include "pha/bake_clip.h"
#include "pha/bake_gltf.h"
#include "pha/bake_ogre.h"
#include "pha/bake_x3d.h"

#include "core/ogre_xml.h"
#include "core/xml_document.h"
#include "tests/pha/blend_support/blend_fixtures.h"
#include "tests/support/ogre_oracle.h"
#include "tests/support/test_model.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <libxml/tree.h>
#include <tiny_gltf.h>

#include <map>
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

// X3D: re-read the document, compose every HAnimJoint as X3D does (T(translation) T(center)
// R(rotation) T(-center), parent first) from the interpolators' key values, and compare each
// joint's moved centre with our model pose.
TEST(Bake, X3dHumanoidReproducesTheBlender) {
  const Timeline tl = program();
  const Skeleton s = smallSkeleton();
  Blender p(tl, s);
  const Clip baked = bakeClip(p, tl, {});
  const std::string x3d = bakeX3d(s, baked, "Test");
  XmlDocument doc = XmlDocument::parseMemory(x3d, "baked.x3d");
  std::map<std::string, glm::vec3> center;
  std::map<std::string, std::string> parent;
  std::map<std::string, std::vector<float>> rotKeys, rotValues, posValues;
  std::map<std::string, std::string> target;  // interpolator DEF -> joint name
  std::function<void(xmlNode*, const std::string&)> walk = [&](xmlNode* n, const std::string& par) {
    for (xmlNode* c = n->children; c; c = c->next) {
      if (c->type != XML_ELEMENT_NODE) continue;
      const std::string name = reinterpret_cast<const char*>(c->name);
      std::string next = par;
      if (name == "HAnimJoint" && attribute(c, "name")) {
        const std::string j = *attribute(c, "name");
        const std::vector<float> v = floats(*attribute(c, "center"));
        center[j] = glm::vec3(v[0], v[1], v[2]);
        parent[j] = par;
        next = j;
      } else if (name == "OrientationInterpolator") {
        rotKeys[*attribute(c, "DEF")] = floats(*attribute(c, "key"));
        rotValues[*attribute(c, "DEF")] = floats(*attribute(c, "keyValue"));
      } else if (name == "PositionInterpolator") {
        posValues[*attribute(c, "DEF")] = floats(*attribute(c, "keyValue"));
      } else if (name == "ROUTE" && *attribute(c, "toField") != "set_fraction") {
        // interpolator -> joint: which joint each interpolator drives
        std::string j = *attribute(c, "toNode");
        target[*attribute(c, "fromNode")] = j.substr(std::string("hanim_").size());
      } else if (name == "TimeSensor") {
        EXPECT_NEAR(floats(*attribute(c, "cycleInterval"))[0], 4.0, 1e-6);
      }
      walk(c, next);
    }
  };
  walk(doc.root(), "");
  // the interpolators by the joint their ROUTE drives
  for (auto* values : {&rotKeys, &rotValues, &posValues}) {
    std::map<std::string, std::vector<float>> byJoint;
    for (auto& [def, v] : *values) {
      ASSERT_TRUE(target.count(def)) << def << " drives no joint";
      byJoint[target[def]] = v;
    }
    *values = byJoint;
  }
  ASSERT_EQ(center.size(), s.bones.size());
  ASSERT_EQ(rotKeys.size(), baked.tracks.size());
  EXPECT_EQ(posValues.count("humanoid_root"), 1u);
  const std::vector<float>& keys = rotKeys.begin()->second;
  std::vector<Transform> model(s.bones.size());
  for (size_t k = 0; k < keys.size(); k += 7) {
    const double t = keys[k] * 4.0;
    std::map<std::string, glm::mat4> world;
    std::function<glm::mat4(const std::string&)> W = [&](const std::string& j) -> glm::mat4 {
      if (j.empty()) return glm::mat4(1.0f);
      auto it = world.find(j);
      if (it != world.end()) return it->second;
      glm::quat r(1, 0, 0, 0);
      glm::vec3 tr(0.0f);
      if (rotValues.count(j)) {
        const float* a = &rotValues[j][k * 4];
        r = quatFromAxisAngle(glm::vec3(a[0], a[1], a[2]), a[3]);
      }
      if (posValues.count(j)) tr = glm::vec3(posValues[j][k * 3], posValues[j][k * 3 + 1], posValues[j][k * 3 + 2]);
      const glm::vec3 c = center[j];
      const glm::mat4 local =
          glm::translate(glm::mat4(1.0f), tr + c) * glm::mat4_cast(r) * glm::translate(glm::mat4(1.0f), -c);
      return world[j] = W(parent[j]) * local;
    };
    p.modelPose(t, model.data());
    for (size_t b = 0; b < s.bones.size(); ++b) {
      const glm::vec3 moved = glm::vec3(W(s.bones[b].name) * glm::vec4(center[s.bones[b].name], 1.0f));
      EXPECT_LT(glm::length(moved - model[b].translation), 1e-5) << s.bones[b].name << " at " << t;
    }
  }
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

}  // namespace
