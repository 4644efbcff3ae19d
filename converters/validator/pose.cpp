// The default pose (R3.1-R3.3): identity rotations, no translation except at the root, unit scale,
// centers present; left at +X and right at -X; nothing below Y = 0; feet on the ground with the
// origin between them; a plausible height in metres; mirrored left/right centers.
//
// Positions are humanoid-space rest positions (validator_figure.h). Tolerances scale with the
// figure's height H (1.75 m when it cannot be measured): 0.001 H for signs and the ground, 0.025 H
// for symmetry (the X3DUOM's own suggested centres are up to 0.03 m asymmetric, e.g. talocrural),
// 0.1 H for the feet above the ground (the ankle sits at 0.066 m in the X3DUOM table).
#include "converters/validator/figure.h"

#include "core/hanim_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

namespace hanim::validate {

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", std::abs(v) < 5e-13 ? 0.0 : v);
  return b;
}
std::string vec(const glm::dvec3& v) { return num(v.x) + " " + num(v.y) + " " + num(v.z); }

constexpr double kPi = 3.14159265358979323846;

bool isFoot(const FigureJoint& j) {
  const JointInfo* s = findJoint(j.standard);
  return s && std::string(s->group) == "foot";
}

/// Height from the joint centres (and sites): only measured when the figure has a head
/// (skullbase, a face joint or a vc*) and a foot, so partial models (a hand) are not judged.
std::optional<double> figureHeight(const Figure& f) {
  bool head = false, foot = false;
  double top = -INFINITY, bottom = INFINITY;
  for (const FigureJoint& j : f.joints) {
    if (!j.hasCenter && j.standard != "humanoid_root") continue;
    const JointInfo* s = findJoint(j.standard);
    if (s) {
      const std::string g = s->group;
      head |= g == "head" || g == "face";
      foot |= g == "foot";
    }
    top = std::max(top, j.position.y);
    bottom = std::min(bottom, j.position.y);
  }
  for (const FigureSite& s : f.sites) top = std::max(top, s.position.y), bottom = std::min(bottom, s.position.y);
  if (!head || !foot) return std::nullopt;
  return top - std::min(bottom, 0.0);
}

}  // namespace

