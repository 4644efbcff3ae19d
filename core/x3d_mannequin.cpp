#include "core/x3d_mannequin.h"

#include "core/hanim_tables.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace hanim {

namespace {

/// Limb radius in metres for a figure whose highest joint is 1.6 m up, by the joint's table group.
double limbRadius(const std::string& group) {
  if (group == "root" || group == "pelvis") return 0.07;
  if (group == "spine") return 0.075;
  if (group == "leg") return 0.05;
  if (group == "foot") return 0.03;
  if (group == "arm") return 0.035;
  if (group == "head") return 0.045;
  return 0.01;  // hand, face
}

/// Radius of the sphere drawn at a joint without children (and always for the head).
double endRadius(const std::string& group) {
  if (group == "head") return 0.11;
  if (group == "arm") return 0.05;  // a hand without finger joints
  if (group == "foot") return 0.03;
  return 1.4 * limbRadius(group);
}

std::string groupOf(const std::string& joint, const std::string& fallback) {
  const JointInfo* j = findJoint(joint);
  return j ? j->group : fallback;
}

}  // namespace

void addMannequinShapes(X3dHumanoidScene& scene, double scale) {
  std::vector<std::vector<size_t>> children(scene.joints.size());
  for (size_t j = 1; j < scene.joints.size(); ++j)
    if (scene.joints[j].parent >= 0) children[size_t(scene.joints[j].parent)].push_back(j);
  bool defined = false;
  auto material = [&] {
    const std::string m = defined ? "<Material USE='MannequinMaterial'/>"
                                  : "<Material DEF='MannequinMaterial' diffuseColor='0.8 0.62 0.42' "
                                    "specularColor='0.2 0.2 0.2' shininess='0.3'/>";
    defined = true;
    return "<Appearance>" + m + "</Appearance>";
  };
  auto num = [](double v) { return formatDecimal(v, 4); };
  std::function<void(size_t, int)> visit = [&](size_t j, int depth) {
    X3dJoint& joint = scene.joints[j];
    if (!joint.segment.empty()) {
      const std::string ind(size_t(12 + 2 * depth), ' ');
      const std::string group = groupOf(joint.name, "hand");
      const double r = limbRadius(group) * scale;
      std::string shapes = ind + "<Shape>" + material() + "<Sphere radius='" + num(1.15 * r) + "'/></Shape>\n";
      for (size_t c : children[j]) {
        const glm::dvec3 d = scene.joints[c].center - joint.center;
        const double len = glm::length(d);
        if (len < 1e-3) continue;
        // the face's small joints, and from the spine the clavicles and shoulders, are thinner
        const std::string childGroup = groupOf(scene.joints[c].name, group);
        const double cr =
            childGroup == "face" || (group == "spine" && childGroup == "arm") ? limbRadius(childGroup) * scale : r;
        // X3D's Cylinder stands along +Y, centred: turn +Y onto d, move it half way
        const glm::dvec3 axis = glm::cross(glm::dvec3(0.0, 1.0, 0.0), d / len);
        const double angle = std::acos(std::clamp(d.y / len, -1.0, 1.0));
        const glm::dvec3 ax = glm::length(axis) > 1e-9 ? glm::normalize(axis) : glm::dvec3(1.0, 0.0, 0.0);
        shapes += ind + "<Transform translation='" + num(d.x / 2) + " " + num(d.y / 2) + " " + num(d.z / 2) +
                  "' rotation='" + formatDecimal(ax.x, 5) + " " + formatDecimal(ax.y, 5) + " " +
                  formatDecimal(ax.z, 5) + " " + formatDecimal(angle, 5) + "'><Shape>" + material() +
                  "<Cylinder radius='" + num(cr) + "' height='" + num(len) + "'/></Shape></Transform>\n";
      }
      if (children[j].empty() || group == "head") {
        // the end of a chain (head, hand, toes, finger tips): a sphere just beyond the joint,
        // along the direction the chain arrives from
        glm::dvec3 dir(0.0, 1.0, 0.0);
        if (joint.parent >= 0) {
          const glm::dvec3 in = joint.center - scene.joints[size_t(joint.parent)].center;
          if (glm::length(in) > 1e-6) dir = glm::normalize(in);
        }
        if (group == "head") dir = glm::dvec3(0.0, 1.0, 0.0);
        const double er = endRadius(group) * scale;
        const glm::dvec3 at = dir * (0.8 * er);
        shapes += ind + "<Transform translation='" + num(at.x) + " " + num(at.y) + " " + num(at.z) + "'><Shape>" +
                  material() + "<Sphere radius='" + num(er) + "'/></Shape></Transform>\n";
      }
      joint.segmentShapes = shapes;
    }
    for (size_t c : children[j]) visit(c, depth + 1);
  };
  for (size_t j = 0; j < scene.joints.size(); ++j)
    if (scene.joints[j].parent < 0) visit(j, 0);
}

}  // namespace hanim
