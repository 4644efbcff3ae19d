#include "converters/bvh/bvh_humanoid.h"

#include "core/hanim_tables.h"
#include "core/quaternion.h"
#include "core/x3d_mannequin.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace hanim::bvh {

namespace {

std::string xmlName(const std::string& s) {
  std::string r;
  for (char c : s) r += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return r;
}

const glm::dvec3 kAxes[3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};

/// Rest positions (all channels 0, OFFSETs only) of every joint, file units and axes.
std::vector<glm::dvec3> restPositions(const BvhFile& f) {
  std::vector<glm::dvec3> p(f.joints.size());
  for (size_t j = 0; j < f.joints.size(); ++j)
    p[j] = (f.joints[j].parent >= 0 ? p[size_t(f.joints[j].parent)] : glm::dvec3(0.0)) + f.joints[j].offset;
  return p;
}

/// World positions of the joints and End Sites in one frame, file units and axes.
void framePositions(const BvhFile& f, int frame, std::vector<glm::dvec3>& joints, std::vector<glm::dvec3>& sites) {
  std::vector<glm::dquat> q(f.joints.size());
  joints.assign(f.joints.size(), glm::dvec3(0.0));
  for (size_t j = 0; j < f.joints.size(); ++j) {
    const int p = f.joints[j].parent;
    const glm::dvec3 t = channelTranslation(f, int(j), frame);
    const glm::dquat r = channelRotation(f, int(j), frame);
    if (p < 0) {
      joints[j] = t;
      q[j] = r;
    } else {
      joints[j] = joints[size_t(p)] + q[size_t(p)] * t;
      q[j] = q[size_t(p)] * r;
    }
  }
  sites.clear();
  for (const EndSite& e : f.endSites) sites.push_back(joints[size_t(e.joint)] + q[size_t(e.joint)] * e.offset);
}

/// The End Site name for a site ending the joint `hanim` (the joint's output name).
std::string siteName(const std::string& hanim) {
  if (hanim == "skullbase" || hanim.rfind("vc", 0) == 0) return "skull_vertex_tip";
  const std::string side = hanim.substr(0, 2);
  if (side == "l_" || side == "r_") {
    if (hanim == side + "talocrural" || hanim.find("tarsal") != std::string::npos ||
        hanim.find("metatarsophalangeal") != std::string::npos)
      return side + "tarsal_distal_phalanx_2_tip";
    if (hanim == side + "radiocarpal") return side + "carpal_distal_phalanx_3_tip";
    const char digit = hanim.back();
    if ((hanim.find("carp") != std::string::npos || hanim.find("metacarpo") != std::string::npos) && digit >= '1' &&
        digit <= '5')
      return side + "carpal_distal_phalanx_" + digit + "_tip";
  }
  return {};
}

/// The heights (metres) a family's unit must give for it to be taken.
constexpr double kShortest = 0.8, kTallest = 2.5;

bool isZero(const glm::dvec3& v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; }

}  // namespace

glm::dquat channelRotation(const BvhFile& f, int joint, int frame) {
  const Joint& j = f.joints[size_t(joint)];
  const double* row = &f.values[size_t(frame) * size_t(f.channelCount) + size_t(j.firstChannel)];
  glm::dquat r(1.0, 0.0, 0.0, 0.0);
  for (size_t k = 0; k < j.channels.size(); ++k) {
    if (!isRotation(j.channels[k])) continue;
    // quatFromAxisAngle(axis, angle) for a unit axis, the same operations without its checks
    // (the reader's values are finite, at most 1e9 degrees): (cos h, axis * sin h), h = angle / 2
    const glm::dvec3& axis = kAxes[channelAxis(j.channels[k])];
    const double h = glm::radians(row[k]) * 0.5;
    const double s = std::sin(h);
    r = r * glm::dquat(std::cos(h), axis.x * s, axis.y * s, axis.z * s);
  }
  return r;
}

glm::dvec3 channelTranslation(const BvhFile& f, int joint, int frame) {
  const Joint& j = f.joints[size_t(joint)];
  glm::dvec3 t = j.offset;
  for (size_t k = 0; k < j.channels.size(); ++k)
    if (!isRotation(j.channels[k])) t[channelAxis(j.channels[k])] = f.value(frame, j.firstChannel + int(k));
  return t;
}

