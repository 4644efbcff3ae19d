#include "samples/generator/sample_x3d.h"

#include "core/hanim_tables.h"
#include "core/quaternion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hanim::samples {

namespace {

std::string segmentName(const std::string& joint) {
  const JointInfo* j = hanim::findJoint(joint);
  if (!j) throw std::logic_error("not a standard joint: " + joint);
  return j->segment;
}

/// A clip as X3D tracks: humanoid_root's translation when it moves, and the rotation of every
/// joint some key rotates.
X3dClip x3dClip(const HumanoidDoc& h, const ClipDef& c, bool loop) {
  if (c.keys.size() < 2) throw std::logic_error("clip " + c.name + " needs two keys");
  X3dClip x;
  x.name = c.name;
  x.description = c.description;
  x.cycleInterval = c.cycleInterval;
  x.loop = loop;
  for (const ClipKey& k : c.keys) x.fractions.push_back(k.fraction);
  bool moves = false;
  for (const ClipKey& k : c.keys)
    if (glm::length(k.pose.rootTranslation) > 1e-7) moves = true;
  for (size_t j = 0; j < h.joints.size(); ++j) {
    X3dTrack t;
    t.joint = int(j);
    if (j == 0 && moves)
      for (const ClipKey& k : c.keys) t.translations.push_back(k.pose.rootTranslation);
    bool animated = false;
    for (const ClipKey& k : c.keys)
      if (angleBetween(k.pose.rotation(h.joints[j].name), glm::dquat(1, 0, 0, 0)) > 1e-6) animated = true;
    if (animated)
      for (const ClipKey& k : c.keys) t.rotations.push_back(k.pose.rotation(h.joints[j].name));
    if (!t.rotations.empty() || !t.translations.empty()) x.tracks.push_back(std::move(t));
  }
  return x;
}

}  // namespace

std::string writeX3d(const HumanoidDoc& h, const std::vector<ClipDef>& clips, const std::string& title,
                     const std::string& description) {
  X3dHumanoidScene s;
  s.title = title;
  s.description = description;
  s.meta = {{"creator", "hanim-sample-gen (samples/generator in this project)"},
            {"generator", "hanim-sample-gen: do not edit, regenerate (samples/README.md)"},
            {"license", "CC0 1.0: no rights reserved (samples/README.md)"}};
  s.name = h.name;
  s.loa = h.loa;
  s.info = h.info;
  for (size_t j = 0; j < h.joints.size(); ++j) {
    X3dJoint x;
    x.name = h.joints[j].name;
    x.parent = h.joints[j].parent;
    x.center = h.joints[j].center;
    x.segment = segmentName(x.name);
    if (auto shape = h.segmentShapes.find(int(j)); shape != h.segmentShapes.end()) x.segmentShapes = shape->second;
    s.joints.push_back(std::move(x));
  }
  for (const SiteDef& site : h.sites) s.sites.push_back({site.name, site.joint, site.position});
  if (h.hasSkin) {
    // per joint the vertices it moves, with weights in thousandths that sum to 1 per vertex
    for (size_t v = 0; v < h.skin.influences.size(); ++v)
      for (const Influence& inf : quantiseSkinWeights(h.skin.influences[v])) {
        X3dJoint& j = s.joints[size_t(inf.joint)];
        j.skinIndex.push_back(uint32_t(v));
        j.skinWeight.push_back(std::lround(inf.weight * 1000.0) / 1000.0);
      }
    X3dSkinPart part;
    part.triangles = h.skin.triangles;
    part.material.def = "SkinMaterial";
    part.material.diffuse = h.skinMaterial.diffuse;
    part.material.specular = h.skinMaterial.specular;
    part.material.shininess = h.skinMaterial.shininess;
    s.skin = X3dSkin{h.skin.positions, h.skin.normals, {}, {part}};
  }
  for (size_t i = 0; i < clips.size(); ++i) s.clips.push_back(x3dClip(h, clips[i], i == 0));
  return writeX3dHumanoid(s);
}

}  // namespace hanim::samples
