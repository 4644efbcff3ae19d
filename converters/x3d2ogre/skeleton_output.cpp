#include "converters/x3d2ogre/skeleton_output.h"

#include "core/quaternion.h"
#include "core/xml_document.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <set>
#include <unordered_map>

namespace hanim::x3d {

namespace {

/// "Not plainly the expected shape": the caller falls back to the reader.
struct Unsure {};

// The reader's number rules (core/ogre_xml_reader.cpp): strtod, trailing blanks allowed, finite,
// within float range.
double number(const xmlNode* n, const char* name) {
  const auto v = attribute(n, name);
  if (!v) throw Unsure{};
  const char* b = v->c_str();
  char* e = nullptr;
  errno = 0;
  const double d = std::strtod(b, &e);
  while (e && (*e == ' ' || *e == '\t' || *e == '\n' || *e == '\r')) ++e;
  if (e == b || *e != '\0' || !std::isfinite(d) || std::fabs(d) > 3.4028234e38) throw Unsure{};
  return d;
}
float real(const xmlNode* n, const char* name) { return float(number(n, name)); }
glm::dvec3 xyzD(const xmlNode* n) { return {number(n, "x"), number(n, "y"), number(n, "z")}; }

std::string text(const xmlNode* n, const char* name) {
  auto v = attribute(n, name);
  if (!v) throw Unsure{};
  return *v;
}

/// OGRE's orientation of an angle and a raw (unnormalised) axis, as the reader computes it.
glm::dquat rotationOf(double angle, const glm::dvec3& a) {
  const double len = glm::length(a);
  if (len < 1e-12 && std::fabs(angle) < 1e-12) return glm::dquat(1, 0, 0, 0);
  if (len < 1e-12) throw Unsure{};
  const double h = 0.5 * angle;
  return glm::normalize(glm::dquat(std::cos(h), a.x * std::sin(h), a.y * std::sin(h), a.z * std::sin(h)));
}

std::vector<const xmlNode*> elements(const xmlNode* n, const char* name) {
  std::vector<const xmlNode*> r;
  for (const xmlNode* c = n->children; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE && !isPlaceholder(c) &&
        std::strcmp(reinterpret_cast<const char*>(c->name), name) == 0)
      r.push_back(c);
  return r;
}

size_t countPlaceholders(const xmlNode* n) {
  size_t k = 0;
  for (const xmlNode* c = n; c; c = c->next) {
    if (c->type != XML_ELEMENT_NODE) continue;
    if (isPlaceholder(c)) ++k;
    k += countPlaceholders(c->children);
  }
  return k;
}

uint64_t boneId(const xmlNode* b) {
  const std::string s = text(b, "id");
  if (s.empty() || s.size() > 18 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
      (s.size() > 1 && s[0] == '0'))
    throw Unsure{};
  return std::stoull(s);
}

/// -0 is written "0" (formatDoubleTo) and reads back as +0.
double unsignedZero(double v) { return v == 0.0 ? 0.0 : v; }
glm::dvec3 unsignedZero(const glm::dvec3& v) { return {unsignedZero(v.x), unsignedZero(v.y), unsignedZero(v.z)}; }

SkeletonFile read(const xmlDoc* result, const BulkData& bulk, const std::string& name) {
  const xmlNode* root = xmlDocGetRootElement(result);
  if (!root || nodeName(root) != "skeleton" || root->ns) throw Unsure{};
  SkeletonFile out;
  if (auto bm = attribute(root, "blendmode")) out.cumulative = *bm == "cumulative";
  const xmlNode* bonesEl = child(root, "bones");
  const xmlNode* hier = child(root, "bonehierarchy");
  if (!bonesEl || !hier) throw Unsure{};
  const auto boneEls = elements(bonesEl, "bone");
  Skeleton& sk = out.skeleton;
  sk.bones.resize(boneEls.size());
  std::vector<bool> seen(boneEls.size(), false);
  std::unordered_map<std::string, int> index;
  for (const xmlNode* b : boneEls) {
    const uint64_t id = boneId(b);
    if (id >= boneEls.size() || seen[id]) throw Unsure{};
    seen[id] = true;
    Bone& bone = sk.bones[id];
    bone.name = text(b, "name");
    if (bone.name.empty() || !index.emplace(bone.name, int(id)).second) throw Unsure{};
    if (const xmlNode* p = child(b, "position")) bone.bind.translation = {real(p, "x"), real(p, "y"), real(p, "z")};
    if (const xmlNode* r = child(b, "rotation")) {
      const xmlNode* axis = child(r, "axis");
      if (!axis) throw Unsure{};
      bone.bind.rotation = glm::quat(rotationOf(number(r, "angle"), xyzD(axis)));
    }
    if (const xmlNode* s = child(b, "scale")) {
      if (attribute(s, "factor"))
        bone.bind.scale = glm::vec3(real(s, "factor"));
      else
        bone.bind.scale = {real(s, "x"), real(s, "y"), real(s, "z")};
    }
  }
  for (const xmlNode* bp : elements(hier, "boneparent")) {
    auto ci = index.find(text(bp, "bone")), pi = index.find(text(bp, "parent"));
    if (ci == index.end() || pi == index.end() || sk.bones[size_t(ci->second)].parent >= 0) throw Unsure{};
    sk.bones[size_t(ci->second)].parent = pi->second;
  }
  if (!sk.validate().empty()) throw Unsure{};

  size_t used = 0;  // placeholders consumed
  if (const xmlNode* anims = child(root, "animations")) {
    std::set<std::string> names;
    for (const xmlNode* a : elements(anims, "animation")) {
      Clip clip;
      clip.name = text(a, "name");
      clip.length = real(a, "length");
      if (!(clip.length > 0.0f) || !names.insert(clip.name).second || child(a, "baseinfo")) throw Unsure{};
      std::set<int> tracked;
      if (const xmlNode* tracks = child(a, "tracks")) {
        for (const xmlNode* t : elements(tracks, "track")) {
          Track tr;
          tr.bone = text(t, "bone");
          auto bi = index.find(tr.bone);
          if (bi == index.end() || !tracked.insert(bi->second).second) throw Unsure{};
          const Bone& bone = sk.bones[size_t(bi->second)];
          const xmlNode* kfs = child(t, "keyframes");
          if (!kfs) throw Unsure{};  // legal, but not what the converter's stylesheets write
          const xmlNode* mark = nullptr;
          for (const xmlNode* c = kfs->children; c; c = c->next) {
            if (c->type == XML_TEXT_NODE || c->type == XML_COMMENT_NODE) continue;
            if (mark || !isPlaceholder(c)) throw Unsure{};
            mark = c;
          }
          if (!mark) throw Unsure{};
          const BulkPlaceholder p = readPlaceholder(mark, bulk, name);
          if (p.kind != BulkPlaceholder::Keyframes) throw Unsure{};
          ++used;
          // The splice writes track p.b of clip p.a as deltas from the C++ skeleton's bind pose of
          // that track's bone; the reader adds them to the bind pose of *this* bone, read above.
          const Track& src = (*bulk.clips)[p.a].tracks[p.b];
          const DeltaBase base(bulk.skeleton->bones[size_t(bulk.skeleton->find(src.bone))].bind);
          const std::vector<KeyDelta>* deltas = bulk.keyDeltas ? &(*bulk.keyDeltas)[p.a][p.b] : nullptr;
          if (deltas && deltas->size() != src.keys.size()) deltas = nullptr;
          const glm::dvec3 bt(bone.bind.translation), bs(bone.bind.scale);
          const glm::dquat br(bone.bind.rotation);
          tr.keys.reserve(src.keys.size());
          for (size_t i = 0; i < src.keys.size(); ++i) {
            const Key& k = src.keys[i];
            const KeyDelta d = deltas ? (*deltas)[i] : keyDelta(k, base);
            const glm::dvec3 dt = unsignedZero(d.translate), ds = unsignedZero(d.scale);
            for (int i = 0; i < 3; ++i)
              if (std::fabs(dt[i]) > 3.4028234e38 || std::fabs(ds[i]) > 3.4028234e38) throw Unsure{};
            Key key;
            key.time = k.time == 0.0f ? 0.0f : k.time;  // %.9g round-trips a float; -0 is written "0"
            key.pose.translation = glm::vec3(bt + dt);
            key.pose.rotation =
                glm::quat(glm::normalize(br * rotationOf(unsignedZero(d.rotate.angle), unsignedZero(d.rotate.axis))));
            key.pose.scale = glm::vec3(bs * ds);
            tr.keys.push_back(key);
          }
          std::stable_sort(tr.keys.begin(), tr.keys.end(), [](const Key& x, const Key& y) { return x.time < y.time; });
          std::vector<glm::quat> q(tr.keys.size());
          for (size_t i = 0; i < q.size(); ++i) q[i] = tr.keys[i].pose.rotation;
          makeHemisphereContinuous(q);  // R7.8, as the reader does on load
          for (size_t i = 0; i < q.size(); ++i) tr.keys[i].pose.rotation = q[i];
          clip.tracks.push_back(std::move(tr));
        }
      }
      out.clips.push_back(std::move(clip));
    }
  }
  if (used != countPlaceholders(root)) throw Unsure{};  // a placeholder the reader would see elsewhere
  return out;
}

}  // namespace

std::optional<SkeletonFile> readSkeletonOutput(const xmlDoc* result, const BulkData& bulk, const std::string& name) {
  if (!bulk.skeleton || !bulk.clips) return std::nullopt;
  try {
    return read(result, bulk, name);
  } catch (const Unsure&) {
    return std::nullopt;
  }
}

}  // namespace hanim::x3d
