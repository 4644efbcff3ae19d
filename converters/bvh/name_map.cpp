#include "converters/bvh/name_map.h"

#include "core/atomic_file.h"
#include "core/diagnostics.h"
#include "core/hanim_tables.h"

#include <cctype>
#include <stdexcept>

namespace hanim::bvh {

namespace {

using Pairs = std::vector<std::pair<const char*, const char*>>;

/// Both sides of a "Left..." entry: the BVH name with Left/Right (or L/R for the CMU hand helpers)
/// and the H-Anim name with l_/r_.
void addSides(NameMap& m, const Pairs& left) {
  for (const auto& [bvh, hanim] : left) {
    std::string b = bvh, h = hanim;
    m.names[normaliseJointName(b)] = h;
    std::string rb = b;
    if (rb.rfind("Left", 0) == 0)
      rb = "Right" + rb.substr(4);
    else if (rb.rfind("L", 0) == 0)
      rb = "R" + rb.substr(1);
    m.names[normaliseJointName(rb)] = "r_" + h.substr(2);
  }
}

void addAll(NameMap& m, const Pairs& pairs) {
  for (const auto& [bvh, hanim] : pairs) m.names[normaliseJointName(bvh)] = hanim;
}

const Pairs kLegs = {{"LeftHip", "l_hip"},
                     {"LeftUpLeg", "l_hip"},
                     {"LeftThigh", "l_hip"},
                     {"LeftUpperLeg", "l_hip"},
                     {"LeftKnee", "l_knee"},
                     {"LeftLeg", "l_knee"},
                     {"LeftShin", "l_knee"},
                     {"LeftLowerLeg", "l_knee"},
                     {"LeftAnkle", "l_talocrural"},
                     {"LeftFoot", "l_talocrural"},
                     {"LeftToe", "l_metatarsophalangeal_2"},
                     {"LeftToeBase", "l_metatarsophalangeal_2"},
                     {"LeftToes", "l_metatarsophalangeal_2"}};

const Pairs kArms = {{"LeftCollar", "l_sternoclavicular"},
                     {"LeftClavicle", "l_sternoclavicular"},
                     {"LeftArm", "l_shoulder"},
                     {"LeftUpArm", "l_shoulder"},
                     {"LeftUpperArm", "l_shoulder"},
                     {"LeftElbow", "l_elbow"},
                     {"LeftForeArm", "l_elbow"},
                     {"LeftLowerArm", "l_elbow"},
                     {"LeftWrist", "l_radiocarpal"},
                     {"LeftHand", "l_radiocarpal"}};

const Pairs kMixamoFingers = {
    {"LeftHandThumb1", "l_carpometacarpal_1"},
    {"LeftHandThumb2", "l_metacarpophalangeal_1"},
    {"LeftHandThumb3", "l_carpal_interphalangeal_1"},
    {"LeftHandIndex1", "l_metacarpophalangeal_2"},
    {"LeftHandIndex2", "l_carpal_proximal_interphalangeal_2"},
    {"LeftHandIndex3", "l_carpal_distal_interphalangeal_2"},
    {"LeftHandMiddle1", "l_metacarpophalangeal_3"},
    {"LeftHandMiddle2", "l_carpal_proximal_interphalangeal_3"},
    {"LeftHandMiddle3", "l_carpal_distal_interphalangeal_3"},
    {"LeftHandRing1", "l_metacarpophalangeal_4"},
    {"LeftHandRing2", "l_carpal_proximal_interphalangeal_4"},
    {"LeftHandRing3", "l_carpal_distal_interphalangeal_4"},
    {"LeftHandPinky1", "l_metacarpophalangeal_5"},
    {"LeftHandPinky2", "l_carpal_proximal_interphalangeal_5"},
    {"LeftHandPinky3", "l_carpal_distal_interphalangeal_5"},
};

NameMap makeBiovision() {
  NameMap m;
  m.family = "biovision";
  addAll(m, {{"Hips", "humanoid_root"}, {"Chest", "vt1"}, {"Neck", "vc4"}, {"Head", "skullbase"}});
  addSides(m, kLegs);
  addSides(m, kArms);
  addSides(m, {{"LeftShoulder", "l_shoulder"}});
  return m;
}

NameMap makeCmu() {
  NameMap m;
  m.family = "cmu";
  m.unit = 0.056444;  // the CMU database's FAQ: the BVH unit is 0.056444 m ((1/0.45) * 2.54 / 100)
  addAll(m, {{"Hips", "humanoid_root"},
             {"lowerback", "vl5"},
             {"Chest", "vt10"},
             {"Chest2", "vt1"},
             {"Spine", "vt10"},
             {"Spine1", "vt1"},
             {"lowerneck", "vc7"},
             {"Neck", "vc4"},
             {"Neck1", "vc2"},
             {"Head", "skullbase"}});
  addSides(m, kLegs);
  addSides(m, kArms);
  addSides(m, {{"LeftShoulder", "l_shoulder"},
               {"LThumb", "l_carpometacarpal_1"},
               {"LFingers", "l_metacarpophalangeal_3"},
               {"LeftHandIndex1", "l_metacarpophalangeal_2"},
               {"LeftFingerBase", "l_metacarpophalangeal_3"}});
  return m;
}

NameMap makeMixamo() {
  NameMap m;
  m.family = "mixamo";
  m.unit = 0.01;  // Mixamo writes centimetres
  addAll(m, {{"Hips", "humanoid_root"},
             {"Spine", "vl5"},
             {"Spine1", "vl1"},
             {"Spine2", "vt6"},
             {"Spine3", "vt1"},
             {"Neck", "vc4"},
             {"Neck1", "vc2"},
             {"Head", "skullbase"}});
  addSides(m, kLegs);
  addSides(m, kArms);
  addSides(m, {{"LeftShoulder", "l_sternoclavicular"}});
  addSides(m, kMixamoFingers);
  return m;
}

bool hasName(const BvhFile& f, const char* name) {
  const std::string n = normaliseJointName(name);
  for (const Joint& j : f.joints)
    if (normaliseJointName(j.name) == n) return true;
  return false;
}

}  // namespace

std::string normaliseJointName(const std::string& name) {
  const size_t colon = name.find_last_of(':');
  std::string r;
  for (size_t i = colon == std::string::npos ? 0 : colon + 1; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '_' || c == '-' || c == '.' || c == ' ') continue;
    r += char(std::tolower(static_cast<unsigned char>(c)));
  }
  return r;
}

