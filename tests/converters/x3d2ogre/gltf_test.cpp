// `x3d2ogre --gltf` (architecture.md §4: "also Foo.glb"): the Khronos glTF validator accepts the
// .glb of the samples and corpus humanoids with 0 errors; an independent glTF evaluation (tinygltf's
// loader, node matrices, LINEAR samplers, matrix skinning written here, no converter or core code)
// gives the same joint positions and skinned vertices as OGRE itself (libOgreMain on the binary
// .skeleton/.mesh of the same run) within 1e-4 of the humanoid's height; the report lists the .glb;
// textures are embedded; output stays all-or-nothing.
#include "core/ogre_xml.h"
#include "tests/support/ogre_oracle.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>

using namespace hanim::test;

namespace {

const std::string kTool = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";
const std::string kValidatorDir = std::string(HANIM_SOURCE_DIR) + "/.tools/node_modules/gltf-validator";
const std::string kValidateJs = std::string(HANIM_SOURCE_DIR) + "/tests/pha/blend_support/validate_gltf.js";

tinygltf::Model loadGlb(const std::string& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  const bool ok = loader.LoadBinaryFromFile(&m, &err, &warn, path);
  EXPECT_TRUE(ok) << err;
  return m;
}

/// The floats of an accessor (tightly packed or strided), `width` per element.
std::vector<float> floatsOf(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors[size_t(accessor)];
  const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
  const size_t width = size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type)));
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const size_t stride = v.byteStride ? v.byteStride : width * 4;
  const unsigned char* base = m.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
  std::vector<float> out(a.count * width);
  for (size_t i = 0; i < a.count; ++i) std::memcpy(&out[i * width], base + i * stride, width * 4);
  return out;
}

template <class T>
std::vector<T> intsOf(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors[size_t(accessor)];
  const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
  const size_t width = size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type)));
  const unsigned char* base = m.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
  std::vector<T> out(a.count * width);
  std::memcpy(out.data(), base, out.size() * sizeof(T));
  return out;
}

struct NodeTrs {
  glm::dvec3 t{0.0};
  glm::dquat r{1, 0, 0, 0};
  glm::dvec3 s{1.0};
};

/// glTF 2.0 §3.11 animation sampling, LINEAR: clamp outside the inputs, lerp for vectors, slerp
/// for rotations.
void applyChannel(const tinygltf::Model& m, const tinygltf::Animation& a, const tinygltf::AnimationChannel& c, double t,
                  NodeTrs& trs) {
  const tinygltf::AnimationSampler& s = a.samplers[size_t(c.sampler)];
  EXPECT_EQ(s.interpolation, "LINEAR");
  const std::vector<float> in = floatsOf(m, s.input), out = floatsOf(m, s.output);
  const size_t w = out.size() / in.size();
  size_t i0 = 0, i1 = 0;
  double u = 0;
  if (t <= in.front()) {
    i0 = i1 = 0;
  } else if (t >= in.back()) {
    i0 = i1 = in.size() - 1;
  } else {
    i1 = size_t(std::upper_bound(in.begin(), in.end(), float(t)) - in.begin());
    if (i1 >= in.size()) i1 = in.size() - 1;
    i0 = i1 - 1;
    u = (t - in[i0]) / (in[i1] - in[i0]);
  }
  auto at = [&](size_t i, size_t k) { return double(out[i * w + k]); };
  if (c.target_path == "rotation") {
    const glm::dquat a0(at(i0, 3), at(i0, 0), at(i0, 1), at(i0, 2)), a1(at(i1, 3), at(i1, 0), at(i1, 1), at(i1, 2));
    trs.r = glm::normalize(glm::slerp(a0, a1, u));
  } else {
    const glm::dvec3 v0(at(i0, 0), at(i0, 1), at(i0, 2)), v1(at(i1, 0), at(i1, 1), at(i1, 2));
    (c.target_path == "translation" ? trs.t : trs.s) = v0 + (v1 - v0) * u;
  }
}

