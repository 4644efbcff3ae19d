#include "samples/generator/x3d_writer.h"

#include "core/hanim_tables.h"
#include "core/quaternion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

namespace hanim::samples {

std::string formatNumber(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

namespace {

std::string vec(const glm::dvec3& v, int decimals = 4) {
  return formatNumber(v.x, decimals) + " " + formatNumber(v.y, decimals) + " " + formatNumber(v.z, decimals);
}

std::string rotation(const glm::dquat& q) {
  const AxisAngle a = toAxisAngle(q);
  if (a.angle < 1e-9) return "0 0 1 0";
  return vec(a.axis, 5) + " " + formatNumber(a.angle, 5);
}

std::string xmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '\'':
        o += "&apos;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string segmentName(const std::string& joint) {
  const JointInfo* j = hanim::findJoint(joint);
  if (!j) throw std::logic_error("not a standard joint: " + joint);
  return j->segment;
}

// Joint index -> vertex indices and weights, from the per-vertex influences.
struct JointSkin {
  std::vector<uint32_t> index;
  std::vector<int> weight;  // thousandths
};

class Writer {
 public:
  Writer(const HumanoidDoc& h) : h_(h) {
    if (h.hasSkin) {
      skins_.resize(h.joints.size());
      for (size_t v = 0; v < h.skin.influences.size(); ++v)
        for (const Influence& inf : quantiseWeights(h.skin.influences[v])) {
          skins_[size_t(inf.joint)].index.push_back(uint32_t(v));
          skins_[size_t(inf.joint)].weight.push_back(int(std::lround(inf.weight * 1000.0)));
        }
    }
  }

  void joint(std::ostringstream& o, int j, int depth) {
    const JointDef& jd = h_.joints[size_t(j)];
    const std::string ind(size_t(depth) * 2, ' ');
    o << ind << "<HAnimJoint DEF='hanim_" << jd.name << "' name='" << jd.name << "' center='" << vec(jd.center) << "'";
    if (jd.parent < 0) o << " containerField='skeleton'";
    if (h_.hasSkin && !skins_[size_t(j)].index.empty()) {
      o << "\n" << ind << "    skinCoordIndex='";
      const auto& s = skins_[size_t(j)];
      for (size_t i = 0; i < s.index.size(); ++i) o << (i ? " " : "") << s.index[i];
      o << "'\n" << ind << "    skinCoordWeight='";
      for (size_t i = 0; i < s.weight.size(); ++i) o << (i ? " " : "") << formatNumber(s.weight[i] / 1000.0, 3);
      o << "'";
    }
    o << ">\n";
    // The segment of this joint, with its shapes and sites.
    const std::string seg = segmentName(jd.name);
    o << ind << "  <HAnimSegment DEF='hanim_" << seg << "' name='" << seg << "'>\n";
    auto shape = h_.segmentShapes.find(j);
    if (shape != h_.segmentShapes.end()) {
      o << ind << "    <Transform translation='" << vec(jd.center) << "'>\n" << shape->second;
      o << ind << "    </Transform>\n";
    }
    for (const SiteDef& s : h_.sites) {
      if (s.joint != j) continue;
      o << ind << "    <HAnimSite DEF='hanim_" << s.name << "' name='" << s.name << "' translation='" << vec(s.position)
        << "'/>\n";
    }
    o << ind << "  </HAnimSegment>\n";
    for (size_t c = 0; c < h_.joints.size(); ++c)
      if (h_.joints[c].parent == j) joint(o, int(c), depth + 1);
    o << ind << "</HAnimJoint>\n";
  }

 private:
  const HumanoidDoc& h_;
  std::vector<JointSkin> skins_;
};

void writeSkin(std::ostringstream& o, const HumanoidDoc& h) {
  const SkinMesh& m = h.skin;
  o << "      <Coordinate DEF='SkinCoord' containerField='skinCoord' point='";
  for (size_t i = 0; i < m.positions.size(); ++i) o << (i ? " " : "") << vec(m.positions[i]);
  o << "'/>\n      <Normal DEF='SkinNormal' containerField='skinNormal' vector='";
  for (size_t i = 0; i < m.normals.size(); ++i) o << (i ? " " : "") << vec(m.normals[i], 3);
  o << "'/>\n";
  o << "      <Shape containerField='skin'>\n        <Appearance>\n          <Material DEF='SkinMaterial' "
       "diffuseColor='"
    << vec(h.skinMaterial.diffuse, 3) << "' specularColor='" << vec(h.skinMaterial.specular, 3) << "' shininess='"
    << formatNumber(h.skinMaterial.shininess, 3) << "'/>\n        </Appearance>\n";
  o << "        <IndexedFaceSet solid='true' ccw='true' coordIndex='";
  for (size_t t = 0; t + 2 < m.triangles.size(); t += 3)
    o << (t ? " " : "") << m.triangles[t] << " " << m.triangles[t + 1] << " " << m.triangles[t + 2] << " -1";
  o << "'>\n          <Coordinate USE='SkinCoord'/>\n          <Normal USE='SkinNormal'/>\n";
  o << "        </IndexedFaceSet>\n      </Shape>\n";
}

void writeClip(std::ostringstream& o, const HumanoidDoc& h, const ClipDef& c, bool loop) {
  if (c.keys.size() < 2) throw std::logic_error("clip " + c.name + " needs two keys");
  o << "    <!-- " << xmlEscape(c.description) << " -->\n";
  o << "    <TimeSensor DEF='" << c.name << "' cycleInterval='" << formatNumber(c.cycleInterval, 4) << "' loop='"
    << (loop ? "true" : "false") << "'/>\n";
  std::string keys;
  for (size_t i = 0; i < c.keys.size(); ++i) keys += (i ? " " : "") + formatNumber(c.keys[i].fraction, 5);
  std::vector<std::pair<std::string, std::string>> routes;  // interpolator DEF -> joint DEF + field
  bool moves = false;
  for (const auto& k : c.keys)
    if (glm::length(k.pose.rootTranslation) > 1e-7) moves = true;
  if (moves) {
    const std::string def = c.name + "_humanoid_root_translation";
    o << "    <PositionInterpolator DEF='" << def << "' key='" << keys << "'\n      keyValue='";
    for (size_t i = 0; i < c.keys.size(); ++i) o << (i ? ", " : "") << vec(c.keys[i].pose.rootTranslation);
    o << "'/>\n";
    routes.push_back({def, "hanim_humanoid_root translation"});
  }
  for (const JointDef& j : h.joints) {
    bool animated = false;
    for (const auto& k : c.keys)
      if (angleBetween(k.pose.rotation(j.name), glm::dquat(1, 0, 0, 0)) > 1e-6) animated = true;
    if (!animated) continue;
    const std::string def = c.name + "_" + j.name + "_rotation";
    o << "    <OrientationInterpolator DEF='" << def << "' key='" << keys << "'\n      keyValue='";
    for (size_t i = 0; i < c.keys.size(); ++i) o << (i ? ", " : "") << rotation(c.keys[i].pose.rotation(j.name));
    o << "'/>\n";
    routes.push_back({def, "hanim_" + j.name + " rotation"});
  }
  for (const auto& [def, target] : routes) {
    const std::string node = target.substr(0, target.find(' ')), field = target.substr(target.find(' ') + 1);
    o << "    <ROUTE fromNode='" << c.name << "' fromField='fraction_changed' toNode='" << def
      << "' toField='set_fraction'/>\n";
    o << "    <ROUTE fromNode='" << def << "' fromField='value_changed' toNode='" << node << "' toField='" << field
      << "'/>\n";
  }
}

}  // namespace

std::vector<Influence> quantiseWeights(const std::vector<Influence>& in) {
  double sum = 0.0;
  for (const auto& i : in) sum += i.weight;
  if (in.empty() || sum <= 0.0) throw std::logic_error("a skin vertex without weights");
  std::vector<Influence> sorted = in;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Influence& a, const Influence& b) {
    return a.weight > b.weight || (a.weight == b.weight && a.joint < b.joint);
  });
  std::vector<Influence> out;
  int total = 0;
  for (size_t k = 1; k < sorted.size(); ++k) {
    const int q = int(std::lround(sorted[k].weight / sum * 1000.0));
    if (q <= 0) continue;
    out.push_back({sorted[k].joint, q / 1000.0});
    total += q;
  }
  out.insert(out.begin(), {sorted[0].joint, (1000 - total) / 1000.0});
  std::sort(out.begin(), out.end(), [](const Influence& a, const Influence& b) { return a.joint < b.joint; });
  return out;
}

