// Segment and site names (H-Anim 2.0 segment and feature-point tables, the Schematron's HAnimSegment
// and HAnimSite rules): standard or alias names, the _tip/_view/_pt site suffix, duplicates, a
// standard segment inside the joint that moves it, and segment geometry near its joint.
#include "converters/validator/figure.h"

#include "core/hanim_tables.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace hanim::validate {

namespace {

/// 2.0 segment name -> the joint that moves it; 1.x segment name -> 2.0 segment name.
struct SegmentTables {
  std::map<std::string, std::string> jointOf, alias;
};
const SegmentTables& segmentTables() {
  static const SegmentTables t = [] {
    SegmentTables r;
    for (const JointInfo& j : standardJoints()) {
      r.jointOf.emplace(j.segment, j.name);
      if (*j.hanim1Segment) r.alias.emplace(j.hanim1Segment, j.segment);
    }
    return r;
  }();
  return t;
}

bool endsWith(const std::string& s, const char* suffix) {
  const std::string x = suffix;
  return s.size() > x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
}

/// The figure's size: the largest extent of its joint positions (1.75 m, a standing adult, when
/// the joints span less than 1 cm).
double figureSize(const Figure& f) {
  if (f.joints.empty()) return 1.75;
  glm::dvec3 lo = f.joints[0].position, hi = lo;
  for (const FigureJoint& j : f.joints) {
    lo = glm::min(lo, j.position);
    hi = glm::max(hi, j.position);
  }
  const glm::dvec3 d = hi - lo;
  const double size = std::max({d.x, d.y, d.z});
  return size < 0.01 ? 1.75 : size;
}

/// Distance from `p` to the box [lo, hi] (0 inside).
double distanceToBox(const glm::dvec3& p, const glm::dvec3& lo, const glm::dvec3& hi) {
  return glm::length(glm::max(glm::max(lo - p, p - hi), glm::dvec3(0.0)));
}

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

/// A segment's geometry is drawn where its joint is: bounds farther from the joint center than a
/// quarter of the figure's size (an arm a metre from the body) are reported with the distance.
void checkSegmentPlace(const Figure& f, const FigureSegment& s) {
  if (!s.hasGeometry || s.joint < 0) return;
  const double size = figureSize(f);
  const FigureJoint& j = f.joints[size_t(s.joint)];
  const double d = distanceToBox(j.position, s.lo, s.hi);
  if (d > 0.25 * size)
    f.emit("segment.far", s.where,
           "the geometry of segment '" + s.name + "' lies " + metres(d) + " from the center of joint '" + j.name +
               "' (the figure is " + metres(size) + " tall or wide); check its coordinates and the joint's center",
           s.node);
}

}  // namespace

std::string segmentAlias(const std::string& name) {
  const SegmentTables& t = segmentTables();
  if (t.jointOf.count(name)) return {};
  auto a = t.alias.find(name);
  return a == t.alias.end() ? std::string() : a->second;
}

void checkSegmentsAndSites(const Figure& f) {
  const SegmentTables& t = segmentTables();
  std::map<std::string, int> seen;
  for (const FigureSegment& s : f.segments) {
    checkSegmentPlace(f, s);
    if (s.name.empty()) {
      f.emit("name.missing", s.where, "segment has no name; name it after the joint that moves it", s.node);
      continue;
    }
    std::string standard = s.name;
    if (!t.jointOf.count(s.name)) {
      auto a = t.alias.find(s.name);
      if (a != t.alias.end()) {
        standard = a->second;
        f.emit("segment.name", s.where,
               "segment name '" + s.name + "' is the H-Anim 1.x name of '" + a->second + "'; rename it", s.node,
               a->second);
      } else {
        standard.clear();
        if (s.name.rfind("x_", 0) != 0)
          f.emit("segment.name", s.where,
                 "'" + s.name + "' is not an H-Anim 2.0 segment name (non-standard segments carry the x_ marker)",
                 s.node);
      }
    }
    auto [it, fresh] = seen.emplace(s.name, s.where.line);
    if (!fresh)
      f.emit("name.duplicate", s.where,
             "segment name '" + s.name + "' is already used at line " + std::to_string(it->second) +
                 "; each segment needs its own name",
             s.node);
    if (!standard.empty() && s.joint >= 0) {
      const FigureJoint& j = f.joints[s.joint];
      const std::string mover = t.jointOf.at(standard);
      if (!j.standard.empty() && j.standard != mover)
        f.emit("segment.parent", s.where,
               "segment '" + s.name + "' is inside joint '" + j.name + "', but it is moved by '" + mover +
                   "' (joint '" + j.standard + "' moves '" + findJoint(j.standard)->segment + "')",
               s.node);
    }
  }
  seen.clear();
  for (const FigureSite& s : f.sites) {
    if (s.name.empty()) {
      f.emit("name.missing", s.where, "site has no name; name it after its feature point with _tip, _view or _pt",
             s.node);
      continue;
    }
    if (!endsWith(s.name, "_tip") && !endsWith(s.name, "_view") && !endsWith(s.name, "_pt"))
      f.emit("site.suffix", s.where,
             "site name '" + s.name +
                 "' has none of the suffixes _tip (end effector), _view (viewpoint) or _pt (other); e.g. '" + s.name +
                 "_pt'",
             s.node, s.name + "_pt");
    else if (!findSite(s.name))
      f.emit("site.name", s.where, "site '" + s.name + "' is not a feature point of the H-Anim 2.0 table", s.node);
    auto [it, fresh] = seen.emplace(s.name, s.where.line);
    if (!fresh)
      f.emit("name.duplicate", s.where,
             "site name '" + s.name + "' is already used at line " + std::to_string(it->second) +
                 "; each site needs its own name",
             s.node);
  }
}

}  // namespace hanim::validate