/// World matrix of every node at time t of animation `anim` (-1: the nodes' own TRS).
std::vector<glm::dmat4> worldMatrices(const tinygltf::Model& m, int anim, double t) {
  std::vector<NodeTrs> local(m.nodes.size());
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const tinygltf::Node& n = m.nodes[i];
    EXPECT_TRUE(n.matrix.empty());
    if (n.translation.size() == 3) local[i].t = {n.translation[0], n.translation[1], n.translation[2]};
    if (n.rotation.size() == 4) local[i].r = glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    if (n.scale.size() == 3) local[i].s = {n.scale[0], n.scale[1], n.scale[2]};
  }
  if (anim >= 0)
    for (const auto& c : m.animations[size_t(anim)].channels)
      applyChannel(m, m.animations[size_t(anim)], c, t, local[size_t(c.target_node)]);
  std::vector<glm::dmat4> world(m.nodes.size(), glm::dmat4(1.0));
  std::vector<int> parent(m.nodes.size(), -1);
  for (size_t i = 0; i < m.nodes.size(); ++i)
    for (int c : m.nodes[i].children) parent[size_t(c)] = int(i);
  std::vector<bool> done(m.nodes.size(), false);
  std::function<void(size_t)> solve = [&](size_t i) {
    if (done[i]) return;
    const glm::dmat4 l = glm::translate(glm::dmat4(1.0), local[i].t) * glm::mat4_cast(local[i].r) *
                         glm::scale(glm::dmat4(1.0), local[i].s);
    if (parent[i] >= 0) solve(size_t(parent[i]));
    world[i] = parent[i] >= 0 ? world[size_t(parent[i])] * l : l;
    done[i] = true;
  };
  for (size_t i = 0; i < m.nodes.size(); ++i) solve(i);
  return world;
}

/// glTF 2.0 §3.7.3 skinning: v' = sum_i w_i * world(joint_i) * inverseBind_i * v, per primitive.
std::vector<std::vector<glm::dvec3>> skinnedVertices(const tinygltf::Model& m, const std::vector<glm::dmat4>& world) {
  const tinygltf::Skin& skin = m.skins.at(0);
  const std::vector<float> ibm = floatsOf(m, skin.inverseBindMatrices);
  std::vector<glm::dmat4> jointMatrix;
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    glm::mat4 inv;
    std::memcpy(&inv[0][0], &ibm[j * 16], 64);
    jointMatrix.push_back(world[size_t(skin.joints[j])] * glm::dmat4(inv));
  }
  std::vector<std::vector<glm::dvec3>> out;
  for (const tinygltf::Primitive& p : m.meshes.at(0).primitives) {
    const std::vector<float> pos = floatsOf(m, p.attributes.at("POSITION"));
    const std::vector<float> w = floatsOf(m, p.attributes.at("WEIGHTS_0"));
    const std::vector<uint16_t> jt = intsOf<uint16_t>(m, p.attributes.at("JOINTS_0"));
    std::vector<glm::dvec3> v(pos.size() / 3);
    for (size_t i = 0; i < v.size(); ++i) {
      const glm::dvec4 p0(pos[i * 3], pos[i * 3 + 1], pos[i * 3 + 2], 1.0);
      glm::dvec4 acc(0.0);
      for (size_t k = 0; k < 4; ++k) acc += double(w[i * 4 + k]) * (jointMatrix[jt[i * 4 + k]] * p0);
      v[i] = glm::dvec3(acc);
    }
    out.push_back(v);
  }
  return out;
}

struct GltfCase {
  const char* name;
  const char* path;  // relative to the source tree ("samples/...") or the corpus ("x3d/...")
  bool skinned;
};

std::string inputOf(const GltfCase& c) {
  if (std::strncmp(c.path, "samples/", 8) == 0) return std::string(HANIM_SOURCE_DIR) + "/" + c.path;
  return corpusFile(c.path);
}

class GltfOutput : public ::testing::TestWithParam<GltfCase> {};

