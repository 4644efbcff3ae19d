#include "pha/bake_x3d.h"

#include "core/quaternion.h"
#include "core/transform.h"

#include <cstdio>
#include <functional>
#include <sstream>

namespace hanim::pha {

namespace {

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v == 0.0 ? 0.0 : v);  // no "-0"
  return b;
}
std::string vec(const glm::vec3& v) { return num(v.x) + " " + num(v.y) + " " + num(v.z); }
std::string rotation(const glm::quat& q) {
  const AxisAngle a = toAxisAngle(q);
  return num(a.axis.x) + " " + num(a.axis.y) + " " + num(a.axis.z) + " " + num(a.angle);
}
std::string xmlName(const std::string& s) {
  std::string r;
  for (char c : s) r += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return r;
}

// Rigid inverse (the bind poses have unit scale; scale is ignored here, see the header).
Transform inverseRigid(const Transform& t) {
  Transform r;
  r.rotation = glm::conjugate(t.rotation);
  r.translation = -(r.rotation * t.translation);
  return r;
}

}  // namespace

X3dJointPose x3dJointPose(const Transform& parentBind, const Transform& local, const Transform& bind) {
  Transform pb = parentBind, l = local, b = bind;
  pb.scale = l.scale = b.scale = glm::vec3(1.0f);
  const Transform d = compose(compose(pb, l), inverseRigid(b));
  X3dJointPose r;
  r.rotation = glm::normalize(d.rotation);
  const glm::vec3 c = bind.translation;
  r.translation = d.translation - c + r.rotation * c;
  return r;
}

std::string bakeX3d(const Skeleton& s, const Clip& baked, const std::string& name) {
  const std::vector<Transform> bindModel = s.bindModel();
  const std::string clock = xmlName(baked.name.empty() ? "clip" : baked.name);
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<!DOCTYPE X3D PUBLIC \"ISO//Web3D//DTD X3D 3.3//EN\" \"https://www.web3d.org/specifications/x3d-3.3.dtd\">\n"
    << "<X3D profile=\"Immersive\" version=\"3.3\">\n"
    << "  <head>\n    <component name=\"H-Anim\" level=\"1\"/>\n"
    << "    <meta name=\"generator\" content=\"hanim pha bake\"/>\n  </head>\n"
    << "  <Scene>\n"
    << "    <Viewpoint DEF=\"Front\" description=\"front\" position=\"0 1 4.5\"/>\n"
    << "    <NavigationInfo type='\"EXAMINE\" \"ANY\"'/>\n"
    << "    <HAnimHumanoid DEF=\"hanim_" << xmlName(name) << "\" name=\"" << xmlName(name) << "\" version=\"2.0\">\n";
  std::vector<std::vector<int>> children(s.bones.size());
  std::vector<int> roots;
  for (size_t i = 0; i < s.bones.size(); ++i)
    (s.bones[i].parent >= 0 ? children[size_t(s.bones[i].parent)] : roots).push_back(int(i));
  std::function<void(int, int, const char*)> joint = [&](int b, int depth, const char* container) {
    const std::string ind(size_t(6 + 2 * depth), ' ');
    const std::string n = xmlName(s.bones[size_t(b)].name);
    const glm::vec3 c = bindModel[size_t(b)].translation;
    o << ind << "<HAnimJoint DEF=\"hanim_" << n << "\" name=\"" << n << "\" center=\"" << vec(c)
      << "\" containerField=\"" << container << "\">\n";
    o << ind << "  <HAnimSegment DEF=\"hanim_" << n << "_segment\" name=\"" << n << "_segment\">\n"
      << ind << "    <Transform translation=\"" << vec(c) << "\">\n"
      << ind
      << "      <Shape><Appearance><Material diffuseColor=\"0.8 0.6 0.4\"/></Appearance><Sphere "
         "radius=\"0.025\"/></Shape>\n"
      << ind << "    </Transform>\n"
      << ind << "  </HAnimSegment>\n";
    for (int ch : children[size_t(b)]) joint(ch, depth + 1, "children");
    o << ind << "</HAnimJoint>\n";
  };
  for (int r : roots) joint(r, 0, "skeleton");
  for (size_t i = 0; i < s.bones.size(); ++i)
    o << "      <HAnimJoint USE=\"hanim_" << xmlName(s.bones[i].name) << "\" containerField=\"joints\"/>\n";
  o << "    </HAnimHumanoid>\n";
  const double len = baked.length > 0.0f ? baked.length : 1.0;
  o << "    <TimeSensor DEF=\"" << clock << "\" cycleInterval=\"" << num(len) << "\" loop=\"true\"/>\n";
  std::ostringstream routes;
  for (const Track& tr : baked.tracks) {
    const int b = s.find(tr.bone);
    if (b < 0 || tr.keys.empty()) continue;
    const int p = s.bones[size_t(b)].parent;
    const Transform pb = p >= 0 ? bindModel[size_t(p)] : Transform{};
    std::string keys, rots, poss;
    bool moves = false;
    glm::quat prev(1.0f, 0.0f, 0.0f, 0.0f);
    for (size_t k = 0; k < tr.keys.size(); ++k) {
      const X3dJointPose jp = x3dJointPose(pb, tr.keys[k].pose, bindModel[size_t(b)]);
      glm::quat q = k ? onHemisphereOf(prev, jp.rotation) : jp.rotation;
      prev = q;
      keys += (k ? " " : "") + num(tr.keys[k].time / len);
      rots += (k ? ", " : "") + rotation(q);
      poss += (k ? ", " : "") + vec(jp.translation);
      moves |= glm::length(jp.translation) > 1e-7f;
    }
    const std::string n = xmlName(tr.bone);
    o << "    <OrientationInterpolator DEF=\"" << n << "_rotation\" key=\"" << keys << "\" keyValue=\"" << rots
      << "\"/>\n";
    routes << "    <ROUTE fromNode=\"" << clock << "\" fromField=\"fraction_changed\" toNode=\"" << n
           << "_rotation\" toField=\"set_fraction\"/>\n"
           << "    <ROUTE fromNode=\"" << n << "_rotation\" fromField=\"value_changed\" toNode=\"hanim_" << n
           << "\" toField=\"set_rotation\"/>\n";
    if (moves) {
      o << "    <PositionInterpolator DEF=\"" << n << "_translation\" key=\"" << keys << "\" keyValue=\"" << poss
        << "\"/>\n";
      routes << "    <ROUTE fromNode=\"" << clock << "\" fromField=\"fraction_changed\" toNode=\"" << n
             << "_translation\" toField=\"set_fraction\"/>\n"
             << "    <ROUTE fromNode=\"" << n << "_translation\" fromField=\"value_changed\" toNode=\"hanim_" << n
             << "\" toField=\"set_translation\"/>\n";
    }
  }
  o << routes.str() << "  </Scene>\n</X3D>\n";
  return o.str();
}

}  // namespace hanim::pha
