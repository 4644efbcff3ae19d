#include "core/ogre_xml_keys.h"

#include "core/ogre_xml.h"

#include <cmath>

namespace hanim {

glm::dquat ogreRotation(double angle, const glm::dvec3& a) {
  if (glm::length(a) < 1e-12 && std::fabs(angle) < 1e-12) return glm::dquat(1, 0, 0, 0);
  const double h = 0.5 * angle;
  return glm::normalize(glm::dquat(std::cos(h), a.x * std::sin(h), a.y * std::sin(h), a.z * std::sin(h)));
}

KeyDelta keyDelta(const Transform& key, const Transform& bind) {
  KeyDelta d;
  d.translate = glm::dvec3(key.translation) - glm::dvec3(bind.translation);
  d.rotate = toAxisAngle(glm::inverse(glm::dquat(bind.rotation)) * glm::dquat(key.rotation));
  d.scale = glm::dvec3(key.scale) / glm::dvec3(bind.scale);
  return d;
}

Transform keyFromDelta(const glm::dvec3& translate, const glm::dquat& rotate, const glm::dvec3& scale,
                       const Transform& bind) {
  Transform t;
  t.translation = glm::vec3(glm::dvec3(bind.translation) + translate);
  t.rotation = glm::quat(glm::normalize(glm::dquat(bind.rotation) * rotate));
  t.scale = glm::vec3(glm::dvec3(bind.scale) * scale);
  return t;
}

SkeletonFile asRead(const SkeletonFile& written) {
  SkeletonFile f = written;
  for (size_t i = 0; i < f.skeleton.bones.size(); ++i) {
    const AxisAngle aa = toAxisAngle(glm::dquat(written.skeleton.bones[i].bind.rotation));
    f.skeleton.bones[i].bind.rotation = glm::quat(ogreRotation(aa.angle, aa.axis));
  }
  for (Clip& c : f.clips) {
    std::vector<Track> kept;
    for (Track& tr : c.tracks) {
      const int bi = f.skeleton.find(tr.bone);
      if (bi < 0 || tr.keys.empty()) continue;  // the writer refuses the one and leaves out the other
      const Transform& bind = written.skeleton.bones[size_t(bi)].bind;  // the deltas' reference
      const Transform& read = f.skeleton.bones[size_t(bi)].bind;        // what the reader adds them to
      // the writer pins both ends (ogre_xml.h)
      if (tr.keys.front().time > 0.0f) tr.keys.insert(tr.keys.begin(), Key{0.0f, tr.keys.front().pose});
      if (tr.keys.back().time < c.length) tr.keys.push_back(Key{c.length, tr.keys.back().pose});
      std::vector<glm::quat> q(tr.keys.size());
      for (size_t k = 0; k < tr.keys.size(); ++k) {
        const KeyDelta d = keyDelta(tr.keys[k].pose, bind);
        tr.keys[k].pose = keyFromDelta(d.translate, ogreRotation(d.rotate.angle, d.rotate.axis), d.scale, read);
        q[k] = tr.keys[k].pose.rotation;
      }
      makeHemisphereContinuous(q);  // as the reader does (R7.8)
      for (size_t k = 0; k < q.size(); ++k) tr.keys[k].pose.rotation = q[k];
      kept.push_back(std::move(tr));
    }
    c.tracks = std::move(kept);
  }
  return f;
}

}  // namespace hanim
