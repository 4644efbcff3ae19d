#include "pha/bake_gltf.h"

#include "core/transform.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace hanim::pha {

namespace {

// Appends raw data to buffer 0 (4-byte aligned) and returns a new bufferView index.
int addView(tinygltf::Model& m, const void* data, size_t bytes, int target = 0) {
  auto& buf = m.buffers[0].data;
  while (buf.size() % 4) buf.push_back(0);
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = buf.size();
  v.byteLength = bytes;
  if (target) v.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buf.insert(buf.end(), p, p + bytes);
  m.bufferViews.push_back(v);
  return int(m.bufferViews.size() - 1);
}

int addAccessor(tinygltf::Model& m, int view, int componentType, int type, size_t count, std::vector<double> mn = {},
                std::vector<double> mx = {}) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = componentType;
  a.type = type;
  a.count = count;
  a.minValues = std::move(mn);
  a.maxValues = std::move(mx);
  m.accessors.push_back(a);
  return int(m.accessors.size() - 1);
}

void minMax3(const std::vector<glm::vec3>& v, std::vector<double>& mn, std::vector<double>& mx) {
  mn = {1e30, 1e30, 1e30};
  mx = {-1e30, -1e30, -1e30};
  for (const glm::vec3& p : v)
    for (int i = 0; i < 3; ++i) {
      mn[size_t(i)] = std::min(mn[size_t(i)], double(p[i]));
      mx[size_t(i)] = std::max(mx[size_t(i)], double(p[i]));
    }
}

