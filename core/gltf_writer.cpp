#include "core/gltf_writer.h"

#include "core/atomic_file.h"
#include "core/quaternion.h"
#include "core/transform.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hanim {

namespace {

/// Appends raw data to buffer 0 (4-byte aligned, as accessors of floats need) and returns the
/// new bufferView's index.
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

template <class T>
int addFloats(tinygltf::Model& m, const std::vector<T>& v, int type, int target = 0) {
  return addAccessor(m, addView(m, v.data(), v.size() * sizeof(T), target), TINYGLTF_COMPONENT_TYPE_FLOAT, type,
                     v.size());
}

void checkLength(size_t n, size_t expected, const char* what) {
  if (n != 0 && n != expected)
    throw std::invalid_argument(std::string("glTF: ") + what + " has " + std::to_string(n) + " entries for " +
                                std::to_string(expected) + " positions");
}

/// JOINTS_0 / WEIGHTS_0: at most 4 influences per vertex, weights summing to 1.
void addSkinAttributes(tinygltf::Model& m, tinygltf::Primitive& p, size_t n, std::vector<BoneAssignment> assignments,
                       size_t boneCount) {
  for (const BoneAssignment& a : assignments)
    if (a.bone >= boneCount)
      throw std::invalid_argument("glTF: mesh bone index " + std::to_string(a.bone) + " out of range (" +
                                  std::to_string(boneCount) + " bones)");
  limitWeights(assignments, n, 4);
  std::vector<uint16_t> joints(n * 4, 0);
  std::vector<float> weights(n * 4, 0.0f);
  std::vector<int> used(n, 0);
  for (const BoneAssignment& a : assignments) {
    if (a.vertex >= n)
      throw std::invalid_argument("glTF: bone assignment for vertex " + std::to_string(a.vertex) + " of " +
                                  std::to_string(n));
    const int k = used[a.vertex]++;
    if (k >= 4) continue;  // limitWeights leaves at most 4
    joints[a.vertex * 4 + size_t(k)] = a.bone;
    weights[a.vertex * 4 + size_t(k)] = a.weight;
  }
  for (size_t v = 0; v < n; ++v) {
    float* w = &weights[v * 4];
    float s = w[0] + w[1] + w[2] + w[3];
    if (!(s > 0.0f)) {
      w[0] = 1.0f;  // unassigned: follows bone 0
      continue;
    }
    for (int k = 0; k < 4; ++k) w[k] /= s;
  }
  p.attributes["JOINTS_0"] = addAccessor(m, addView(m, joints.data(), joints.size() * 2, TINYGLTF_TARGET_ARRAY_BUFFER),
                                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, n);
  p.attributes["WEIGHTS_0"] =
      addAccessor(m, addView(m, weights.data(), weights.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                  TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, n);
}

void addPrimitive(tinygltf::Model& m, tinygltf::Mesh& gm, const Geometry& g, const SubMesh& s,
                  const std::vector<BoneAssignment>& assignments, size_t boneCount, int material) {
  const size_t n = g.positions.size();
  checkLength(g.normals.size(), n, "normals");
  checkLength(g.colours.size(), n, "colours");
  for (const auto& uv : g.uvs) checkLength(uv.size(), n, "texture coordinates");
  for (uint32_t i : s.indices)
    if (i >= n) throw std::invalid_argument("glTF: triangle index " + std::to_string(i) + " of " + std::to_string(n));
  if (s.indices.size() % 3) throw std::invalid_argument("glTF: triangle list length not a multiple of 3");
  tinygltf::Primitive p;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  std::vector<double> mn{1e30, 1e30, 1e30}, mx{-1e30, -1e30, -1e30};
  for (const glm::vec3& v : g.positions)
    for (int i = 0; i < 3; ++i) {
      mn[size_t(i)] = std::min(mn[size_t(i)], double(v[i]));
      mx[size_t(i)] = std::max(mx[size_t(i)], double(v[i]));
    }
  p.attributes["POSITION"] = addAccessor(m, addView(m, g.positions.data(), n * 12, TINYGLTF_TARGET_ARRAY_BUFFER),
                                         TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n, mn, mx);
  if (!g.normals.empty())
    p.attributes["NORMAL"] = addFloats(m, g.normals, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
  for (size_t k = 0; k < g.uvs.size(); ++k)
    if (!g.uvs[k].empty())
      p.attributes["TEXCOORD_" + std::to_string(k)] =
          addFloats(m, g.uvs[k], TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER);
  if (!g.colours.empty())
    p.attributes["COLOR_0"] = addFloats(m, g.colours, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
  addSkinAttributes(m, p, n, assignments, boneCount);
  p.indices = addAccessor(m, addView(m, s.indices.data(), s.indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                          TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, s.indices.size());
  p.material = material;
  gm.primitives.push_back(p);
}

/// glTF material (and texture) for `mat`; returns its index.
int addMaterial(tinygltf::Model& m, const Material& mat, const std::map<std::string, GltfImage>& images,
                std::map<std::string, int>& imageIndex) {
  tinygltf::Material g;
  g.name = mat.name;
  g.pbrMetallicRoughness.baseColorFactor = {mat.diffuse.r, mat.diffuse.g, mat.diffuse.b, mat.alpha};
  g.pbrMetallicRoughness.metallicFactor = 0.0;
  g.pbrMetallicRoughness.roughnessFactor =
      mat.specular == glm::vec3(0.0f) ? 1.0 : std::sqrt(2.0 / (std::max(0.0, double(mat.shininess)) + 2.0));
  g.emissiveFactor = {mat.emissive.r, mat.emissive.g, mat.emissive.b};
  if (mat.alpha < 1.0f) g.alphaMode = "BLEND";
  auto img = images.find(mat.texture);
  if (!mat.texture.empty() && img != images.end()) {
    auto known = imageIndex.find(mat.texture);
    int texture;
    if (known != imageIndex.end()) {
      texture = known->second;
    } else {
      tinygltf::Image im;
      im.name = mat.texture;
      im.mimeType = img->second.mimeType;
      im.bufferView = addView(m, img->second.bytes.data(), img->second.bytes.size());
      m.images.push_back(im);
      if (m.samplers.empty()) {
        tinygltf::Sampler s;  // OGRE's defaults: wrap, linear filtering
        s.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
        s.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
        m.samplers.push_back(s);
      }
      tinygltf::Texture t;
      t.source = int(m.images.size() - 1);
      t.sampler = 0;
      m.textures.push_back(t);
      texture = int(m.textures.size() - 1);
      imageIndex[mat.texture] = texture;
    }
    g.pbrMetallicRoughness.baseColorTexture.index = texture;
  }
  m.materials.push_back(g);
  return int(m.materials.size() - 1);
}

/// Strictly increasing times (glTF requires it): a time not after its predecessor moves one ulp on.
std::vector<float> increasingTimes(const Track& tr) {
  std::vector<float> times;
  times.reserve(tr.keys.size());
  for (const Key& k : tr.keys) {
    float t = k.time;
    if (!times.empty() && !(t > times.back())) t = std::nextafter(times.back(), 1e30f);
    times.push_back(t);
  }
  return times;
}

void addAnimation(tinygltf::Model& m, const Clip& clip, const Skeleton& skeleton) {
  tinygltf::Animation anim;
  anim.name = clip.name;
  for (const Track& tr : clip.tracks) {
    const int bone = skeleton.find(tr.bone);
    if (bone < 0 || tr.keys.empty()) continue;
    const Transform& bind = skeleton.bones[size_t(bone)].bind;
    const std::vector<float> times = increasingTimes(tr);
    std::vector<glm::quat> q;
    std::vector<glm::vec3> pos, scl;
    bool moves = false, scales = false;
    for (const Key& k : tr.keys) {
      q.push_back(k.pose.rotation);
      pos.push_back(k.pose.translation);
      scl.push_back(k.pose.scale);
      moves |= k.pose.translation != bind.translation;
      scales |= k.pose.scale != bind.scale;
    }
    makeHemisphereContinuous(q);
    std::vector<float> rot;
    for (const glm::quat& r : q) rot.insert(rot.end(), {r.x, r.y, r.z, r.w});
    const int input = addAccessor(m, addView(m, times.data(), times.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                  TINYGLTF_TYPE_SCALAR, times.size(), {times.front()}, {times.back()});
    auto channel = [&](int output, const char* path) {
      tinygltf::AnimationSampler s;
      s.input = input;
      s.output = output;
      s.interpolation = "LINEAR";
      anim.samplers.push_back(s);
      tinygltf::AnimationChannel c;
      c.sampler = int(anim.samplers.size() - 1);
      c.target_node = bone;
      c.target_path = path;
      anim.channels.push_back(c);
    };
    channel(addAccessor(m, addView(m, rot.data(), rot.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4,
                        times.size()),
            "rotation");
    if (moves) channel(addFloats(m, pos, TINYGLTF_TYPE_VEC3), "translation");
    if (scales) channel(addFloats(m, scl, TINYGLTF_TYPE_VEC3), "scale");
  }
  if (!anim.channels.empty()) m.animations.push_back(anim);
}

}  // namespace

std::string gltfImageMimeType(const std::string& b) {
  if (b.size() >= 8 && b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return "image/png";
  if (b.size() >= 3 && static_cast<unsigned char>(b[0]) == 0xFF && static_cast<unsigned char>(b[1]) == 0xD8 &&
      static_cast<unsigned char>(b[2]) == 0xFF)
    return "image/jpeg";
  return "";
}

std::map<std::string, GltfImage> loadGltfImages(const std::map<std::string, std::string>& textureFiles,
                                                Diagnostics& diags) {
  std::map<std::string, GltfImage> images;
  for (const auto& [name, path] : textureFiles) {
    std::string bytes;
    try {
      bytes = readFile(path);
    } catch (const std::exception& e) {
      diags.warning(path, 0, 0, std::string("cannot read the texture for the glTF output: ") + e.what(),
                    "gltf.texture");
      continue;
    }
    const std::string mime = gltfImageMimeType(bytes);
    if (mime.empty()) {
      diags.warning(path, 0, 0,
                    "texture is neither PNG nor JPEG (the image types glTF 2.0 allows); the glTF material has no "
                    "texture",
                    "gltf.texture");
      continue;
    }
    images[name] = GltfImage{std::move(bytes), mime};
  }
  return images;
}

std::string writeGlb(const GltfModel& model) {
  if (!model.skeleton || model.skeleton->bones.empty())
    throw std::invalid_argument("glTF: a skeleton with at least one bone is needed");
  const Skeleton& skeleton = *model.skeleton;
  if (std::string problem = skeleton.validate(); !problem.empty())
    throw std::invalid_argument("glTF: invalid skeleton: " + problem);
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = model.generator;
  m.buffers.resize(1);
  const size_t nb = skeleton.bones.size();
  m.nodes.resize(nb);
  tinygltf::Scene scene;
  for (size_t i = 0; i < nb; ++i) {
    const Bone& b = skeleton.bones[i];
    tinygltf::Node& n = m.nodes[i];
    n.name = b.name;
    n.translation = {b.bind.translation.x, b.bind.translation.y, b.bind.translation.z};
    n.rotation = {b.bind.rotation.x, b.bind.rotation.y, b.bind.rotation.z, b.bind.rotation.w};
    if (b.bind.scale != glm::vec3(1.0f)) n.scale = {b.bind.scale.x, b.bind.scale.y, b.bind.scale.z};
  }
  for (size_t i = 0; i < nb; ++i) {
    const int p = skeleton.bones[i].parent;
    if (p >= 0)
      m.nodes[size_t(p)].children.push_back(int(i));
    else
      scene.nodes.push_back(int(i));
  }
  // Skin: inverse bind matrices of the model-space bind pose (column-major, as glTF stores them).
  std::vector<float> ibm;
  ibm.reserve(nb * 16);
  for (const Transform& t : skeleton.bindModel()) {
    const glm::mat4 inv = glm::inverse(toMatrix(t));
    const float* f = &inv[0][0];
    ibm.insert(ibm.end(), f, f + 16);
  }
  tinygltf::Skin skin;
  skin.name = "skeleton";
  for (size_t i = 0; i < nb; ++i) skin.joints.push_back(int(i));
  if (scene.nodes.size() == 1) skin.skeleton = scene.nodes[0];  // the common root, when there is one
  skin.inverseBindMatrices =
      addAccessor(m, addView(m, ibm.data(), ibm.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, nb);
  m.skins.push_back(skin);

  if (model.mesh) {
    const Mesh& mesh = *model.mesh;
    tinygltf::Mesh gm;
    gm.name = "body";
    std::map<std::string, int> materialIndex, imageIndex;
    for (const SubMesh& s : mesh.submeshes) {
      if (s.indices.empty()) continue;
      int material = -1;
      if (model.materials) {
        auto known = materialIndex.find(s.material);
        if (known != materialIndex.end()) {
          material = known->second;
        } else {
          for (const Material& mat : *model.materials)
            if (mat.name == s.material) {
              material = addMaterial(m, mat, model.images, imageIndex);
              break;
            }
          materialIndex[s.material] = material;
        }
      }
      addPrimitive(m, gm, mesh.geometryOf(s), s, s.useSharedVertices ? mesh.sharedAssignments : s.assignments, nb,
                   material);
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
  if (model.clips)
    for (const Clip& c : *model.clips) addAnimation(m, c, skeleton);
  m.buffers[0].data.resize((m.buffers[0].data.size() + 3) / 4 * 4, 0);
  tinygltf::TinyGLTF writer;
  std::ostringstream os;
  if (!writer.WriteGltfSceneToStream(&m, os, false, true))
    throw std::runtime_error("tinygltf could not write the .glb");
  return os.str();
}

}  // namespace hanim
