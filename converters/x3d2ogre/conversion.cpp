// The X3D -> OGRE conversion job: bones, bind pose, clips (C++), then the stylesheets.
#include "converters/x3d2ogre/conversion.h"

#include "converters/x3d/animation.h"
#include "converters/x3d/humanoid.h"
#include "converters/x3d2ogre/humanoid_mesh.h"
#include "converters/x3d2ogre/mesh_output.h"
#include "converters/x3d2ogre/skeleton_output.h"
#include "converters/x3d2ogre/xslt_bulk.h"
#include "converters/x3d2ogre/stylesheet.h"
#include "core/hanim_tables.h"
#include "core/quaternion.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>

#ifndef HANIM_DEFAULT_XSLT_DIR
#define HANIM_DEFAULT_XSLT_DIR "xslt"
#endif

namespace hanim::x3d {

std::string defaultXsltDir() {
  if (const char* e = std::getenv("HANIM_XSLT_DIR"); e && *e) return e;
  return HANIM_DEFAULT_XSLT_DIR;
}

namespace {

// ---- transforms -------------------------------------------------------------------------------

/// A rotation field as a unit quaternion (zero axis with zero angle = identity).
glm::dquat fieldQuat(const glm::dvec4& r, const Place& where) {
  const glm::dvec3 axis(r);
  if (glm::length(axis) < 1e-12) {
    if (std::abs(r.w) < 1e-12) return glm::dquat(1, 0, 0, 0);
    throw InputError(where.file, where.line, where.column, "rotation with a zero axis and a non-zero angle",
                     "x3d.rotation");
  }
  return quatFromAxisAngle(axis, r.w);
}

/// TRS in double (the model stores float; composition is done in double, then rounded once).
struct Trs {
  glm::dvec3 t{0.0};
  glm::dquat r{1, 0, 0, 0};
  glm::dvec3 s{1.0};
};

Trs compose(const Trs& p, const Trs& l) { return {p.r * (p.s * l.t) + p.t, p.r * l.r, p.s * l.s}; }

glm::dmat4 matrixOf(const Trs& x) {
  return glm::translate(glm::dmat4(1.0), x.t) * glm::mat4_cast(x.r) * glm::scale(glm::dmat4(1.0), x.s);
}

Transform toFloat(const Trs& x) {
  Transform t;
  t.translation = glm::vec3(x.t);
  t.rotation = glm::normalize(glm::quat(x.r));
  t.scale = glm::vec3(x.s);
  return t;
}

/// The humanoid's own transform as TRS: T(t) C R S C^-1 = translation t + c - R(S c) (scaleOrientation
/// cannot be expressed and is warned about by the caller).
Trs humanoidTrs(const TransformFields& f, const Place& where) {
  Trs h;
  h.r = fieldQuat(f.rotation, where);
  h.s = f.scale;
  h.t = f.translation + f.center - h.r * (f.scale * f.center);
  return h;
}

/// Bone local transform of a joint with these field values (hanim.md §4.5): the bone frame is the
/// joint frame moved to its pivot, so local = T(translation + center - parentCenter) R S.
Trs jointLocal(const glm::dvec3& translation, const glm::dquat& rotation, const glm::dvec3& scale,
               const glm::dvec3& center, const glm::dvec3& parentCenter) {
  return {translation + center - parentCenter, rotation, scale};
}

// ---- names ------------------------------------------------------------------------------------

std::vector<std::string> boneNames(const Humanoid& h, bool keepNames, Diagnostics& d) {
  std::vector<std::string> out;
  std::set<std::string> used;
  for (size_t i = 0; i < h.joints.size(); ++i) {
    const HumanoidJoint& j = h.joints[i];
    const Place& p = j.node->place;
    std::string name = j.name;
    if (name.empty()) {
      name = !j.node->def.empty() ? j.node->def : "joint_" + std::to_string(i);
      d.warning(p.file, p.line, p.column, "joint without a name; its bone is named '" + name + "'", "name.empty").node =
          j.node->def;
    } else if (!keepNames) {
      if (auto a = jointAlias(name)) {
        d.note(p.file, p.line, p.column,
               "joint '" + name + "' is an H-Anim 1.x/alias name; its bone is named '" + a->standard + "'",
               "name.alias")
            .suggestion = a->standard;
        name = a->standard;
      }
    }
    if (used.count(name)) {
      std::string base = name;
      int k = 2;
      while (used.count(base + "_" + std::to_string(k))) ++k;
      name = base + "_" + std::to_string(k);
      d.warning(p.file, p.line, p.column, "a second joint is named '" + base + "'; its bone is named '" + name + "'",
                "name.duplicate")
          .node = j.node->def;
    }
    used.insert(name);
    out.push_back(name);
  }
  return out;
}

// ---- channels sampled at merged key times -------------------------------------------------------

/// Value of a channel at time t; `occurrence` picks among keys sharing exactly that time (steps).
template <class T, class Lerp>
T sampleAt(const std::vector<double>& times, const std::vector<T>& values, double t, size_t occurrence, Lerp lerp) {
  auto lo = std::lower_bound(times.begin(), times.end(), t);
  auto hi = std::upper_bound(times.begin(), times.end(), t);
  if (lo != hi) return values[size_t(lo - times.begin()) + std::min(occurrence, size_t(hi - lo) - 1)];
  if (hi == times.begin()) return values.front();
  if (hi == times.end()) return values.back();
  const size_t i = size_t(hi - times.begin());
  return lerp(values[i - 1], values[i], (t - times[i - 1]) / (times[i] - times[i - 1]));
}

glm::dquat rotAt(const std::vector<double>& ts, const std::vector<glm::dquat>& vs, double t, size_t occ) {
  return sampleAt(ts, vs, t, occ, [](const glm::dquat& a, const glm::dquat& b, double u) { return slerp(a, b, u); });
}
glm::dvec3 vecAt(const std::vector<double>& ts, const std::vector<glm::dvec3>& vs, double t, size_t occ) {
  return sampleAt(ts, vs, t, occ, [](const glm::dvec3& a, const glm::dvec3& b, double u) { return a + (b - a) * u; });
}

/// Merged key times: every time of every channel; a time appears as often as the channel that
/// repeats it most (a step), so steps survive the merge.
std::vector<double> mergeTimes(const std::vector<const std::vector<double>*>& channels) {
  std::map<double, size_t> count;
  for (const auto* c : channels) {
    std::map<double, size_t> mine;
    for (double t : *c) ++mine[t];
    for (auto& [t, n] : mine) count[t] = std::max(count[t], n);
  }
  std::vector<double> out;
  for (auto& [t, n] : count) out.insert(out.end(), n, t);
  return out;
}

struct BuiltSkeleton {
  Skeleton skeleton;
  std::vector<Trs> bindLocal;            // per bone
  std::vector<Trs> restLocal;            // per bone: the file's default pose
  std::vector<Trs> bindModel;            // per bone
  Trs humanoid;                          // rest humanoid transform
  std::vector<glm::dvec3> parentCenter;  // per bone
  std::vector<glm::dquat> restRotation;  // per joint, as quaternions
  bool skinBind = false;                 // bind = the skin's binding pose (BASIC), not the default pose
};

bool finite(const Transform& t) {
  const float v[] = {t.translation.x, t.translation.y, t.translation.z, t.rotation.x, t.rotation.y,
                     t.rotation.z,    t.rotation.w,    t.scale.x,       t.scale.y,    t.scale.z};
  for (float x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

/// Numbers that fit 32-bit floats one by one can still overflow once composed (a humanoid scale
/// of 1e30 times a centre of 1e10): refuse them at the humanoid, before the stylesheets, instead
/// of letting the stylesheet's output fail the reader (hostile-input table, issue 9).
void requireFinite(const Skeleton& sk, const std::vector<Clip>& clips, const Place& hp) {
  for (const Bone& b : sk.bones)
    if (!finite(b.bind))
      throw InputError(hp.file, hp.line, hp.column,
                       "the bind pose of bone '" + b.name + "' overflows 32-bit floats (numbers too large)", "x3d.number");
  for (const Clip& c : clips)
    for (const Track& t : c.tracks)
      for (const Key& k : t.keys)
        if (!finite(k.pose) || !std::isfinite(k.time))
          throw InputError(hp.file, hp.line, hp.column,
                           "clip '" + c.name + "', bone '" + t.bone + "' overflows 32-bit floats (numbers too large)",
                           "x3d.number");
}

bool hasSkin(const Humanoid& h) {
  if (!h.skinCoord) return false;
  for (const HumanoidJoint& j : h.joints)
    if (!j.skinCoordIndex.empty()) return true;
  return false;
}

/// Inverse of a TRS. Exact for uniform scale; with non-uniform scale the true inverse S^-1 R^-1 is
/// not a TRS, and this is the closest one (R^-1, 1/S) — callers warn.
Trs inverse(const Trs& x) {
  Trs r;
  r.r = glm::inverse(x.r);
  r.s = 1.0 / x.s;
  r.t = -(r.r * (r.s * x.t));
  return r;
}

bool isIdentity(const Trs& x) {
  return glm::length(x.t) < 1e-12 && angleBetween(x.r, glm::dquat(1, 0, 0, 0)) < 1e-12 &&
         glm::length(x.s - glm::dvec3(1.0)) < 1e-12;
}

/// Per joint (index into h.joints), the binding transform B = T(position) R(rotation) S(scale) of
/// its entry in the humanoid's `joints` field (H-Anim 2.0 §4.4, hanim.md). As X_ITE does, an entry
/// beyond the end of a binding field takes the field's last value (so one value applies to all);
/// an empty field contributes identity. All identity for BASIC (the fields are unused then, with a
/// warning when they are not identity) and for humanoids without a skin (nothing is bound).
std::vector<Trs> bindingTransforms(const Humanoid& h, bool skinned, Diagnostics& d) {
  std::vector<Trs> out(h.joints.size());
  const Place& hp = h.node->place;
  const bool present =
      !h.jointBindingPositions.empty() || !h.jointBindingRotations.empty() || !h.jointBindingScales.empty();
  auto entry = [&](size_t k) {
    Trs b;
    if (!h.jointBindingPositions.empty())
      b.t = h.jointBindingPositions[std::min(k, h.jointBindingPositions.size() - 1)];
    if (!h.jointBindingRotations.empty())
      b.r = fieldQuat(h.jointBindingRotations[std::min(k, h.jointBindingRotations.size() - 1)], hp);
    if (!h.jointBindingScales.empty()) b.s = h.jointBindingScales[std::min(k, h.jointBindingScales.size() - 1)];
    return b;
  };
  if (h.skeletalConfiguration == "BASIC") {
    if (skinned && present)
      for (size_t k = 0; k < h.jointsList.size(); ++k)
        if (!isIdentity(entry(k))) {
          d.warning(hp.file, hp.line, hp.column,
                    "jointBinding* values are not identity but skeletalConfiguration is BASIC, for which they are "
                    "unused (hanim.md §4.4); the skin is bound with identity joint transforms",
                    "hanim.binding");
          break;
        }
    return out;
  }
  if (!skinned) {
    if (present)
      d.note(hp.file, hp.line, hp.column,
             "skeletalConfiguration '" + h.skeletalConfiguration +
                 "': the jointBinding* fields only bind a skin, and this humanoid has none; unused",
             "hanim.binding");
    return out;
  }
  if (!present)
    d.warning(hp.file, hp.line, hp.column,
              "skeletalConfiguration '" + h.skeletalConfiguration +
                  "' without jointBinding* fields; the skin is bound with identity joint transforms (as BASIC)",
              "hanim.binding");
  for (size_t i = 0; i < h.joints.size(); ++i) {
    const HumanoidJoint& j = h.joints[i];
    const auto at = std::find(h.jointsList.begin(), h.jointsList.end(), j.node);
    if (at == h.jointsList.end()) {
      if (present && !j.skinCoordIndex.empty())
        d.warning(j.node->place.file, j.node->place.line, j.node->place.column,
                  "joint '" + j.name +
                      "' weights skin vertices but is not in the humanoid's joints field, so it has no jointBinding* "
                      "entry; bound with the identity",
                  "hanim.binding")
            .node = j.node->def;
      continue;
    }
    out[i] = entry(size_t(at - h.jointsList.begin()));
    if (out[i].s != glm::dvec3(out[i].s.x))
      d.warning(j.node->place.file, j.node->place.line, j.node->place.column,
                "joint '" + j.name +
                    "': non-uniform jointBindingScales cannot be inverted into an OGRE bind pose exactly; the bind "
                    "pose uses 1/scale per axis",
                "ogre.scale")
          .node = j.node->def;
  }
  return out;
}

BuiltSkeleton buildSkeleton(const Humanoid& h, const std::vector<std::string>& names, Diagnostics& d) {
  BuiltSkeleton b;
  const Place& hp = h.node->place;
  b.humanoid = humanoidTrs(h.transform, hp);
  if (h.transform.scaleOrientation.w != 0.0 && h.transform.scale != glm::dvec3(h.transform.scale.x))
    d.warning(hp.file, hp.line, hp.column,
              "humanoid scaleOrientation with non-uniform scale cannot be expressed in OGRE; ignored", "ogre.scale");
  // Skinned humanoids: the skin is given in the binding pose. For skeletalConfiguration BASIC the
  // joint transforms are identity there (hanim.md §4.4); otherwise jointBinding* give, per entry
  // of `joints`, B = T(position) R(rotation) S(scale), which X3D browsers (X_ITE) apply to a skin
  // vertex before the joint's transform: v' = sum w_j (H^-1 G_j) B_j v. OGRE skins relative to its
  // bind pose, so the bind pose is that binding pose — bone model = H B_j^-1 T(c_j), which is
  // H T(c_j) for BASIC — and every clip carries the file's default pose (docs/x3d2ogre.md).
  b.skinBind = hasSkin(h);
  const std::vector<Trs> binding = bindingTransforms(h, b.skinBind, d);
  // Identity bindings take the direct formula (T(c - parentCenter)), which keeps BASIC output
  // bytes exactly as they were; the general one goes through model space and rounds differently.
  const bool bound = std::any_of(binding.begin(), binding.end(), [](const Trs& x) { return !isIdentity(x); });
  for (size_t i = 0; i < h.joints.size(); ++i) {
    const HumanoidJoint& j = h.joints[i];
    const Place& p = j.node->place;
    const glm::dvec3 pc = j.parent >= 0 ? h.joints[size_t(j.parent)].pose.center : glm::dvec3(0.0);
    const glm::dquat rr = fieldQuat(j.pose.rotation, p);
    if (j.pose.scaleOrientation.w != 0.0 && j.pose.scale != glm::dvec3(j.pose.scale.x))
      d.warning(p.file, p.line, p.column,
                "joint '" + j.name + "': scaleOrientation with non-uniform scale cannot be expressed in OGRE; ignored",
                "ogre.scale");
    Trs rest = jointLocal(j.pose.translation, rr, j.pose.scale, j.pose.center, pc);
    if (j.parent < 0) rest = compose(b.humanoid, rest);
    Trs bind = rest, model;
    if (b.skinBind && !bound) {
      bind = jointLocal(glm::dvec3(0.0), glm::dquat(1, 0, 0, 0), glm::dvec3(1.0), j.pose.center, pc);
      if (j.parent < 0) bind = compose(b.humanoid, bind);
      model = j.parent >= 0 ? compose(b.bindModel[size_t(j.parent)], bind) : bind;
    } else if (b.skinBind) {
      // Model space first (H B^-1 T(c)), then relative to the parent bone's bind model.
      const Trs pivot{j.pose.center, glm::dquat(1, 0, 0, 0), glm::dvec3(1.0)};
      model = compose(b.humanoid, compose(inverse(binding[i]), pivot));
      bind = j.parent >= 0 ? compose(inverse(b.bindModel[size_t(j.parent)]), model) : model;
    } else {
      model = j.parent >= 0 ? compose(b.bindModel[size_t(j.parent)], bind) : bind;
    }
    b.parentCenter.push_back(pc);
    b.restRotation.push_back(rr);
    b.restLocal.push_back(rest);
    b.bindLocal.push_back(bind);
    b.bindModel.push_back(model);
    Bone bone;
    bone.name = names[i];
    bone.parent = j.parent;
    bone.bind = toFloat(bind);
    b.skeleton.bones.push_back(bone);
  }
  return b;
}

bool differs(const Trs& a, const Trs& b) {
  return glm::length(a.t - b.t) > 1e-9 || angleBetween(a.r, b.r) > 1e-9 || glm::length(a.s - b.s) > 1e-9;
}

/// One X3D clip -> an OGRE clip of absolute local poses.
Clip buildClip(const X3dClip& xc, const Humanoid& h, const BuiltSkeleton& b, const ConvertOptions& opt) {
  Clip clip;
  clip.name = xc.name;
  clip.length = float(xc.length);
  const FieldTrack* humanoidTrack = nullptr;
  std::map<int, const FieldTrack*> byJoint;
  for (const FieldTrack& t : xc.tracks) {
    if (t.joint < 0)
      humanoidTrack = &t;
    else
      byJoint[t.joint] = &t;
  }
  static const std::vector<double> none;
  for (size_t i = 0; i < h.joints.size(); ++i) {
    const HumanoidJoint& j = h.joints[i];
    const FieldTrack* ft = byJoint.count(int(i)) ? byJoint[int(i)] : nullptr;
    const bool root = j.parent < 0;
    const FieldTrack* ht = root ? humanoidTrack : nullptr;
    // Bones without animation are written only when their default pose differs from the bind pose
    // (skinned humanoids), so that every clip plays the file's pose.
    if (!ft && !ht) {
      if (!differs(b.restLocal[i], b.bindLocal[i])) continue;
      Track t;
      t.bone = b.skeleton.bones[i].name;
      t.keys = {Key{0.0f, toFloat(b.restLocal[i])}, Key{clip.length, toFloat(b.restLocal[i])}};
      clip.tracks.push_back(std::move(t));
      continue;
    }
    std::vector<const std::vector<double>*> channels;
    for (const FieldTrack* x : {ft, ht})
      if (x) {
        if (!x->rotationTimes.empty()) channels.push_back(&x->rotationTimes);
        if (!x->translationTimes.empty()) channels.push_back(&x->translationTimes);
        if (!x->scaleTimes.empty()) channels.push_back(&x->scaleTimes);
      }
    std::vector<double> times = mergeTimes(channels);
    if (times.empty()) continue;
    auto poseAt = [&](double t, size_t occ) {
      glm::dvec3 tr = j.pose.translation, sc = j.pose.scale;
      glm::dquat ro = b.restRotation[i];
      if (ft && !ft->rotationTimes.empty()) ro = rotAt(ft->rotationTimes, ft->rotations, t, occ);
      if (ft && !ft->translationTimes.empty()) tr = vecAt(ft->translationTimes, ft->translations, t, occ);
      if (ft && !ft->scaleTimes.empty()) sc = vecAt(ft->scaleTimes, ft->scales, t, occ);
      Trs local = jointLocal(tr, ro, sc, j.pose.center, b.parentCenter[i]);
      if (root) {
        TransformFields hf = h.transform;
        if (ht && !ht->translationTimes.empty()) hf.translation = vecAt(ht->translationTimes, ht->translations, t, occ);
        if (ht && !ht->scaleTimes.empty()) hf.scale = vecAt(ht->scaleTimes, ht->scales, t, occ);
        Trs H = humanoidTrs(hf, h.node->place);
        if (ht && !ht->rotationTimes.empty()) {
          H.r = rotAt(ht->rotationTimes, ht->rotations, t, occ);
          H.t = hf.translation + hf.center - H.r * (hf.scale * hf.center);
        }
        local = compose(H, local);
      }
      return local;
    };
    // Occurrence index per time (for steps), then densify long rotation steps.
    std::vector<std::pair<double, size_t>> keys;
    for (size_t k = 0; k < times.size(); ++k)
      keys.push_back({times[k], k > 0 && times[k] == times[k - 1] ? keys.back().second + 1 : 0});
    Track track;
    track.bone = b.skeleton.bones[i].name;
    Trs prev{};
    for (size_t k = 0; k < keys.size(); ++k) {
      const Trs pose = poseAt(keys[k].first, keys[k].second);
      if (k > 0 && keys[k].first > keys[k - 1].first) {
        const double angle = angleBetween(prev.r, pose.r);
        const int steps = int(std::ceil(angle / opt.maxRotationStep));
        for (int s = 1; s < steps; ++s) {
          const double t = keys[k - 1].first + (keys[k].first - keys[k - 1].first) * double(s) / double(steps);
          track.keys.push_back(Key{float(t), toFloat(poseAt(t, 0))});
        }
      }
      track.keys.push_back(Key{float(keys[k].first), toFloat(pose)});
      prev = pose;
    }
    // Float rounding of times must stay within [0, length] and sorted.
    for (Key& k : track.keys) k.time = std::clamp(k.time, 0.0f, clip.length);
    clip.tracks.push_back(std::move(track));
  }
  return clip;
}

// ---- the intermediate document and the stylesheets ------------------------------------------------

void appendFloats(std::string& s, std::initializer_list<float> v) {
  char buf[32];
  bool first = true;
  for (float x : v) {
    if (!first) s += ' ';
    first = false;
    s.append(buf, formatFloatTo(buf, x));
  }
}

std::string skeletonModelXml(const Skeleton& sk, const std::vector<Clip>& clips, const std::string& name) {
  std::string s;
  s.reserve(4096 + sk.bones.size() * 200);
  s += "<hanim-model name=\"" + xmlEscape(name) + "\">\n <skeleton>\n";
  for (size_t i = 0; i < sk.bones.size(); ++i) {
    const Bone& b = sk.bones[i];
    s += "  <bone id=\"" + std::to_string(i) + "\" name=\"" + xmlEscape(b.name) + "\"";
    if (b.parent >= 0) s += " parent=\"" + xmlEscape(sk.bones[size_t(b.parent)].name) + "\"";
    const Transform& t = b.bind;
    s += " position=\"";
    appendFloats(s, {t.translation.x, t.translation.y, t.translation.z});
    s += "\" orientation=\"";
    appendFloats(s, {t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z});
    s += "\" scale=\"";
    appendFloats(s, {t.scale.x, t.scale.y, t.scale.z});
    s += "\"/>\n";
  }
  // Keyframes are not in the document: the stylesheet pulls each track's list from C++ with
  // h:keyframes(clip index, track index) (converters/xslt_bulk.h).
  s += " </skeleton>\n <clips>\n";
  for (size_t ci = 0; ci < clips.size(); ++ci) {
    const Clip& c = clips[ci];
    s += "  <clip index=\"" + std::to_string(ci) + "\" name=\"" + xmlEscape(c.name) + "\" length=\"" +
         formatFloat(c.length) + "\">\n";
    for (size_t ti = 0; ti < c.tracks.size(); ++ti)
      s += "   <track index=\"" + std::to_string(ti) + "\" bone=\"" + xmlEscape(c.tracks[ti].bone) + "\" keys=\"" +
           std::to_string(c.tracks[ti].keys.size()) + "\"/>\n";
    s += "  </clip>\n";
  }
  s += " </clips>\n</hanim-model>\n";
  return s;
}

/// Submesh structure only: the stylesheet pulls the vertex, face and bone assignment lists of
/// submesh `index` from C++ (h:vertices, h:faces, h:bone-assignments; converters/xslt_bulk.h).
std::string meshModelXml(const Mesh& mesh) {
  std::string s = "<hanim-mesh";
  if (!mesh.skeletonLink.empty()) s += " skeleton=\"" + xmlEscape(mesh.skeletonLink) + "\"";
  s += ">\n";
  for (size_t i = 0; i < mesh.submeshes.size(); ++i) {
    const SubMesh& sm = mesh.submeshes[i];
    const Geometry& g = sm.geometry;
    s += " <submesh index=\"" + std::to_string(i) + "\" material=\"" + xmlEscape(sm.material) + "\" vertices=\"" +
         std::to_string(g.vertexCount()) + "\" normals=\"" + (g.normals.empty() ? "false" : "true") + "\" uvsets=\"" +
         std::to_string(g.uvs.size()) + "\" colours=\"" + (g.colours.empty() ? "false" : "true") +
         "\" wide-indices=\"" + (g.vertexCount() > 65535 ? "true" : "false") + "\" triangles=\"" +
         std::to_string(sm.indices.size() / 3) + "\" assignments=\"" + std::to_string(sm.assignments.size()) + "\"/>\n";
  }
  s += "</hanim-mesh>\n";
  return s;
}

std::string stemOf(const std::string& path) {
  std::string base = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  for (const char* ext : {".x3d", ".X3D", ".xml"})
    if (base.size() > std::strlen(ext) && base.compare(base.size() - std::strlen(ext), std::strlen(ext), ext) == 0) {
      base = base.substr(0, base.size() - std::strlen(ext));
      break;
    }
  return base;
}

/// Texture/normal/colour index problems are repaired by the geometry functions (a default value is
/// used); only coordinate indices that point nowhere lose geometry.
bool attributeIndex(const std::string& message) {
  return message.find("texCoordIndex") != std::string::npos || message.find("normalIndex") != std::string::npos ||
         message.find("colorIndex") != std::string::npos;
}

/// References that point nowhere (a ROUTE to a missing node, a coordinate or skin index outside its
/// array) mean the file is broken: they are errors for the converter (issue 3: "exit 1"), although
/// the scene loader and the geometry functions report them as warnings and carry on.
void promoteBrokenReferences(Diagnostics& d) {
  for (Diagnostic& x : d.items)
    if (x.severity == Severity::Warning && (x.rule == "x3d.route" || x.rule == "skin.index" ||
                                            (x.rule == "x3d.geometry.index" && !attributeIndex(x.message))))
      x.severity = Severity::Error;
}

}  // namespace

Conversion convertX3d(const std::string& path, const ConvertOptions& opt, Diagnostics& diags) {
  Conversion out;
  out.baseName = opt.name.empty() ? stemOf(path) : opt.name;
  std::unique_ptr<Scene> scene = Scene::load(path, opt.load);
  diags.append(scene->diagnostics);
  std::vector<Humanoid> humanoids = findHumanoids(*scene, diags);
  if (humanoids.empty())
    throw InputError(path, 0, 0,
                     "no humanoid in this file (no HAnimHumanoid node, nor an H-Anim 1.1 Humanoid prototype instance); "
                     "nothing to convert",
                     "hanim.nohumanoid");
  const Humanoid& h = humanoids.front();
  const Place& hp = h.node->place;
  for (size_t i = 1; i < humanoids.size(); ++i) {
    const Place& p = humanoids[i].node->place;
    diags.warning(p.file, p.line, p.column,
                  "only the first humanoid of a file is converted; '" + humanoids[i].name + "' is skipped",
                  "hanim.multiple");
  }
  if (h.joints.empty())
    throw InputError(hp.file, hp.line, hp.column,
                     "humanoid '" + h.name + "' has no joints (its skeleton is empty); nothing to convert",
                     "hanim.nojoints");
  if (h.joints.size() > 65535) throw InputError(hp.file, hp.line, hp.column, "more than 65535 joints", "limit");

  const std::vector<std::string> names = boneNames(h, opt.keepNames, diags);
  BuiltSkeleton b = buildSkeleton(h, names, diags);

  // Clips, uniquely named.
  std::vector<X3dClip> xclips = findClips(*scene, h, diags);
  std::vector<Clip> clips;
  std::set<std::string> clipNames;
  for (X3dClip& xc : xclips) {
    Clip c = buildClip(xc, h, b, opt);
    std::string name = c.name;
    for (int k = 2; clipNames.count(name); ++k) name = c.name + "_" + std::to_string(k);
    if (name != c.name)
      diags.warning(xc.place.file, xc.place.line, xc.place.column,
                    "a second clip is named '" + c.name + "'; this one is named '" + name + "'", "clip.duplicate");
    c.name = name;
    clipNames.insert(name);
    if (c.tracks.empty()) continue;
    ClipSummary cs;
    cs.name = c.name;
    cs.length = c.length;
    cs.tracks = c.tracks.size();
    cs.source = xc.source;
    for (const Track& t : c.tracks) cs.keys += t.keys.size();
    out.summary.clips.push_back(cs);
    clips.push_back(std::move(c));
  }
  if (clips.empty())
    diags.note(hp.file, hp.line, hp.column, "no animation reaches this humanoid's joints; the skeleton has no clips",
               "clip.none");

  requireFinite(b.skeleton, clips, hp);
  for (const Clip& c : clips)
    if (!std::isfinite(c.length))
      throw InputError(hp.file, hp.line, hp.column, "clip '" + c.name + "' has a length that overflows 32-bit floats",
                       "x3d.number");
  const std::string xsltDir = opt.xsltDir.empty() ? defaultXsltDir() : opt.xsltDir;
  {
    const std::string skeletonXsl = xsltDir + "/skeleton.xsl";
    Stylesheet style = Stylesheet::load(skeletonXsl);
    XmlDocument model =
        XmlDocument::parseMemory(skeletonModelXml(b.skeleton, clips, out.baseName), path + " (skeleton model)");
    Stylesheet::Result result = style.transform(model.get(), {{"name", out.baseName}});
    const KeyDeltas deltas = computeKeyDeltas(b.skeleton, clips);
    const BulkData bulk{&b.skeleton, &clips, nullptr, &deltas};
    // The SkeletonFile comes from the result tree plus the C++ clips, exactly as core's reader
    // would read the output (x3d_skeleton_output.h); only an unusual tree is serialised and read back.
    std::optional<SkeletonFile> fast = readSkeletonOutput(result.get(), bulk, skeletonXsl + " output");
    out.skeletonXml = serialiseWithBulk(result.get(), bulk, skeletonXsl + " output",
                                        [&](const xmlDoc* d) { return style.serialise(d); });
    if (fast) {
      out.skeleton = std::move(*fast);
      out.skeletonFromTree = true;
    } else {
      try {
        out.skeleton = readSkeletonXml(XmlDocument::parseMemory(out.skeletonXml, skeletonXsl + " output"));
      } catch (const InputError& e) {
        throw InputError(skeletonXsl, 0, 0,
                         "the stylesheet's output is not a valid OGRE skeleton: " + e.diagnostic.format(), "xslt");
      }
    }
  }

  // Height and summary from the bind pose.
  double ymin = 1e300, ymax = -1e300;
  for (const Trs& m : b.bindModel) ymin = std::min(ymin, m.t.y), ymax = std::max(ymax, m.t.y);
  out.summary.input = path;
  out.summary.humanoid = !h.name.empty() ? h.name : h.node->def;
  out.summary.joints = h.joints.size();
  out.summary.bones = out.skeleton.skeleton.bones.size();

  if (!opt.clipsOnly) {
    BindFrames frames;
    frames.humanoid = matrixOf(b.humanoid);
    for (size_t i = 0; i < h.joints.size(); ++i)
      frames.jointChildFrame.push_back(matrixOf(b.bindModel[i]) *
                                       glm::translate(glm::dmat4(1.0), -h.joints[i].pose.center));
    frames.rootBone = 0;
    ConvertOptions meshOpt = opt;  // textures are confined like Inlines: to the input's folder by default
    if (meshOpt.load.confineTo.empty()) meshOpt.load.confineTo = dirOf(path);
    MeshBuild mb = buildHumanoidMesh(h, frames, out.baseName, meshOpt, diags);
    mb.mesh.skeletonLink = out.baseName + ".skeleton";
    if (mb.mesh.submeshes.empty()) {
      // OgreXMLConverter rejects a mesh without submeshes, so none is written.
      diags.warning(hp.file, hp.line, hp.column,
                    "humanoid '" + out.summary.humanoid +
                        "' has no geometry; only the skeleton is written (no mesh, no material)",
                    "mesh.empty");
      out.summary.height = ymax > ymin ? ymax - ymin : 0.0;
      promoteBrokenReferences(diags);
      return out;
    }
    for (const SubMesh& sm : mb.mesh.submeshes)
      for (const glm::vec3& p : sm.geometry.positions)
        ymin = std::min(ymin, double(p.y)), ymax = std::max(ymax, double(p.y));
    {
      // The mesh output is not re-parsed (megabytes of vertices C++ wrote itself): its structure is
      // read from the result tree, which must hold the lists where OGRE expects them.
      const std::string meshXsl = xsltDir + "/mesh.xsl";
      Stylesheet style = Stylesheet::load(meshXsl);
      XmlDocument model = XmlDocument::parseMemory(meshModelXml(mb.mesh), path + " (mesh model)");
      Stylesheet::Result result = style.transform(model.get(), {{"name", out.baseName}});
      const BulkData bulk{nullptr, nullptr, &mb.mesh};
      try {
        out.mesh = readMeshOutput(result.get(), mb.mesh, meshXsl + " output");
        out.meshXml = serialiseWithBulk(result.get(), bulk, meshXsl + " output",
                                        [&](const xmlDoc* d) { return style.serialise(d); });
      } catch (const InputError& e) {
        throw InputError(meshXsl, 0, 0, "the stylesheet's output is not a valid OGRE mesh: " + e.diagnostic.format(),
                         "xslt");
      }
    }
    out.materials = mb.materials;
    out.textureFiles = mb.textureFiles;
    out.materialScript = writeMaterialScript(mb.materials);
    out.summary.submeshes = out.mesh.submeshes.size();
    for (const SubMesh& sm : out.mesh.submeshes) {
      out.summary.vertices += out.mesh.geometryOf(sm).vertexCount();
      out.summary.triangles += sm.indices.size() / 3;
    }
  }
  out.summary.height = ymax > ymin ? ymax - ymin : 0.0;
  promoteBrokenReferences(diags);
  return out;
}

SkeletonFile convertClipsFromX3d(const std::string& path, Diagnostics& diags) {
  ConvertOptions opt;
  opt.clipsOnly = true;
  return convertX3d(path, opt, diags).skeleton;
}

}  // namespace hanim::x3d