void checkPose(const Figure& f) {
  const char* what = f.ogre ? "bone" : "joint";
  const std::optional<double> height = figureHeight(f);
  const double H = height && *height > 0 ? *height : 1.75;

  // Rest transform fields.
  for (const FigureJoint& j : f.joints) {
    const std::string node = Figure::nodeOf(j);
    const bool root = j.standard == "humanoid_root";
    if (j.restAngle > 1e-5)
      f.emit("pose.rotation", j.where,
             std::string(what) + " '" + j.name + "' is rotated by " + num(j.restAngle * 180.0 / kPi) +
                 " degrees in the " + (f.ogre ? "bind pose" : "default pose") +
                 "; the default pose has identity rotations (0 0 1 0): apply the rotation to the centers and skin, or "
                 "move it into a clip",
             node);
    if (j.checkTranslation && !root && glm::length(j.restTranslation) > 1e-7 * H)
      f.emit("pose.translation", j.where,
             "joint '" + j.name + "' has translation '" + vec(j.restTranslation) +
                 "' in the default pose; only humanoid_root may be translated: put the offset into 'center' and set "
                 "translation to 0 0 0",
             node);
    if (std::abs(j.restScale.x - 1) > 1e-6 || std::abs(j.restScale.y - 1) > 1e-6 || std::abs(j.restScale.z - 1) > 1e-6)
      f.emit("pose.scale", j.where,
             std::string(what) + " '" + j.name + "' has scale '" + vec(j.restScale) +
                 "'; the default pose has scale 1 1 1 (scale the whole humanoid instead)",
             node);
    if (f.ogre && !j.hasCenter)
      f.emit("pose.center", j.where,
             "bone '" + j.name +
                 "' is at the origin in the bind pose, as a joint without a center is; give it the position of the "
                 "real joint in the default pose (R3.3)",
             node);
    else if (!f.ogre && !root && (!j.hasCenter || j.center == glm::dvec3(0.0)))
      f.emit("pose.center", j.where,
             "joint '" + (j.name.empty() ? node : j.name) + "' has " + (j.hasCenter ? "center 0 0 0" : "no center") +
                 "; give it the position of the real joint in the default pose (R3.3)",
             node);
  }

  // Signs and the ground.
  const double tol = 0.001 * H;
  auto sideOf = [](const std::string& n) { return n.rfind("l_", 0) == 0 ? 1 : n.rfind("r_", 0) == 0 ? -1 : 0; };
  auto checkPoint = [&](const std::string& kind, const std::string& name, const std::string& side, const glm::dvec3& p,
                        Where w, const std::string& node) {
    const int s = sideOf(side);
    if (s > 0 && p.x < -tol)
      f.emit("pose.side", w,
             "left " + kind + " '" + name + "' is at x = " + num(p.x) +
                 ", on the right; the humanoid's left is +X (R3.1): fix the position or the name",
             node);
    if (s < 0 && p.x > tol)
      f.emit("pose.side", w,
             "right " + kind + " '" + name + "' is at x = " + num(p.x) +
                 ", on the left; the humanoid's right is -X (R3.1): fix the position or the name",
             node);
    if (p.y < -tol)
      f.emit("pose.ground", w,
             kind + " '" + name + "' is below the ground (y = " + num(p.y) +
                 "); nothing of the default pose lies below Y = 0 (R3.2)",
             node);
  };
  for (const FigureJoint& j : f.joints) {
    if (!j.hasCenter && j.standard != "humanoid_root") continue;
    checkPoint(what, j.name, j.standard.empty() ? j.name : j.standard, j.position, j.where, Figure::nodeOf(j));
  }
  for (const FigureSite& s : f.sites) checkPoint("site", s.name, s.name, s.position, s.where, s.node);

  // Feet on the ground, origin between them.
  struct FootStats {
    int n = 0;
    double minY = INFINITY, sumX = 0, sumZ = 0;
    const FigureJoint* lowest = nullptr;
  } feet[2];
  const FigureJoint* root = nullptr;
  for (const FigureJoint& j : f.joints) {
    if (j.standard == "humanoid_root" && !root) root = &j;
    if (!j.hasCenter || !isFoot(j)) continue;
    FootStats& s = feet[sideOf(j.standard) > 0 ? 0 : 1];
    ++s.n;
    s.sumX += j.position.x;
    s.sumZ += j.position.z;
    if (j.position.y < s.minY) s.minY = j.position.y, s.lowest = &j;
  }
  if (height) {
    for (int k = 0; k < 2; ++k) {
      const FootStats& s = feet[k];
      if (s.n && s.minY > 0.1 * H)
        f.emit("pose.feet", s.lowest->where,
               std::string("the lowest joint of the ") + (k ? "right" : "left") + " foot ('" + s.lowest->name +
                   "') is at y = " + num(s.minY) + ", " + num(s.minY / H * 100) +
                   "% of the figure's height above the ground; the feet stand on Y = 0 (R3.2)",
               Figure::nodeOf(*s.lowest));
    }
    if (feet[0].n && feet[1].n) {
      const double xl = feet[0].sumX / feet[0].n, xr = feet[1].sumX / feet[1].n;
      const double zc = (feet[0].sumZ + feet[1].sumZ) / (feet[0].n + feet[1].n);
      const double mid = (xl + xr) / 2;
      if (std::abs(mid) > 0.05 * H || std::abs(zc) > 0.15 * H)
        f.emit("pose.origin", f.where,
               "the origin is not between the feet: their middle is at x = " + num(mid) + ", z = " + num(zc) +
                   " (R3.2: translate the figure by " + num(-mid) + " 0 " + num(-zc) + ")",
               {});
    }
    if (root && std::abs(root->position.x) > 0.05 * H)
      f.emit("pose.origin", root->where,
             "humanoid_root is at x = " + num(root->position.x) + "; the figure stands centred on X = 0 (R3.2)",
             Figure::nodeOf(*root));
    if (H < 0.5 || H > 2.5) {
      std::string hint;
      if (H >= 50 && H <= 250)
        hint = "; it looks authored in centimetres: scale it by 0.01";
      else if (H >= 500 && H <= 2500)
        hint = "; it looks authored in millimetres: scale it by 0.001";
      else if (H > 2.5)
        hint = "; check the units";
      f.emit("pose.height", f.where,
             "the figure is " + num(H) +
                 " units tall; H-Anim figures are in metres (0.5-2.5 m, typically 1.75 m; R3.1)" + hint,
             {});
    }
  }

  // Left/right symmetry of the centres.
  std::map<std::string, const FigureJoint*> byName;
  for (const FigureJoint& j : f.joints)
    if (!j.standard.empty() && j.hasCenter) byName.emplace(j.standard, &j);
  for (const auto& [name, l] : byName) {
    if (name.rfind("l_", 0) != 0) continue;
    auto r = byName.find("r_" + name.substr(2));
    if (r == byName.end()) continue;
    const glm::dvec3 a = l->position, b = r->second->position;
    const double off = std::max({std::abs(a.x + b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
    if (off > 0.025 * H)
      f.emit("pose.symmetry", l->where,
             "'" + l->name + "' (" + vec(a) + ") and '" + r->second->name + "' (" + vec(b) +
                 ") are not mirror images: off by " + num(off) +
                 " (more than 2.5% of the height); the default pose is symmetric (R3.2)",
             Figure::nodeOf(*l));
  }
}

}  // namespace hanim::validate
