// The bind pose of an X3D humanoid (bind_pose.h).
#include "converters/x3d2ogre/bind_pose.h"

#include "core/quaternion.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace hanim::x3d {

glm::dquat fieldQuat(const glm::dvec4& r, const Place& where) {
  const glm::dvec3 axis(r);
  if (glm::length(axis) < 1e-12) {
    if (std::abs(r.w) < 1e-12) return glm::dquat(1, 0, 0, 0);
    throw InputError(where.file, where.line, where.column, "rotation with a zero axis and a non-zero angle",
                     "x3d.rotation");
  }
  return quatFromAxisAngle(axis, r.w);
}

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

Trs humanoidTrs(const TransformFields& f, const Place& where) {
  Trs h;
  h.r = fieldQuat(f.rotation, where);
  h.s = f.scale;
  h.t = f.translation + f.center - h.r * (f.scale * f.center);
  return h;
}

Trs jointLocal(const glm::dvec3& translation, const glm::dquat& rotation, const glm::dvec3& scale,
               const glm::dvec3& center, const glm::dvec3& parentCenter) {
  return {translation + center - parentCenter, rotation, scale};
}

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
namespace {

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

}  // namespace

BindPose buildBindPose(const Humanoid& h, Diagnostics& d, bool scaleAnimated) {
  BindPose b;
  const Place& hp = h.node->place;
  b.humanoid = humanoidTrs(h.transform, hp);
  // A uniform scale commutes with every rotation and scale of the skeleton, so S(s) can be moved
  // from the humanoid to the end of every bone's chain, scaling each translation on the way; the
  // trailing S(s) cancels in skinning (bone model times its inverse bind model) and does not move
  // joint positions.
  const glm::dvec3& hs = h.transform.scale;
  if (!scaleAnimated && hs.x == hs.y && hs.y == hs.z && hs.x > 0) b.unitScale = hs.x;
  b.placement = b.humanoid;
  b.placement.s /= b.unitScale;
  if (h.transform.scaleOrientation.w != 0.0 && h.transform.scale != glm::dvec3(h.transform.scale.x))
    d.warning(hp.file, hp.line, hp.column,
              "humanoid scaleOrientation with non-uniform scale cannot be expressed in OGRE; ignored", "ogre.scale");
  // Skinned humanoids: the skin is given in the binding pose. For skeletalConfiguration BASIC the
  // joint transforms are identity there (hanim.md §4.4); otherwise jointBinding* give, per entry
  // of `joints`, B = T(position) R(rotation) S(scale), which X3D browsers (X_ITE) apply to a skin
  // vertex before the joint's transform: v' = sum w_j (H^-1 G_j) B_j v. OGRE skins relative to its
  // bind pose, so the bind pose is that binding pose — bone model = H B_j^-1 T(c_j), which is
  // H T(c_j) for BASIC — and every clip carries the file's default pose (docs/x3d2ogre.md).
  b.skinBind = h.skinned();
  const std::vector<Trs> binding = bindingTransforms(h, b.skinBind, d);
  // Identity bindings take the direct formula T(c - parentCenter); the general one goes through
  // model space, which rounds differently.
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
    b.parentCenter.push_back(pc);
    b.offset.push_back(std::nullopt);
    if (!j.via.empty()) {
      Trs m;
      for (const Node* n : j.via) {
        const TransformFields f = readTransformFields(*n);
        if (f.scaleOrientation.w != 0.0 && f.scale != glm::dvec3(f.scale.x))
          d.warning(n->place.file, n->place.line, n->place.column,
                    "scaleOrientation with non-uniform scale cannot be expressed in OGRE; ignored", "ogre.scale")
              .node = n->def;
        m = compose(m, humanoidTrs(f, n->place));
      }
      b.offset.back() = m;
    }
    Trs rest = boneLocal(b, i, j.pose.translation, rr, j.pose.scale, j.pose.center);
    if (j.parent < 0) rest = compose(b.placement, rest);
    Trs bind = rest, model;
    if (b.skinBind && !bound) {
      bind = boneLocal(b, i, glm::dvec3(0.0), glm::dquat(1, 0, 0, 0), glm::dvec3(1.0), j.pose.center);
      if (j.parent < 0) bind = compose(b.placement, bind);
      model = j.parent >= 0 ? compose(b.bindModel[size_t(j.parent)], bind) : bind;
    } else if (b.skinBind) {
      // Model space first (H B^-1 T(c)), then relative to the parent bone's bind model.
      const Trs pivot{j.pose.center, glm::dquat(1, 0, 0, 0), glm::dvec3(1.0)};
      Trs inHumanoid = compose(inverse(binding[i]), pivot);
      inHumanoid.t *= b.unitScale;
      model = compose(b.placement, inHumanoid);
      bind = j.parent >= 0 ? compose(inverse(b.bindModel[size_t(j.parent)]), model) : model;
    } else {
      model = j.parent >= 0 ? compose(b.bindModel[size_t(j.parent)], bind) : bind;
    }
    b.restRotation.push_back(rr);
    b.restLocal.push_back(rest);
    b.bindLocal.push_back(bind);
    b.bindModel.push_back(model);
    b.bones.push_back(toFloat(bind));
  }
  return b;
}

bool differs(const Trs& a, const Trs& b) {
  return glm::length(a.t - b.t) > 1e-9 || angleBetween(a.r, b.r) > 1e-9 || glm::length(a.s - b.s) > 1e-9;
}

Trs boneLocal(const BindPose& b, size_t i, const glm::dvec3& translation, const glm::dquat& rotation,
              const glm::dvec3& scale, const glm::dvec3& center) {
  Trs local = b.offset[i] ? compose(Trs{-b.parentCenter[i], glm::dquat(1, 0, 0, 0), glm::dvec3(1.0)},
                                    compose(*b.offset[i], Trs{translation + center, rotation, scale}))
                          : jointLocal(translation, rotation, scale, center, b.parentCenter[i]);
  local.t *= b.unitScale;
  return local;
}

std::vector<glm::dmat4> jointChildFrames(const Humanoid& h, const BindPose& bind) {
  std::vector<glm::dmat4> out;
  out.reserve(h.joints.size());
  for (size_t i = 0; i < h.joints.size(); ++i)
    out.push_back(matrixOf(bind.bindModel[i]) * glm::scale(glm::dmat4(1.0), glm::dvec3(bind.unitScale)) *
                  glm::translate(glm::dmat4(1.0), -h.joints[i].pose.center));
  return out;
}

}  // namespace hanim::x3d