std::string writeX3d(const HumanoidDoc& h, const std::vector<ClipDef>& clips, const std::string& title,
                     const std::string& description) {
  std::ostringstream o;
  o << "<?xml version='1.0' encoding='UTF-8'?>\n";
  o << "<X3D profile='Immersive' version='4.0'>\n  <head>\n    <component name='HAnim' level='1'/>\n";
  o << "    <meta name='title' content='" << xmlEscape(title) << "'/>\n";
  o << "    <meta name='description' content='" << xmlEscape(description) << "'/>\n";
  o << "    <meta name='creator' content='hanim-sample-gen (samples/generator in this project)'/>\n";
  o << "    <meta name='generator' content='hanim-sample-gen: do not edit, regenerate (samples/README.md)'/>\n";
  o << "    <meta name='license' content='CC0 1.0: no rights reserved (samples/README.md)'/>\n  </head>\n";
  o << "  <Scene>\n    <WorldInfo title='" << xmlEscape(title) << "'/>\n";
  o << "    <NavigationInfo type='\"EXAMINE\" \"ANY\"'/>\n";
  o << "    <Viewpoint description='Front' position='0 " << formatNumber(h.joints[0].center.y, 3)
    << " 4.2' centerOfRotation='0 " << formatNumber(h.joints[0].center.y, 3) << " 0'/>\n";
  o << "    <HAnimHumanoid DEF='hanim_" << h.name << "' name='" << h.name << "' version='2.0' loa='" << h.loa << "'";
  if (!h.info.empty()) {
    o << "\n        info='";
    for (size_t i = 0; i < h.info.size(); ++i) o << (i ? " " : "") << "\"" << xmlEscape(h.info[i]) << "\"";
    o << "'";
  }
  o << ">\n";
  Writer w(h);
  w.joint(o, 0, 3);
  if (h.hasSkin) writeSkin(o, h);
  for (const JointDef& j : h.joints) o << "      <HAnimJoint USE='hanim_" << j.name << "' containerField='joints'/>\n";
  for (const JointDef& j : h.joints)
    o << "      <HAnimSegment USE='hanim_" << segmentName(j.name) << "' containerField='segments'/>\n";
  for (const SiteDef& s : h.sites) o << "      <HAnimSite USE='hanim_" << s.name << "' containerField='sites'/>\n";
  o << "    </HAnimHumanoid>\n";
  for (size_t i = 0; i < clips.size(); ++i) writeClip(o, h, clips[i], i == 0);
  o << "  </Scene>\n</X3D>\n";
  return o.str();
}

}  // namespace hanim::samples