TEST_P(GltfOutput, ValidAndPosesLikeOgre) {
  const GltfCase c = GetParam();
  const std::string input = inputOf(c);
  if (input.empty() || !fileExists(input)) GTEST_SKIP() << "input not available";
  TempDir dir;
  const RunResult r = run({kTool, input, "-o", dir.path(), "--gltf", "--binary", "--report", "json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string glb = dir.file(std::string(c.name) + ".glb");
  ASSERT_TRUE(fileExists(glb));
  const nlohmann::json report = nlohmann::json::parse(r.out);
  const auto& outputs = report["files"][0]["outputs"];
  EXPECT_NE(std::find(outputs.begin(), outputs.end(), glb), outputs.end()) << outputs.dump();
  const double height = std::max(report["files"][0]["height"].get<double>(), 1.0);
  const double tol = 1e-4 * height;

  if (fileExists(kValidatorDir + "/package.json")) {
    const RunResult v = run({"node", kValidateJs, kValidatorDir, glb});
    EXPECT_EQ(v.exitCode, 0) << v.out << v.err;
    EXPECT_NE(v.out.find("errors 0 "), std::string::npos) << v.out;
  } else {
    ADD_FAILURE() << "gltf-validator not installed in .tools (scripts/install-deps.sh)";
  }

  const tinygltf::Model m = loadGlb(glb);
  OgreOracle ogre(dir.path());
  const std::string skeleton = std::string(c.name) + ".skeleton";
  const std::vector<std::string> anims = ogre.animations(skeleton);
  ASSERT_EQ(m.animations.size(), anims.size());
  std::map<std::string, int> nodeOf;
  for (size_t i = 0; i < m.nodes.size(); ++i) nodeOf[m.nodes[i].name] = int(i);

  auto compare = [&](int anim, const std::string& name, double t) {
    const std::vector<glm::dmat4> world = worldMatrices(m, anim, t);
    std::vector<OgreState> states;
    if (anim >= 0) states.push_back({name, float(t), 1.0f});
    const std::vector<OgreBone> bones = ogre.pose(skeleton, states);
    double worst = 0;
    std::string worstBone;
    for (const OgreBone& b : bones) {
      ASSERT_TRUE(nodeOf.count(b.name)) << b.name;
      const double e = glm::length(glm::dvec3(world[size_t(nodeOf[b.name])][3]) - b.position);
      if (e > worst) worst = e, worstBone = b.name;
    }
    EXPECT_LE(worst, tol) << c.name << " " << name << " t=" << t << " worst joint " << worstBone;
    if (!c.skinned) return;
    const auto ours = skinnedVertices(m, world);
    const auto theirs = ogre.skinnedPositions(std::string(c.name) + ".mesh", states);
    ASSERT_EQ(ours.size(), theirs.size());
    double worstV = 0;
    for (size_t s = 0; s < ours.size(); ++s) {
      ASSERT_EQ(ours[s].size(), theirs[s].size());
      for (size_t v = 0; v < ours[s].size(); ++v)
        worstV = std::max(worstV, glm::length(ours[s][v] - glm::dvec3(theirs[s][v])));
    }
    EXPECT_LE(worstV, tol) << c.name << " " << name << " t=" << t << " skinned vertices";
  };
  // The keys are the OGRE output's: every channel holds exactly the keys core's reader reads from
  // the written .skeleton.xml (rotations up to sign, times up to the ulp a repeated time moves).
  const hanim::SkeletonFile ogreXml = hanim::readSkeletonXmlFile(dir.file(std::string(c.name) + ".skeleton.xml"));
  size_t channels = 0;
  for (const tinygltf::Animation& an : m.animations) {
    const hanim::Clip* clip = nullptr;
    for (const hanim::Clip& k : ogreXml.clips)
      if (k.name == an.name) clip = &k;
    ASSERT_NE(clip, nullptr) << an.name;
    for (const tinygltf::AnimationChannel& ch : an.channels) {
      const hanim::Track* tr = clip->track(m.nodes[size_t(ch.target_node)].name);
      ASSERT_NE(tr, nullptr) << an.name << " " << m.nodes[size_t(ch.target_node)].name;
      const std::vector<float> in = floatsOf(m, an.samplers[size_t(ch.sampler)].input);
      const std::vector<float> out = floatsOf(m, an.samplers[size_t(ch.sampler)].output);
      ASSERT_EQ(in.size(), tr->keys.size());
      for (size_t k = 0; k < in.size(); ++k) {
        const hanim::Key& key = tr->keys[k];
        EXPECT_TRUE(in[k] == key.time || (k > 0 && in[k] == std::nextafter(in[k - 1], 1e30f))) << an.name;
        if (ch.target_path == "rotation") {
          const glm::quat q(out[k * 4 + 3], out[k * 4], out[k * 4 + 1], out[k * 4 + 2]);
          EXPECT_TRUE(q == key.pose.rotation || q == -key.pose.rotation) << an.name << " " << tr->bone << " key " << k;
        } else {
          const glm::vec3 v(out[k * 3], out[k * 3 + 1], out[k * 3 + 2]);
          EXPECT_EQ(v, ch.target_path == "translation" ? key.pose.translation : key.pose.scale) << an.name;
        }
        ++channels;
      }
    }
  }
  if (!m.animations.empty()) {
    EXPECT_GT(channels, 0u);
  }
  compare(-1, "bind", 0);
  for (size_t a = 0; a < m.animations.size(); ++a) {
    const tinygltf::Animation& an = m.animations[a];
    ASSERT_NE(std::find(anims.begin(), anims.end(), an.name), anims.end()) << an.name;
    // Key times of the first channel (at most 4 of them, spread out) and times between keys.
    const std::vector<float> keys = floatsOf(m, an.samplers.at(0).input);
    double length = 0;
    for (const auto& s : an.samplers) length = std::max(length, double(floatsOf(m, s.input).back()));
    std::vector<double> ts;
    for (size_t k = 0; k < 4; ++k) ts.push_back(keys[k * (keys.size() - 1) / 3]);
    for (double f : {0.13, 0.5, 0.71}) ts.push_back(f * length);
    for (double t : ts) compare(int(a), an.name, t);
  }
}

const GltfCase kCases[] = {
    {"Mira", "samples/humanoids/Mira.x3d", true},
    {"Tomas", "samples/humanoids/Tomas.x3d", true},
    {"JinLOA4", "x3d/JinLOA4.x3d", false},
    {"JoeKick", "x3d/JoeKick.x3d", true},
};

INSTANTIATE_TEST_SUITE_P(X3d, GltfOutput, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

std::string doc(const std::string& scene) {
  return "<?xml version='1.0' encoding='UTF-8'?>\n<X3D profile='Immersive' version='4.0'>\n<Scene>\n" + scene +
         "\n</Scene>\n</X3D>\n";
}

// A one-joint figure with a textured, half-transparent box.
std::string texturedFigure(const std::string& image) {
  return doc(R"(<HAnimHumanoid name='fig'>
  <HAnimJoint containerField='skeleton' name='humanoid_root' center='0 1 0'>
    <HAnimSegment name='sacrum'><Shape><Appearance>
      <Material diffuseColor='0.5 0.25 1' emissiveColor='0.1 0.2 0.3' transparency='0.25'/>
      <ImageTexture url='")" +
             image + R"("'/></Appearance><Box size='0.2 0.2 0.2'/></Shape></HAnimSegment>
  </HAnimJoint>
</HAnimHumanoid>)");
}

// A real 1x1 RGB PNG (IHDR, IDAT, IEND with correct CRCs; made with Python's zlib).
const char kPng[] =
    "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x01\x00\x00\x00\x01\x08\x02\x00"
    "\x00\x00\x90\x77\x53\xde\x00\x00\x00\x0c\x49\x44\x41\x54\x78\x9c\x63\xf8\xcf\xc0\x00\x00\x03\x01\x01\x00\xc9"
    "\xfe\x92\xef\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82";

}  // namespace

TEST(GltfMaterials, ColoursAlphaAndAnEmbeddedTexture) {
  TempDir dir;
  writeText(dir.file("skin.png"), std::string(kPng, sizeof kPng - 1));
  writeText(dir.file("fig.x3d"), texturedFigure("skin.png"));
  const RunResult r = run({kTool, dir.file("fig.x3d"), "-o", dir.file("out"), "--gltf"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const tinygltf::Model m = loadGlb(dir.file("out/fig.glb"));
  ASSERT_EQ(m.materials.size(), 1u);
  const tinygltf::Material& mat = m.materials[0];
  // baseColorFactor = (diffuse, 1 - transparency) = (0.5, 0.25, 1, 0.75); specular black -> roughness 1
  const std::vector<double> base{0.5, 0.25, 1.0, 0.75};
  ASSERT_EQ(mat.pbrMetallicRoughness.baseColorFactor.size(), 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(mat.pbrMetallicRoughness.baseColorFactor[i], base[i], 1e-7);
  EXPECT_EQ(mat.pbrMetallicRoughness.metallicFactor, 0.0);
  EXPECT_EQ(mat.pbrMetallicRoughness.roughnessFactor, 1.0);
  EXPECT_NEAR(mat.emissiveFactor[0], 0.1, 1e-7);
  EXPECT_NEAR(mat.emissiveFactor[2], 0.3, 1e-7);
  EXPECT_EQ(mat.alphaMode, "BLEND");
  ASSERT_EQ(mat.pbrMetallicRoughness.baseColorTexture.index, 0);
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_EQ(m.images[0].mimeType, "image/png");
  // The embedded bytes are the file's.
  const tinygltf::BufferView& v = m.bufferViews[size_t(m.images[0].bufferView)];
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(m.buffers[0].data.data() + v.byteOffset), v.byteLength),
            std::string(kPng, sizeof kPng - 1));
  // The box's primitive has texture coordinates and uses the material.
  ASSERT_EQ(m.meshes.size(), 1u);
  EXPECT_TRUE(m.meshes[0].primitives[0].attributes.count("TEXCOORD_0"));
  EXPECT_EQ(m.meshes[0].primitives[0].material, 0);
  if (fileExists(kValidatorDir + "/package.json")) {
    const RunResult val = run({"node", kValidateJs, kValidatorDir, dir.file("out/fig.glb")});
    EXPECT_NE(val.out.find("errors 0 "), std::string::npos) << val.out;
  }
}

TEST(GltfMaterials, ImageThatIsNotPngOrJpegIsLeftOutWithAWarning) {
  TempDir dir;
  writeText(dir.file("skin.gif"), "GIF89a\x01\x00\x01\x00\x00\x00\x00;");
  writeText(dir.file("fig.x3d"), texturedFigure("skin.gif"));
  const RunResult r = run({kTool, dir.file("fig.x3d"), "-o", dir.path(), "--gltf"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("neither PNG nor JPEG"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[gltf.texture]"), std::string::npos) << r.err;
  const tinygltf::Model m = loadGlb(dir.file("fig.glb"));
  EXPECT_TRUE(m.images.empty());
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].pbrMetallicRoughness.baseColorTexture.index, -1);
}

TEST(GltfCli, ClipsOnlyGivesSkeletonAndAnimationsAndOutputsAreAllOrNothing) {
  TempDir dir;
  writeText(dir.file("fig.x3d"), texturedFigure("missing.png"));
  // An existing .glb without --force: nothing at all is written (one OutputSet for all outputs).
  writeText(dir.file("fig.glb"), "old");
  RunResult r = run({kTool, dir.file("fig.x3d"), "-o", dir.path(), "--gltf"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(readText(dir.file("fig.glb")), "old");
  EXPECT_FALSE(fileExists(dir.file("fig.skeleton.xml")));
  EXPECT_FALSE(fileExists(dir.file("fig.mesh.xml")));
  r = run({kTool, dir.file("fig.x3d"), "-o", dir.path(), "--gltf", "--clips-only", "--force"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const tinygltf::Model m = loadGlb(dir.file("fig.glb"));
  EXPECT_TRUE(m.meshes.empty());
  ASSERT_EQ(m.nodes.size(), 1u);
  EXPECT_EQ(m.nodes[0].name, "humanoid_root");
  EXPECT_FALSE(fileExists(dir.file("fig.mesh.xml")));
}