void addPrimitive(tinygltf::Model& m, tinygltf::Mesh& gm, const Geometry& g, const std::vector<uint32_t>& indices,
                  std::vector<BoneAssignment> assignments, size_t boneCount) {
  const size_t n = g.positions.size();
  limitWeights(assignments, n, 4);
  std::vector<uint16_t> joints(n * 4, 0);
  std::vector<float> weights(n * 4, 0.0f);
  std::vector<int> used(n, 0);
  for (const BoneAssignment& a : assignments) {
    if (a.vertex >= n) continue;
    if (a.bone >= boneCount) throw std::invalid_argument("mesh bone index " + std::to_string(a.bone) + " out of range");
    const int k = used[a.vertex]++;
    if (k >= 4) continue;
    joints[a.vertex * 4 + size_t(k)] = a.bone;
    weights[a.vertex * 4 + size_t(k)] = a.weight;
  }
  for (size_t v = 0; v < n; ++v) {
    float s = weights[v * 4] + weights[v * 4 + 1] + weights[v * 4 + 2] + weights[v * 4 + 3];
    if (!(s > 0.0f)) {
      weights[v * 4] = 1.0f;  // unassigned: follows bone 0
      s = 1.0f;
    }
    for (int k = 0; k < 4; ++k) weights[v * 4 + size_t(k)] /= s;
  }
  tinygltf::Primitive p;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  std::vector<double> mn, mx;
  minMax3(g.positions, mn, mx);
  p.attributes["POSITION"] = addAccessor(m, addView(m, g.positions.data(), n * 12, TINYGLTF_TARGET_ARRAY_BUFFER),
                                         TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n, mn, mx);
  if (g.normals.size() == n)
    p.attributes["NORMAL"] = addAccessor(m, addView(m, g.normals.data(), n * 12, TINYGLTF_TARGET_ARRAY_BUFFER),
                                         TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
  p.attributes["JOINTS_0"] = addAccessor(m, addView(m, joints.data(), joints.size() * 2, TINYGLTF_TARGET_ARRAY_BUFFER),
                                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, n);
  p.attributes["WEIGHTS_0"] =
      addAccessor(m, addView(m, weights.data(), weights.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                  TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, n);
  p.indices = addAccessor(m, addView(m, indices.data(), indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                          TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());
  gm.primitives.push_back(p);
}

}  // namespace

std::string bakeGlb(const Skeleton& skeleton, const Clip& baked, const Mesh* mesh) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "hanim pha bake";
  m.buffers.resize(1);
  const size_t nb = skeleton.bones.size();
  m.nodes.resize(nb);
  for (size_t i = 0; i < nb; ++i) {
    const Bone& b = skeleton.bones[i];
    tinygltf::Node& n = m.nodes[i];
    n.name = b.name;
    n.translation = {b.bind.translation.x, b.bind.translation.y, b.bind.translation.z};
    n.rotation = {b.bind.rotation.x, b.bind.rotation.y, b.bind.rotation.z, b.bind.rotation.w};
    if (b.bind.scale != glm::vec3(1.0f)) n.scale = {b.bind.scale.x, b.bind.scale.y, b.bind.scale.z};
  }
  tinygltf::Scene scene;
  for (size_t i = 0; i < nb; ++i) {
    const int p = skeleton.bones[i].parent;
    if (p >= 0)
      m.nodes[size_t(p)].children.push_back(int(i));
    else
      scene.nodes.push_back(int(i));
  }
  // Skin: inverse bind matrices of the model-space bind pose.
  const std::vector<Transform> bindModel = skeleton.bindModel();
  std::vector<float> ibm;
  for (const Transform& t : bindModel) {
    const glm::mat4 inv = glm::inverse(toMatrix(t));
    const float* f = &inv[0][0];  // column-major, as glTF wants
    ibm.insert(ibm.end(), f, f + 16);
  }
  tinygltf::Skin skin;
  skin.name = "skeleton";
  for (size_t i = 0; i < nb; ++i) skin.joints.push_back(int(i));
  if (!scene.nodes.empty()) skin.skeleton = scene.nodes[0];
  skin.inverseBindMatrices =
      addAccessor(m, addView(m, ibm.data(), ibm.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, nb);
  m.skins.push_back(skin);
  if (mesh) {
    tinygltf::Mesh gm;
    gm.name = "body";
    for (const SubMesh& s : mesh->submeshes) {
      if (s.indices.empty()) continue;
      addPrimitive(m, gm, mesh->geometryOf(s), s.indices, s.useSharedVertices ? mesh->sharedAssignments : s.assignments,
                   nb);
    }
    if (!gm.primitives.empty()) {
      m.meshes.push_back(gm);
      tinygltf::Node n;
      n.name = "body";
      n.mesh = 0;
      n.skin = 0;
      m.nodes.push_back(n);
      scene.nodes.push_back(int(m.nodes.size() - 1));
    }
  }
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  // Animation: one sampler per animated channel.
  tinygltf::Animation anim;
  anim.name = baked.name;
  for (const Track& tr : baked.tracks) {
    const int bone = skeleton.find(tr.bone);
    if (bone < 0 || tr.keys.empty()) continue;
    std::vector<float> times, rot, pos;
    bool moves = false;
    for (const Key& k : tr.keys) {
      times.push_back(k.time);
      rot.insert(rot.end(), {k.pose.rotation.x, k.pose.rotation.y, k.pose.rotation.z, k.pose.rotation.w});
      pos.insert(pos.end(), {k.pose.translation.x, k.pose.translation.y, k.pose.translation.z});
      moves |= glm::length(k.pose.translation - skeleton.bones[size_t(bone)].bind.translation) > 1e-7f;
    }
    const int input = addAccessor(m, addView(m, times.data(), times.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                  TINYGLTF_TYPE_SCALAR, times.size(), {times.front()}, {times.back()});
    auto channel = [&](const std::vector<float>& values, int type, const char* path) {
      tinygltf::AnimationSampler s;
      s.input = input;
      s.output = addAccessor(m, addView(m, values.data(), values.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT, type,
                             times.size());
      s.interpolation = "LINEAR";
      anim.samplers.push_back(s);
      tinygltf::AnimationChannel c;
      c.sampler = int(anim.samplers.size() - 1);
      c.target_node = bone;
      c.target_path = path;
      anim.channels.push_back(c);
    };
    channel(rot, TINYGLTF_TYPE_VEC4, "rotation");
    if (moves) channel(pos, TINYGLTF_TYPE_VEC3, "translation");
  }
  if (!anim.channels.empty()) m.animations.push_back(anim);
  m.buffers[0].data.resize((m.buffers[0].data.size() + 3) / 4 * 4, 0);
  tinygltf::TinyGLTF writer;
  std::ostringstream os;
  if (!writer.WriteGltfSceneToStream(&m, os, false, true))
    throw std::runtime_error("tinygltf could not write the .glb");
  return os.str();
}

}  // namespace hanim::pha