std::string NameMap::lookup(const BvhFile& file, int joint) const {
  const std::string key = normaliseJointName(file.joints[size_t(joint)].name);
  auto it = names.find(key);
  if (it == names.end()) return {};
  const bool builtin = family == "cmu" || family == "mixamo" || family == "biovision";
  if (builtin && (key == "leftshoulder" || key == "rightshoulder")) {
    // the trap: the clavicle when its child is the upper arm, the upper arm when its child is the elbow
    const std::string side = key == "leftshoulder" ? "l_" : "r_";
    for (const Joint& c : file.joints) {
      if (c.parent != joint) continue;
      const std::string child = normaliseJointName(c.name);
      if (child == key.substr(0, key.size() - 8) + "arm") return side + "sternoclavicular";
      if (child == key.substr(0, key.size() - 8) + "elbow") return side + "shoulder";
    }
  }
  return it->second;
}

const NameMap& builtinNameMap(const std::string& family) {
  static const NameMap cmu = makeCmu(), mixamo = makeMixamo(), biovision = makeBiovision();
  if (family == "cmu") return cmu;
  if (family == "mixamo") return mixamo;
  if (family == "biovision") return biovision;
  throw std::invalid_argument("no built-in name map '" + family + "' (cmu, mixamo, biovision)");
}

std::string detectFamily(const BvhFile& f) {
  for (const Joint& j : f.joints)
    if (j.name.rfind("mixamorig", 0) == 0) return "mixamo";
  if (hasName(f, "LHipJoint") || hasName(f, "RHipJoint") || hasName(f, "lowerback")) return "cmu";
  if (hasName(f, "LeftUpLeg") || hasName(f, "LeftArm") || hasName(f, "LeftForeArm")) return "mixamo";
  if (hasName(f, "LeftCollar") || hasName(f, "LeftElbow") || hasName(f, "LeftHip")) return "biovision";
  return {};
}

NameMap readNameMapFile(const std::string& path) {
  std::string text;
  try {
    text = readFile(path);
  } catch (const std::exception& e) {
    throw InputError(path, 0, 0, e.what(), "io");
  }
  NameMap m;
  m.family = path;
  int line = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string l = text.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    if (!l.empty() && l.back() == '\r') l.pop_back();
    if (l.find_first_not_of(" \t") == std::string::npos || l[l.find_first_not_of(" \t")] == '#') continue;
    const size_t tab = l.find('\t');
    if (tab == std::string::npos || l.find('\t', tab + 1) != std::string::npos)
      throw InputError(path, line, 1, "a name map line is 'bvh_name<TAB>hanim_name'", "bvh.map");
    const std::string bvh = l.substr(0, tab), hanim = l.substr(tab + 1);
    if (bvh.empty() || hanim.empty())
      throw InputError(path, line, 1, "a name map line is 'bvh_name<TAB>hanim_name'", "bvh.map");
    if (!isStandardJoint(hanim))
      throw InputError(path, line, int(tab) + 2, "'" + hanim + "' is not an H-Anim 2.0 joint name", "bvh.map");
    if (!m.names.emplace(normaliseJointName(bvh), hanim).second)
      throw InputError(path, line, 1, "the BVH joint '" + bvh + "' is mapped twice", "bvh.map");
  }
  return m;
}

}  // namespace hanim::bvh
