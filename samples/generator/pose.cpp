#include "samples/generator/pose.h"

namespace hanim::samples {

glm::dquat Pose::rotation(const std::string& joint) const {
  auto it = rotations.find(joint);
  return it == rotations.end() ? glm::dquat(1.0, 0.0, 0.0, 0.0) : it->second;
}

void Pose::turn(const std::string& joint, const glm::dquat& q) {
  rotations[joint] = glm::normalize(q * rotation(joint));
}

static glm::dquat axisDegrees(double degrees, const glm::dvec3& axis) {
  return glm::angleAxis(glm::radians(degrees), axis);
}
glm::dquat rotX(double degrees) { return axisDegrees(degrees, {1.0, 0.0, 0.0}); }
glm::dquat rotY(double degrees) { return axisDegrees(degrees, {0.0, 1.0, 0.0}); }
glm::dquat rotZ(double degrees) { return axisDegrees(degrees, {0.0, 0.0, 1.0}); }

std::vector<JointWorld> forwardKinematics(const std::vector<JointDef>& joints, const Pose& pose) {
  // buildJoints() lists parents before children.
  std::vector<JointWorld> w(joints.size());
  for (size_t i = 0; i < joints.size(); ++i) {
    const JointDef& j = joints[i];
    const glm::dquat r = pose.rotation(j.name);
    if (j.parent < 0) {
      w[i].rotation = r;
      w[i].center = j.center + pose.rootTranslation;
    } else {
      const JointWorld& p = w[size_t(j.parent)];
      w[i].rotation = glm::normalize(p.rotation * r);
      w[i].center = p.center + p.rotation * (j.center - joints[size_t(j.parent)].center);
    }
  }
  return w;
}

glm::dvec3 movePoint(const std::vector<JointDef>& joints, const std::vector<JointWorld>& world, int joint,
                     const glm::dvec3& rest) {
  return world[size_t(joint)].center + world[size_t(joint)].rotation * (rest - joints[size_t(joint)].center);
}

std::string mirrorName(const std::string& joint) {
  if (joint.rfind("l_", 0) == 0) return "r_" + joint.substr(2);
  if (joint.rfind("r_", 0) == 0) return "l_" + joint.substr(2);
  return joint;
}

Pose mirrorPose(const Pose& pose) {
  Pose m;
  for (const auto& [name, q] : pose.rotations) m.rotations[mirrorName(name)] = glm::dquat(q.w, q.x, -q.y, -q.z);
  m.rootTranslation = {-pose.rootTranslation.x, pose.rootTranslation.y, pose.rootTranslation.z};
  return m;
}

}  // namespace hanim::samples
