#include "converters/x3d2ogre/skeleton_output.h"

#include "core/quaternion.h"
#include "core/xml_document.h"

#include <cmath>
#include <map>
#include <set>

namespace hanim::x3d {

namespace {

std::string xyz(const glm::vec3& v) { return formatFloat(v.x) + " " + formatFloat(v.y) + " " + formatFloat(v.z); }

/// Checks one bone's <position>, <rotation> and <scale> against the joint's bind transform.
void checkBindPose(const ResultTree& t, const xmlNode* bone, const std::string& name, const std::string& joint,
                   const Transform& bind) {
  const auto mismatch = [&](const xmlNode* n, const std::string& what, const std::string& expected) {
    t.fail(n, "bone '" + name + "': its " + what + " is not the bind pose the converter computed for joint '" + joint +
                  "' (" + expected +
                  "); bind poses, keys and the mesh are computed together, so take them from h:bind-pose "
                  "unchanged");
  };
  const xmlNode* p = t.one(bone, "position");
  t.allowOnly(p, {"x", "y", "z"}, {}, {}, {});
  const glm::vec3 pos(float(t.number(p, "x")), float(t.number(p, "y")), float(t.number(p, "z")));
  if (pos != bind.translation) mismatch(p, "<position>", xyz(bind.translation));

  const xmlNode* r = t.one(bone, "rotation");
  t.allowOnly(r, {"angle"}, {}, {"axis"}, {});
  const xmlNode* a = t.one(r, "axis");
  t.allowOnly(a, {"x", "y", "z"}, {}, {}, {});
  const AxisAngle want = toAxisAngle(glm::dquat(bind.rotation));
  if (t.number(r, "angle") != want.angle || t.number(a, "x") != want.axis.x || t.number(a, "y") != want.axis.y ||
      t.number(a, "z") != want.axis.z)
    mismatch(r, "<rotation>",
             "angle " + formatDouble(want.angle) + " axis " + formatDouble(want.axis.x) + " " +
                 formatDouble(want.axis.y) + " " + formatDouble(want.axis.z));

  const xmlNode* s = t.one(bone, "scale");
  t.allowOnly(s, {"x", "y", "z"}, {}, {}, {});
  const glm::vec3 sc(float(t.number(s, "x")), float(t.number(s, "y")), float(t.number(s, "z")));
  if (sc != bind.scale) mismatch(s, "<scale>", xyz(bind.scale));
}

}  // namespace

SkeletonMapping readSkeletonOutput(const ResultTree& t, const SkeletonFacts& facts) {
  const xmlNode* root = t.root();
  if (ResultTree::isHanim(root) || nodeName(root) != "skeleton")
    t.fail(root, "not an OGRE skeleton: the root element is " + ResultTree::tag(root));
  t.allowOnly(root, {"blendmode"}, {"humanoid"}, {"bones", "bonehierarchy", "animations"}, {});
  SkeletonMapping m;
  const std::string blend = t.attrOr(root, "blendmode", "average");
  if (blend != "average" && blend != "cumulative")
    t.fail(root, "<skeleton blendmode='" + blend + "'>: OGRE knows 'average' and 'cumulative'");
  m.cumulative = blend == "cumulative";
  m.humanoid = t.index(root, "humanoid", facts.humanoids.size(), "humanoid in the normalised document", true);
  const SkeletonFacts::Humanoid& h = facts.humanoids[m.humanoid];

  // Bones: ids 0..N-1, unique names, one per joint.
  const xmlNode* bonesElement = t.one(root, "bones");
  t.allowOnly(bonesElement, {}, {}, {"bone"}, {});
  const std::vector<xmlNode*> bones = t.all(bonesElement, "bone");
  m.bones.assign(bones.size(), {});
  m.jointOfBone.assign(bones.size(), -1);
  m.boneOfJoint.assign(h.parents.size(), -1);
  std::map<std::string, size_t> byName;
  for (const xmlNode* b : bones) {
    t.allowOnly(b, {"id", "name"}, {"joint"}, {"position", "rotation", "scale"}, {});
    const size_t id = t.index(b, "id", bones.size(), "bone id (ids run from 0 to the number of bones - 1)");
    if (m.jointOfBone[id] >= 0) t.fail(b, "two bones have the id " + std::to_string(id));
    const std::string name = t.attr(b, "name");
    if (name.empty()) t.fail(b, "a bone without a name");
    if (!byName.emplace(name, id).second) t.fail(b, "two bones are named '" + name + "'");
    const size_t joint = t.index(b, "joint", h.parents.size(), "joint of this humanoid", true);
    if (m.boneOfJoint[joint] >= 0)
      t.fail(b, "bone '" + name + "': joint '" + h.names[joint] + "' already has the bone '" +
                    m.bones[size_t(m.boneOfJoint[joint])] + "'");
    m.bones[id] = name;
    m.jointOfBone[id] = int(joint);
    m.boneOfJoint[joint] = int(id);
    checkBindPose(t, b, name, h.names[joint], h.bind[joint]);
  }
  for (size_t j = 0; j < h.parents.size(); ++j)
    if (m.boneOfJoint[j] < 0)
      t.fail(bonesElement, "joint '" + h.names[j] +
                               "' has no bone: every joint becomes one bone (the mesh and the clips' keys are "
                               "bound to all of them)");

  // The hierarchy is the joint tree.
  const xmlNode* hierarchy = t.one(root, "bonehierarchy");
  t.allowOnly(hierarchy, {}, {}, {"boneparent"}, {});
  std::vector<int> parentOf(bones.size(), -1);
  std::vector<const xmlNode*> placeOf(bones.size(), hierarchy);
  for (const xmlNode* bp : t.all(hierarchy, "boneparent")) {
    t.allowOnly(bp, {"bone", "parent"}, {}, {}, {});
    const auto bone = byName.find(t.attr(bp, "bone")), parent = byName.find(t.attr(bp, "parent"));
    if (bone == byName.end()) t.fail(bp, "<boneparent bone='" + t.attr(bp, "bone") + "'>: there is no such bone");
    if (parent == byName.end()) t.fail(bp, "<boneparent parent='" + t.attr(bp, "parent") + "'>: there is no such bone");
    if (parentOf[bone->second] >= 0) t.fail(bp, "bone '" + bone->first + "' has two <boneparent> entries");
    parentOf[bone->second] = int(parent->second);
    placeOf[bone->second] = bp;
  }
  for (size_t id = 0; id < bones.size(); ++id) {
    const int jp = h.parents[size_t(m.jointOfBone[id])];
    const int want = jp < 0 ? -1 : m.boneOfJoint[size_t(jp)];
    if (parentOf[id] != want)
      t.fail(placeOf[id],
             "bone '" + m.bones[id] + "' has the parent " +
                 (parentOf[id] < 0 ? std::string("none") : "'" + m.bones[size_t(parentOf[id])] + "'") +
                 ", but its joint's parent is " +
                 (want < 0 ? std::string("none")
                           : "joint '" + h.names[size_t(jp)] + "' (bone '" + m.bones[size_t(want)] + "')") +
                 ": bind poses and keys are relative to the joint tree");
  }

  // Animations: clips chosen and named by the stylesheet; tracks from the converter.
  const std::vector<xmlNode*> anims = t.all(root, "animations");
  if (anims.size() > 1) t.fail(anims[1], "<skeleton> has more than one <animations>");
  std::set<std::string> names;
  std::set<size_t> clips;
  for (const xmlNode* container : anims) {
    t.allowOnly(container, {}, {}, {"animation"}, {});
    for (const xmlNode* a : t.all(container, "animation")) {
      t.allowOnly(a, {"name", "length"}, {}, {"tracks"}, {});
      const xmlNode* tracks = t.one(a, "tracks");
      t.allowOnly(tracks, {}, {}, {}, {"tracks"});
      const std::vector<xmlNode*> ph = t.children(tracks, true);
      if (ph.size() != 1)
        t.fail(tracks, "<tracks> holds exactly one <h:tracks clip=\"C\"/> (the converter writes the tracks)");
      t.allowOnly(ph[0], {"clip"}, {}, {}, {});
      SkeletonMapping::Animation an;
      an.clip = t.index(ph[0], "clip", h.clipLengths.size(), "clip of this humanoid");
      an.name = t.attr(a, "name");
      if (an.name.empty()) t.fail(a, "an <animation> without a name");
      if (!names.insert(an.name).second) t.fail(a, "two animations are named '" + an.name + "'");
      if (!clips.insert(an.clip).second)
        t.fail(ph[0], "clip " + std::to_string(an.clip) + " is written twice (as '" + an.name + "' and earlier)");
      if (float(t.number(a, "length")) != h.clipLengths[an.clip])
        t.fail(a, "animation '" + an.name + "': length " + t.attr(a, "length") + " is not its clip's length " +
                      formatFloat(h.clipLengths[an.clip]) + " (the keys span the clip)");
      m.animations.push_back(an);
    }
  }
  return m;
}

}  // namespace hanim::x3d
