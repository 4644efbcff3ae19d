#include "samples/generator/body.h"

#include "core/hanim_tables.h"

#include <map>
#include <stdexcept>

namespace hanim::samples {

BodyProportions miraProportions() {
  BodyProportions p;
  p.chestHalfWidth = 0.084;
  p.hipsHalfWidth = 0.093;
  return p;
}

BodyProportions tomasProportions() {
  BodyProportions p;
  p.height = 1.85;
  // A taller, broad-shouldered, narrow-hipped, long-legged figure.
  p.hipHalfWidth = 0.050;
  p.hipHeight = 0.545;
  p.kneeHeight = 0.292;
  p.shoulderHalfWidth = 0.118;
  p.shoulderHeight = 0.815;
  p.elbowHeight = 0.622;
  p.wristHeight = 0.474;
  p.thighRadius = 0.038;
  p.calfRadius = 0.028;
  p.upperArmRadius = 0.026;
  p.forearmRadius = 0.020;
  p.waistHalfWidth = 0.072;
  p.chestHalfWidth = 0.100;
  p.hipsHalfWidth = 0.090;
  p.chestDepth = 0.062;
  p.headRadius = 0.053;
  return p;
}

namespace {

// Centres for the left side and the midline (all 71 LOA2 joints); the right side mirrors x.
std::map<std::string, glm::dvec3> leftAndMidCentres(const BodyProportions& p) {
  const double H = p.height;
  const double s = H / 1.65;  // hand and foot detail is sized for 1.65 m, then scaled
  std::map<std::string, glm::dvec3> c;
  auto mid = [&](const char* n, double y, double z) { c[n] = {0.0, y * H, z * H}; };
  mid("humanoid_root", p.hipHeight + 0.010, -0.004);
  mid("sacroiliac", p.hipHeight + 0.035, -0.012);
  mid("vl5", p.hipHeight + 0.075, -0.030);
  mid("vl3", p.hipHeight + 0.115, -0.034);
  mid("vl1", p.hipHeight + 0.155, -0.036);
  mid("vt10", p.shoulderHeight - 0.083, -0.040);
  mid("vt6", p.shoulderHeight - 0.030, -0.042);
  mid("vt1", p.shoulderHeight + 0.027, -0.030);
  mid("vc4", p.shoulderHeight + 0.057, -0.020);
  mid("vc2", p.shoulderHeight + 0.082, -0.012);
  mid("skullbase", p.shoulderHeight + 0.107, -0.006);

  const double hx = p.hipHalfWidth * H;
  const double legZ = -0.012 * H;
  c["l_hip"] = {hx, p.hipHeight * H, legZ + 0.004 * H};
  c["l_knee"] = {hx * 0.97, p.kneeHeight * H, legZ + 0.004 * H};
  c["l_talocrural"] = {hx * 0.97, p.ankleHeight * H, legZ};
  const double footL = p.footLength * H;
  // Heel 0.2 foot lengths behind the ankle; ball of the foot 0.72 from the heel; toe tip at 1.0.
  const double heelZ = legZ - 0.2 * footL;
  c["l_tarsometatarsal_2"] = {hx, 0.024 * s, heelZ + 0.45 * footL};
  c["l_metatarsophalangeal_2"] = {hx, 0.018 * s, heelZ + 0.72 * footL};
  c["l_tarsal_distal_interphalangeal_2"] = {hx, 0.012 * s, heelZ + 0.90 * footL};

  const double sx = p.shoulderHalfWidth * H;
  c["l_sternoclavicular"] = {0.016 * H, (p.shoulderHeight + 0.004) * H, 0.022 * H};
  c["l_acromioclavicular"] = {sx * 0.90, (p.shoulderHeight + 0.012) * H, -0.016 * H};
  c["l_shoulder"] = {sx, p.shoulderHeight * H, -0.012 * H};
  c["l_elbow"] = {sx + 0.024 * H, p.elbowHeight * H, -0.016 * H};
  const glm::dvec3 wrist{sx + 0.034 * H, p.wristHeight * H, -0.008 * H};
  c["l_radiocarpal"] = wrist;

  // The hand hangs with the palm towards the thigh (-X for the left hand), fingers down (-Y),
  // index finger in front (+Z); the thumb points 45 degrees forward (R3.2).
  const double hs = (p.handLength * H) / 0.178;  // finger lengths below are for a 0.178 m hand
  struct Finger {
    double cmcZ, mcpY, mcpZ, proximal, middle;
  };
  const Finger fingers[4] = {{0.014, 0.088, 0.026, 0.042, 0.024},     // index (2)
                             {0.005, 0.092, 0.008, 0.046, 0.028},     // middle (3)
                             {-0.005, 0.088, -0.010, 0.043, 0.026},   // ring (4)
                             {-0.014, 0.080, -0.027, 0.034, 0.019}};  // little (5)
  for (int k = 2; k <= 5; ++k) {
    const Finger& f = fingers[k - 2];
    const std::string n = std::to_string(k);
    const double spread = (f.mcpZ - f.cmcZ) * 0.35;  // fingers fan out slightly beyond the knuckles
    c["l_carpometacarpal_" + n] = wrist + glm::dvec3(0.0, -0.018, f.cmcZ) * hs;
    c["l_metacarpophalangeal_" + n] = wrist + glm::dvec3(0.0, -f.mcpY, f.mcpZ) * hs;
    c["l_carpal_proximal_interphalangeal_" + n] =
        wrist + glm::dvec3(0.0, -(f.mcpY + f.proximal), f.mcpZ + spread * 0.6) * hs;
    c["l_carpal_distal_interphalangeal_" + n] =
        wrist + glm::dvec3(0.0, -(f.mcpY + f.proximal + f.middle), f.mcpZ + spread) * hs;
  }
  const glm::dvec3 thumbDir = glm::normalize(glm::dvec3(0.0, -1.0, 1.0));  // 45 degrees towards +Z
  const glm::dvec3 cmc1 = wrist + glm::dvec3(-0.006, -0.022, 0.018) * hs;
  c["l_carpometacarpal_1"] = cmc1;
  c["l_metacarpophalangeal_1"] = cmc1 + thumbDir * (0.044 * hs);
  c["l_carpal_interphalangeal_1"] = cmc1 + thumbDir * (0.076 * hs);
  return c;
}

glm::dvec3 mirrored(const glm::dvec3& v) { return {-v.x, v.y, v.z}; }

}  // namespace

int findJoint(const std::vector<JointDef>& joints, const std::string& name) {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return int(i);
  return -1;
}

std::vector<JointDef> buildJoints(const BodyProportions& p, int loa) {
  if (loa != 1 && loa != 2) throw std::invalid_argument("buildJoints: LOA 1 or 2 only");
  const auto centres = leftAndMidCentres(p);
  std::vector<const JointInfo*> wanted = jointsAtLoa(loa);
  std::vector<JointDef> out;
  // Parents first: repeatedly take, in table order, the joints whose parent is already placed.
  std::vector<bool> placed(wanted.size(), false);
  for (size_t done = 0; done < wanted.size();) {
    size_t before = done;
    for (size_t i = 0; i < wanted.size(); ++i) {
      if (placed[i]) continue;
      const std::string name = wanted[i]->name;
      const std::string parent = expectedParent(name, loa).value_or("");
      int parentIndex = parent.empty() ? -1 : findJoint(out, parent);
      if (!parent.empty() && parentIndex < 0) continue;
      JointDef j;
      j.name = name;
      j.parent = parentIndex;
      const bool right = name.rfind("r_", 0) == 0;
      const std::string key = right ? "l_" + name.substr(2) : name;
      auto it = centres.find(key);
      if (it == centres.end()) throw std::logic_error("no centre for joint " + name);
      j.center = right ? mirrored(it->second) : it->second;
      out.push_back(j);
      placed[i] = true;
      ++done;
    }
    if (done == before) throw std::logic_error("buildJoints: parent cycle");
  }
  return out;
}

SolePoints solePoints(const BodyProportions& p, bool left) {
  const double H = p.height;
  const double x = (left ? 1.0 : -1.0) * p.hipHalfWidth * H;
  const double legZ = -0.012 * H;
  const double footL = p.footLength * H;
  const double heelZ = legZ - 0.2 * footL;
  return {{x, 0.0, heelZ + 0.03 * footL}, {x, 0.0, heelZ + 0.72 * footL}, {x, 0.0, heelZ + 0.97 * footL}};
}

std::vector<SiteDef> buildSites(const BodyProportions& p, const std::vector<JointDef>& joints, int loa) {
  const double H = p.height;
  std::vector<SiteDef> sites;
  auto add = [&](const std::string& name, const std::string& joint, glm::dvec3 pos) {
    int j = findJoint(joints, joint);
    if (j < 0) throw std::logic_error("site " + name + ": no joint " + joint);
    const JointInfo* info = hanim::findJoint(joint);
    sites.push_back({name, info ? info->segment : "", j, pos});
  };
  // The head top: skull_vertex carries _pt, because a _tip Site must be named after its parent
  // segment (skull_tip), which is the H-Anim 1.x alias of skull_vertex (hanim.md §2.1, §7).
  add("skull_vertex_pt", "skullbase", {0.0, H, 0.012 * H});
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const std::string s = left ? "l_" : "r_";
    const double sign = left ? 1.0 : -1.0;
    const SolePoints sole = solePoints(p, left);
    const glm::dvec3 ankle = joints[size_t(findJoint(joints, s + "talocrural"))].center;
    add(s + "calcaneus_posterior_pt", s + "talocrural",
        {sole.heel.x, 0.035 * H, sole.heel.z - 0.03 * p.footLength * H});
    if (loa >= 2) {
      add(s + "tarsal_distal_phalanx_2_tip", s + "tarsal_distal_interphalangeal_2",
          {sole.toe.x, 0.012 * H, sole.toe.z + 0.03 * p.footLength * H});
      const std::string tips[5] = {"carpal_distal_phalanx_1", "carpal_distal_phalanx_2", "carpal_distal_phalanx_3",
                                   "carpal_distal_phalanx_4", "carpal_distal_phalanx_5"};
      const std::string last[5] = {"carpal_interphalangeal_1", "carpal_distal_interphalangeal_2",
                                   "carpal_distal_interphalangeal_3", "carpal_distal_interphalangeal_4",
                                   "carpal_distal_interphalangeal_5"};
      const double distal[5] = {0.030, 0.022, 0.024, 0.023, 0.020};
      for (int k = 0; k < 5; ++k) {
        const int j = findJoint(joints, s + last[k]);
        const int parent = joints[size_t(j)].parent;
        glm::dvec3 dir = glm::normalize(joints[size_t(j)].center - joints[size_t(parent)].center);
        add(s + tips[k] + "_tip", s + last[k], joints[size_t(j)].center + dir * (distal[k] * H / 1.65));
      }
    } else {
      // LOA1 has no toe or finger joints; the standard LOA1 points on the foot and hand are used.
      add(s + "sphyrion_pt", s + "talocrural", {ankle.x - sign * 0.012 * H, 0.012 * H, ankle.z + 0.01 * H});
      const glm::dvec3 wrist = joints[size_t(findJoint(joints, s + "radiocarpal"))].center;
      add(s + "ulnar_styloid_pt", s + "radiocarpal", wrist + glm::dvec3(sign * 0.004 * H, -0.004 * H, -0.012 * H));
    }
  }
  return sites;
}

}  // namespace hanim::samples