HumanoidConversion bvhToHumanoid(const BvhFile& f, const HumanoidOptions& options, Diagnostics& diags) {
  HumanoidConversion r;
  const size_t n = f.joints.size();
  const std::string& file = f.path;

  // ---- the name map ----
  const NameMap* map = options.map;
  if (!map) {
    const std::string family = detectFamily(f);
    if (!family.empty()) map = &builtinNameMap(family);
  }
  r.family = map ? map->family : "";
  if (!map)
    diags.warning(file, f.joints[0].place.line, f.joints[0].place.column,
                  "the joint names fit none of the name maps (cmu, mixamo, biovision): every joint but the root gets "
                  "an x_ name; give --map FILE.tsv to name them",
                  "bvh.map.none");

  // ---- folding the helpers, naming the rest ----
  std::vector<bool> moves(n, false);  // a rotation channel other than 0 in some frame
  for (size_t j = 0; j < n; ++j)
    for (size_t k = 0; k < f.joints[j].channels.size() && !moves[j]; ++k)
      for (int fr = 0; fr < f.frames && !moves[j]; ++fr)
        moves[j] = f.value(fr, f.joints[j].firstChannel + int(k)) != 0.0;
  std::vector<int> out(n, -1);  // BVH joint -> scene joint (a folded joint: its parent's)
  std::set<std::string> used;
  for (size_t j = 0; j < n; ++j) {
    const Joint& bj = f.joints[j];
    std::string hanim = map ? map->lookup(f, int(j)) : "";
    JointName name;
    name.bvh = bj.name;
    if (j == 0) {
      if (!hanim.empty() && hanim != "humanoid_root")
        diags.note(file, bj.place.line, bj.place.column,
                   "the root joint '" + bj.name + "' is humanoid_root (the map says '" + hanim + "')", "bvh.root");
      hanim = "humanoid_root";
    } else if (hanim.empty() && isZero(bj.offset) && !moves[j] &&
               std::none_of(bj.channels.begin(), bj.channels.end(), [](Channel c) { return !isRotation(c); })) {
      out[j] = out[size_t(bj.parent)];
      name.hanim = r.scene.joints[size_t(out[j])].name;
      name.folded = true;
      r.joints.push_back(name);
      r.unmapped.push_back(bj.name);
      diags.note(file, bj.place.line, bj.place.column,
                 "the helper joint '" + bj.name + "' (at its parent's place, never turned) is folded into '" +
                     name.hanim + "'",
                 "bvh.fold");
      continue;
    }
    if (!hanim.empty() && used.count(hanim)) {
      diags.warning(file, bj.place.line, bj.place.column,
                    "the map names '" + bj.name + "' " + hanim + " as it does an earlier joint; it gets an x_ name",
                    "bvh.map.twice");
      hanim.clear();
    }
    name.mapped = !hanim.empty();
    if (hanim.empty()) {
      const std::string base = "x_" + xmlName(bj.name.substr(bj.name.find_last_of(':') + 1));
      hanim = base;
      for (int k = 2; used.count(hanim); ++k) hanim = base + "_" + std::to_string(k);
      r.unmapped.push_back(bj.name);
      diags.note(file, bj.place.line, bj.place.column,
                 "the joint '" + bj.name + "' is not in the " + (map ? map->family : std::string("(no)")) +
                     " name map: written as " + hanim,
                 "bvh.unmapped");
    }
    used.insert(hanim);
    name.hanim = hanim;
    r.joints.push_back(name);
    X3dJoint xj;
    xj.name = hanim;
    xj.parent = bj.parent >= 0 ? out[size_t(bj.parent)] : -1;
    if (const JointInfo* info = findJoint(hanim))
      xj.segment = info->segment;
    else
      xj.segment = hanim + "_segment";
    out[j] = int(r.scene.joints.size());
    r.scene.joints.push_back(std::move(xj));
    r.places.push_back(bj.place);
  }

  // ---- up axis and units ----
  const std::vector<glm::dvec3> rest = restPositions(f);
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const glm::dvec3& p : rest) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  for (const EndSite& e : f.endSites) {
    lo = glm::min(lo, rest[size_t(e.joint)] + e.offset);
    hi = glm::max(hi, rest[size_t(e.joint)] + e.offset);
  }
  r.turned = hi.z - lo.z > hi.y - lo.y;
  glm::dquat turn = r.turned ? quatFromAxisAngle(glm::dvec3(1.0, 0.0, 0.0), -M_PI / 2) : glm::dquat(1.0, 0.0, 0.0, 0.0);
  {
    // H-Anim figures face +Z with their left at +X: a capture whose left joints lie at -X faces -Z
    double left = 0.0, right = 0.0;
    for (size_t j = 0; j < n; ++j) {
      if (r.joints[j].folded) continue;
      const std::string& h = r.scene.joints[size_t(out[j])].name;
      if (h.rfind("l_", 0) == 0) left += (turn * rest[j]).x;
      if (h.rfind("r_", 0) == 0) right += (turn * rest[j]).x;
    }
    r.facedBack = left < right;
    if (r.facedBack) turn = quatFromAxisAngle(glm::dvec3(0.0, 1.0, 0.0), M_PI) * turn;
  }
  const double tall = r.turned ? hi.z - lo.z : hi.y - lo.y;  // file units
  const Place root = f.joints[0].place;
  if (r.turned)
    diags.note(file, root.line, root.column,
               "the capture is Z-up (its rest pose is taller along Z than along Y): turned by -90 degrees about X",
               "bvh.up");
  if (r.facedBack)
    diags.note(file, root.line, root.column,
               "the capture faces -Z (its left joints lie at -X): turned by 180 degrees about Y to face +Z", "bvh.up");
  std::string unitName;
  switch (options.units) {
    case Units::Centimetres:
      r.scale = 0.01, unitName = "cm (--units)";
      break;
    case Units::Metres:
      r.scale = 1.0, unitName = "m (--units)";
      break;
    case Units::Inches:
      r.scale = 0.0254, unitName = "inches (--units)";
      break;
    case Units::Auto:
      if (map && map->unit > 0.0 && tall * map->unit >= kShortest && tall * map->unit <= kTallest) {
        r.scale = map->unit;
        unitName = formatDecimal(map->unit, 6) + " m, the " + map->family + " family's unit";
      } else {
        const std::pair<double, const char*> candidates[] = {
            {1.0, "m"}, {0.01, "cm"}, {0.001, "mm"}, {0.0254, "inches"}};
        double best = 1e300;
        for (const auto& [unit, label] : candidates) {
          const double h = tall * unit;
          const double off = h > 0.0 ? std::abs(std::log(h / 1.7)) : 1e300;
          if (off < best) {
            best = off;
            r.scale = unit;
            unitName = std::string(label) + ", inferred from the figure's height";
          }
        }
      }
      break;
  }
  r.height = tall * r.scale;
  diags.note(file, root.line, root.column,
             "units: " + unitName + "; the figure is " + formatDecimal(r.height, 3) + " m tall", "bvh.units");

  // ---- the ground: the default pose and frame 0 both stand on Y = 0 ----
  const double s = r.scale;
  auto lowest = [&](const std::vector<glm::dvec3>& joints, const std::vector<glm::dvec3>& sites) {
    double low = 1e300;
    for (const glm::dvec3& p : joints) low = std::min(low, (turn * p).y * s);
    for (const glm::dvec3& p : sites) low = std::min(low, (turn * p).y * s);
    return low;
  };
  std::vector<glm::dvec3> restSites;
  for (const EndSite& e : f.endSites) restSites.push_back(rest[size_t(e.joint)] + e.offset);
  const double restLift = -lowest(rest, restSites);
  double motionLift = restLift;
  if (f.frames > 0) {
    std::vector<glm::dvec3> pj, ps;
    framePositions(f, 0, pj, ps);
    motionLift = -lowest(pj, ps);
  }
  glm::dvec3 lift(0.0, restLift, 0.0);
  const glm::dvec3 rootLift(0.0, motionLift - restLift, 0.0);
  {
    // the smallest sideways move that puts every l_ joint at x >= -tol and every r_ joint at
    // x <= tol (half the validator's R3.1 tolerance of 0.1 % of the height, for a margin)
    const double tol = 0.0005 * r.height;
    double lowest = -1e300, highest = 1e300;
    for (size_t j = 0; j < n; ++j) {
      if (r.joints[j].folded || !r.joints[j].mapped) continue;
      const std::string& h = r.scene.joints[size_t(out[j])].name;
      const double x = s * (turn * rest[j]).x;
      if (h.rfind("l_", 0) == 0) lowest = std::max(lowest, -tol - x);
      if (h.rfind("r_", 0) == 0) highest = std::min(highest, tol - x);
    }
    if (lowest <= highest && (lowest > 0.0 || highest < 0.0)) {
      lift.x = lowest > 0.0 ? lowest : highest;
      diags.note(file, root.line, root.column,
                 "the figure is moved by " + formatDecimal(lift.x, 5) +
                     " m along X so that its left joints lie at +X and its right joints at -X (R3.1)",
                 "bvh.midline");
    }
  }
  for (size_t j = 0; j < n; ++j)
    if (!r.joints[j].folded) r.scene.joints[size_t(out[j])].center = s * (turn * rest[j]) + lift;

  // ---- a side joint on the other side of the midline is not that joint (R3.1) ----
  for (size_t j = 0; j < n; ++j) {
    if (r.joints[j].folded || !r.joints[j].mapped) continue;
    X3dJoint& xj = r.scene.joints[size_t(out[j])];
    const double x = xj.center.x, tol = 0.001 * r.height;
    const bool left = xj.name.rfind("l_", 0) == 0, right = xj.name.rfind("r_", 0) == 0;
    if (!(left && x < -tol) && !(right && x > tol)) continue;
    const Joint& bj = f.joints[j];
    std::string base = "x_" + xmlName(bj.name.substr(bj.name.find_last_of(':') + 1)), name = base;
    for (int k = 2; used.count(name); ++k) name = base + "_" + std::to_string(k);
    used.insert(name);
    diags.warning(file, bj.place.line, bj.place.column,
                  "the joint '" + bj.name + "' would be " + xj.name + " but lies at x = " + formatDecimal(x, 4) +
                      " m, on the " + (left ? "right" : "left") + " of the midline (R3.1): written as " + name,
                  "bvh.side");
    for (JointName& jn : r.joints)
      if (jn.hanim == xj.name) jn.hanim = name;
    r.joints[j].mapped = false;
    r.unmapped.push_back(bj.name);
    xj.name = name;
    xj.segment = name + "_segment";
  }
  std::set<std::string> siteNames;
  for (const EndSite& e : f.endSites) {
    X3dSite site;
    site.joint = out[size_t(e.joint)];
    const std::string& jointName = r.scene.joints[size_t(site.joint)].name;
    site.name = siteName(jointName);
    if (site.name.empty() || siteNames.count(site.name)) {
      const std::string base = (jointName.rfind("x_", 0) == 0 ? "" : "x_") + jointName;
      site.name = base + "_tip";
      for (int k = 2; siteNames.count(site.name); ++k) site.name = base + "_" + std::to_string(k) + "_tip";
    }
    siteNames.insert(site.name);
    site.position = s * (turn * (rest[size_t(e.joint)] + e.offset)) + lift;
    r.scene.sites.push_back(site);
  }

  // ---- the clip ----
  X3dClip clip;
  clip.name = xmlName(options.clipName.empty() ? std::string("motion") : options.clipName);
  const int frames = std::max(f.frames, 1);
  const int keys = std::max(frames, 2);
  clip.cycleInterval = frames > 1 ? (frames - 1) * f.frameTime : f.frameTime;
  clip.loop = true;
  for (int k = 0; k < keys; ++k) clip.fractions.push_back(frames > 1 ? double(k) / (frames - 1) : double(k));
  const glm::dquat unturn = glm::conjugate(turn);
  const bool turned = turn != glm::dquat(1.0, 0.0, 0.0, 0.0);
  for (size_t j = 0; j < n; ++j) {
    const Joint& bj = f.joints[j];
    if (r.joints[j].folded || bj.channels.empty()) continue;
    const bool rotates = std::any_of(bj.channels.begin(), bj.channels.end(), [](Channel c) { return isRotation(c); });
    const bool moves = std::any_of(bj.channels.begin(), bj.channels.end(), [](Channel c) { return !isRotation(c); });
    X3dTrack t;
    t.joint = out[j];
    if (rotates) t.rotations.reserve(size_t(keys));
    if (moves) t.translations.reserve(size_t(keys));
    glm::dquat prev(1.0, 0.0, 0.0, 0.0);
    for (int k = 0; k < keys; ++k) {
      const int fr = f.frames > 0 ? std::min(k, f.frames - 1) : -1;
      if (rotates) {
        // unturned, turn is the identity: a product with it gives every non-zero component back as
        // it was, so it is left out
        glm::dquat q = fr < 0   ? glm::dquat(1.0, 0.0, 0.0, 0.0)
                       : turned ? turn * channelRotation(f, int(j), fr) * unturn
                                : channelRotation(f, int(j), fr);
        q = glm::normalize(q);
        if (k && glm::dot(prev, q) < 0.0) q = -q;
        prev = q;
        t.rotations.push_back(q);
      }
      if (moves)
        t.translations.push_back(
            (fr >= 0 ? s * (turn * (channelTranslation(f, int(j), fr) - bj.offset)) : glm::dvec3(0.0)) +
            (bj.parent < 0 ? rootLift : glm::dvec3(0.0)));
    }
    clip.tracks.push_back(std::move(t));
  }

  // ---- the scene ----
  X3dHumanoidScene& sc = r.scene;
  sc.clips.push_back(std::move(clip));
  sc.name = xmlName(options.name.empty() ? sc.clips[0].name : options.name);
  sc.title = sc.name;
  sc.description = "bvh2hanim: the motion capture " + f.path.substr(f.path.find_last_of('/') + 1) +
                   " as an H-Anim 2.0 humanoid with its motion as one clip";
  sc.meta = {{"generator", "hanim bvh2hanim"}};
  std::vector<std::string> names;
  for (const X3dJoint& j : sc.joints) names.push_back(j.name);
  sc.loa = claimedLoa(names);
  sc.positionDecimals = 6;
  sc.rotationDecimals = sc.keyDecimals = 7;
  double top = 0.0;
  for (const X3dJoint& j : sc.joints) top = std::max(top, j.center.y);
  addMannequinShapes(sc, std::clamp(top / 1.6, 0.05, 5.0));
  return r;
}

}  // namespace hanim::bvh
