// Test-side reader of the generated sample X3D files: joints, skin weights and clips, read with
// core's XmlDocument only (no generator code), so the tests check the files, not the generator.
#pragma once

#include "core/clip.h"
#include "core/quaternion.h"
#include "core/skeleton.h"
#include "core/xml_document.h"

#include <glm/glm.hpp>

#include <array>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hanim::test {

struct SampleJoint {
  std::string name, def;
  int parent = -1;
  glm::dvec3 center{0.0};
  std::vector<long> skinIndex;
  std::vector<double> skinWeight;
};

struct SampleClip {
  std::string name;
  double cycleInterval = 0;
  std::vector<double> keys;                                  // fractions
  std::map<std::string, std::vector<glm::dquat>> rotations;  // joint name -> per key
  std::vector<glm::dvec3> rootTranslation;                   // per key (empty: none)
  std::vector<std::string> translatedJoints;                 // every joint a translation is routed to
};

struct SampleFile {
  std::vector<SampleJoint> joints;
  std::map<std::string, glm::dvec3> sites;  // name -> translation
  std::vector<glm::dvec3> skinPoints;
  std::vector<SampleClip> clips;
  int find(const std::string& name) const {
    for (size_t i = 0; i < joints.size(); ++i)
      if (joints[i].name == name) return int(i);
    return -1;
  }
  /// The skeleton as OGRE sees it: bone i = joint i, bind translation = centre - parent centre.
  Skeleton skeleton() const {
    Skeleton s;
    for (const auto& j : joints) {
      Bone b;
      b.name = j.name;
      b.parent = j.parent;
      const glm::dvec3 t = j.parent < 0 ? j.center : j.center - joints[size_t(j.parent)].center;
      b.bind.translation = glm::vec3(t);
      s.bones.push_back(b);
    }
    return s;
  }
};

inline std::vector<double> numbers(const std::string& s) {
  std::vector<double> v;
  std::string t = s;
  for (char& c : t)
    if (c == ',') c = ' ';
  std::istringstream in(t);
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

inline void readJoint(xmlNode* n, int parent, SampleFile& f) {
  SampleJoint j;
  j.name = attribute(n, "name").value_or("");
  j.def = attribute(n, "DEF").value_or("");
  j.parent = parent;
  auto c = numbers(attribute(n, "center").value_or("0 0 0"));
  j.center = {c.at(0), c.at(1), c.at(2)};
  for (double x : numbers(attribute(n, "skinCoordIndex").value_or(""))) j.skinIndex.push_back(long(x));
  j.skinWeight = numbers(attribute(n, "skinCoordWeight").value_or(""));
  const int me = int(f.joints.size());
  f.joints.push_back(j);
  for (xmlNode* k = n->children; k; k = k->next) {
    if (k->type != XML_ELEMENT_NODE) continue;
    if (nodeName(k) == "HAnimJoint") readJoint(k, me, f);
    if (nodeName(k) == "HAnimSegment")
      for (xmlNode* s = k->children; s; s = s->next)
        if (s->type == XML_ELEMENT_NODE && nodeName(s) == "HAnimSite") {
          auto t = numbers(attribute(s, "translation").value_or("0 0 0"));
          f.sites[attribute(s, "name").value_or("")] = {t.at(0), t.at(1), t.at(2)};
        }
  }
}

inline SampleFile readSample(const std::string& path) {
  XmlDocument doc = XmlDocument::parseFile(path);
  SampleFile f;
  xmlNode* scene = child(doc.root(), "Scene");
  xmlNode* humanoid = child(scene, "HAnimHumanoid");
  for (xmlNode* k = humanoid->children; k; k = k->next) {
    if (k->type != XML_ELEMENT_NODE) continue;
    if (nodeName(k) == "HAnimJoint" && attribute(k, "DEF")) readJoint(k, -1, f);
    if (nodeName(k) == "Coordinate" && attribute(k, "containerField").value_or("") == "skinCoord") {
      auto p = numbers(attribute(k, "point").value_or(""));
      for (size_t i = 0; i + 2 < p.size(); i += 3) f.skinPoints.push_back({p[i], p[i + 1], p[i + 2]});
    }
  }
  // Interpolators by DEF, then the ROUTEs that connect sensor -> interpolator -> joint.
  std::map<std::string, xmlNode*> interp;
  std::map<std::string, double> sensors;
  std::vector<std::string> sensorOrder;
  std::vector<std::array<std::string, 4>> routes;
  for (xmlNode* k = scene->children; k; k = k->next) {
    if (k->type != XML_ELEMENT_NODE) continue;
    const std::string n(nodeName(k));
    if (n == "TimeSensor") {
      sensors[*attribute(k, "DEF")] = numbers(attribute(k, "cycleInterval").value_or("1")).at(0);
      sensorOrder.push_back(*attribute(k, "DEF"));
    }
    if (n == "OrientationInterpolator" || n == "PositionInterpolator") interp[*attribute(k, "DEF")] = k;
    if (n == "ROUTE")
      routes.push_back(
          {*attribute(k, "fromNode"), *attribute(k, "fromField"), *attribute(k, "toNode"), *attribute(k, "toField")});
  }
  std::map<std::string, std::string> defToJoint;
  for (const auto& j : f.joints) defToJoint[j.def] = j.name;
  for (const std::string& s : sensorOrder) {
    SampleClip c;
    c.name = s;
    c.cycleInterval = sensors[s];
    for (const auto& r : routes) {
      if (r[0] != s) continue;
      xmlNode* in = interp.at(r[2]);
      for (const auto& r2 : routes) {
        if (r2[0] != r[2]) continue;
        const std::string joint = defToJoint.at(r2[2]);
        c.keys = numbers(*attribute(in, "key"));
        const auto v = numbers(*attribute(in, "keyValue"));
        if (nodeName(in) == "OrientationInterpolator") {
          std::vector<glm::dquat> q;
          for (size_t i = 0; i + 3 < v.size(); i += 4)
            q.push_back(quatFromAxisAngle({v[i], v[i + 1], v[i + 2]}, v[i + 3]));
          c.rotations[joint] = q;
        } else {
          c.translatedJoints.push_back(joint);
          for (size_t i = 0; i + 2 < v.size(); i += 3) c.rootTranslation.push_back({v[i], v[i + 1], v[i + 2]});
        }
      }
    }
    f.clips.push_back(c);
  }
  return f;
}

/// Local transforms (OGRE-style, bind translation + the key's root translation) of clip key k.
inline std::vector<Transform> keyPose(const SampleFile& f, const SampleClip& c, size_t k) {
  Skeleton s = f.skeleton();
  std::vector<Transform> local = s.bindLocal();
  for (const auto& [joint, q] : c.rotations) local[size_t(f.find(joint))].rotation = glm::quat(q.at(k));
  if (!c.rootTranslation.empty()) local[0].translation += glm::vec3(c.rootTranslation.at(k));
  return local;
}

}  // namespace hanim::test
