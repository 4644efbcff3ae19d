#include "samples/generator/skin_builder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

namespace hanim::samples {

namespace {

// One body part: a round cone (capsule with two radii) or an ellipsoid, moved by one joint.
struct Part {
  int joint = 0;
  bool ellipsoid = false;
  glm::dvec3 a{0.0}, b{0.0};  // round cone ends, or ellipsoid centre (a) and radii (b)
  double ra = 0.0, rb = 0.0;  // round cone radii
  double blend = 0.02;        // smooth-union width with adjacent parts, metres
};

// Inigo Quilez's exact round-cone distance and his ellipsoid bound (https://iquilezles.org/articles/distfunctions/).
double roundCone(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, double r1, double r2) {
  const glm::dvec3 ba = b - a;
  const double l2 = glm::dot(ba, ba);
  const double rr = r1 - r2;
  const double a2 = l2 - rr * rr;
  const double il2 = 1.0 / l2;
  const glm::dvec3 pa = p - a;
  const double y = glm::dot(pa, ba);
  const double z = y - l2;
  const glm::dvec3 xv = pa * l2 - ba * y;
  const double x2 = glm::dot(xv, xv);
  const double y2 = y * y * l2;
  const double z2 = z * z * l2;
  const double k = (rr > 0 ? 1.0 : -1.0) * rr * rr * x2;
  if ((z > 0 ? 1.0 : -1.0) * a2 * z2 > k) return std::sqrt(x2 + z2) * il2 - r2;
  if ((y > 0 ? 1.0 : -1.0) * a2 * y2 < k) return std::sqrt(x2 + y2) * il2 - r1;
  return (std::sqrt(x2 * a2 * il2) + y * rr) * il2 - r1;
}

double ellipsoid(const glm::dvec3& p, const glm::dvec3& c, const glm::dvec3& r) {
  const glm::dvec3 q = p - c;
  const double k0 = glm::length(q / r);
  const double k1 = glm::length(q / (r * r));
  if (k1 < 1e-12) return -std::min(r.x, std::min(r.y, r.z));
  return k0 * (k0 - 1.0) / k1;
}

double partDistance(const Part& part, const glm::dvec3& p) {
  return part.ellipsoid ? ellipsoid(p, part.a, part.b) : roundCone(p, part.a, part.b, part.ra, part.rb);
}

// Polynomial smooth minimum (width k).
double smin(double a, double b, double k) {
  const double h = std::max(k - std::fabs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

class Body {
 public:
  Body(const std::vector<JointDef>& joints, const BodyProportions& p) : joints_(joints) {
    const double H = p.height;
    auto c = [&](const std::string& n) {
      int j = findJoint(joints, n);
      if (j < 0) throw std::logic_error("skin: no joint " + n);
      return joints[size_t(j)].center;
    };
    auto cone = [&](const std::string& joint, glm::dvec3 a, glm::dvec3 b, double ra, double rb, double blend) {
      Part q;
      q.joint = findJoint(joints, joint);
      q.a = a;
      q.b = b;
      q.ra = ra;
      q.rb = rb;
      q.blend = blend;
      parts_.push_back(q);
    };
    auto ell = [&](const std::string& joint, glm::dvec3 centre, glm::dvec3 radii, double blend) {
      Part q;
      q.joint = findJoint(joints, joint);
      q.ellipsoid = true;
      q.a = centre;
      q.b = radii;
      q.blend = blend;
      parts_.push_back(q);
    };
    // Trunk, neck and head (midline). Tall, overlapping ellipsoids with wide blends make one
    // smooth trunk (narrow blends would leave ridges between them).
    const double hipY = p.hipHeight * H;
    const double tb = 0.045;  // trunk blend width, metres
    ell("sacroiliac", {0, hipY + 0.035 * H, -0.012 * H}, glm::dvec3(p.hipsHalfWidth, 0.080, p.hipsDepth) * H, tb);
    ell("sacroiliac", {0, hipY - 0.002 * H, -0.032 * H}, glm::dvec3(0.072, 0.055, 0.045) * H, 0.06);  // buttocks
    ell("vl5", {0, c("vl5").y, -0.004 * H}, glm::dvec3(p.waistHalfWidth * 1.10, 0.075, p.waistDepth * 1.05) * H, tb);
    ell("vl3", {0, c("vl3").y, -0.006 * H}, glm::dvec3(p.waistHalfWidth, 0.075, p.waistDepth) * H, tb);
    ell("vl1", {0, c("vl1").y, -0.004 * H}, glm::dvec3(p.waistHalfWidth * 1.04, 0.075, p.waistDepth * 1.04) * H, tb);
    ell("vt10", {0, c("vt10").y, 0.0}, glm::dvec3(p.chestHalfWidth * 0.92, 0.08, p.chestDepth * 0.95) * H, tb);
    ell("vt6", {0, c("vt6").y, 0.002 * H}, glm::dvec3(p.chestHalfWidth * 0.96, 0.08, p.chestDepth) * H, tb);
    for (double sg : {1.0, -1.0})  // a modest bust
      ell("vt6", {sg * 0.040 * H, c("vt6").y - 0.018 * H, 0.030 * H}, glm::dvec3(0.034, 0.030, 0.030) * H, 0.03);
    ell("vt1", {0, c("vt1").y - 0.015 * H, -0.008 * H},
        glm::dvec3(p.chestHalfWidth * 0.95, 0.045, p.chestDepth * 0.85) * H, tb);
    cone("vc4", c("vt1") + glm::dvec3(0, 0, 0.012 * H), c("vc4") + glm::dvec3(0, 0, 0.012 * H), 0.034 * H, 0.029 * H,
         0.04);
    cone("vc2", c("vc4") + glm::dvec3(0, 0, 0.012 * H), c("skullbase") + glm::dvec3(0, 0, 0.010 * H), 0.029 * H,
         0.028 * H, 0.035);
    // The head: cranium reaching the stature exactly, jaw down to the chin (0.87 H).
    const glm::dvec3 head{0.0, H * (1.0 - 0.066), c("skullbase").z + 0.012 * H};
    ell("skullbase", head, glm::dvec3(p.headRadius * 0.98, 0.066, 0.064) * H, 0.02);
    ell("skullbase", {0.0, 0.897 * H, head.z + 0.028 * H}, glm::dvec3(0.036, 0.030, 0.034) * H, 0.03);          // jaw
    ell("skullbase", head + glm::dvec3(0, -0.014 * H, 0.060 * H), glm::dvec3(0.006, 0.011, 0.008) * H, 0.012);  // nose
    for (int side = 0; side < 2; ++side) {
      const std::string s = side == 0 ? "l_" : "r_";
      const double sg = side == 0 ? 1.0 : -1.0;
      // Shoulder girdle and arm.
      cone(s + "sternoclavicular", c(s + "sternoclavicular"), c(s + "acromioclavicular"), 0.022 * H, 0.024 * H, 0.04);
      cone(s + "acromioclavicular", c("vc4") + glm::dvec3(sg * 0.02 * H, -0.01 * H, -0.012 * H),
           c(s + "acromioclavicular") + glm::dvec3(-sg * 0.004 * H, 0, 0), 0.024 * H, 0.026 * H, 0.04);  // trapezius
      ell(s + "shoulder", c(s + "shoulder") + glm::dvec3(sg * 0.006 * H, -0.008 * H, 0.0),
          glm::dvec3(0.030, 0.036, 0.032) * H, 0.03);  // deltoid
      cone(s + "shoulder", c(s + "shoulder"), c(s + "elbow"), p.upperArmRadius * H, p.upperArmRadius * 0.85 * H, 0.03);
      cone(s + "elbow", c(s + "elbow"), c(s + "radiocarpal"), p.forearmRadius * H, p.wristRadius * H, 0.025);
      ell(s + "elbow", glm::mix(c(s + "elbow"), c(s + "radiocarpal"), 0.25), glm::dvec3(0.019, 0.045, 0.022) * H, 0.02);
      // Hand: palm pieces along each metacarpal, fingers along the phalanges.
      const glm::dvec3 wrist = c(s + "radiocarpal");
      ell(s + "radiocarpal", wrist + glm::dvec3(0, -0.022 * H, 0.002 * H), glm::dvec3(0.0085, 0.020, 0.022) * H, 0.012);
      const double fr[6] = {0, 0.0066, 0.0060, 0.0060, 0.0056, 0.0050};  // finger radii / height
      for (int k = 2; k <= 5; ++k) {
        const std::string n = std::to_string(k);
        const glm::dvec3 cmc = c(s + "carpometacarpal_" + n), mcp = c(s + "metacarpophalangeal_" + n),
                         pip = c(s + "carpal_proximal_interphalangeal_" + n),
                         dip = c(s + "carpal_distal_interphalangeal_" + n);
        const glm::dvec3 tip =
            dip + glm::normalize(dip - pip) * ((k == 5 ? 0.019 : 0.022) * H / 1.65 - fr[k] * H * 0.8);
        cone(s + "carpometacarpal_" + n, cmc, mcp, 0.0075 * H, 0.0068 * H, 0.012);
        cone(s + "metacarpophalangeal_" + n, mcp, pip, fr[k] * H, fr[k] * 0.92 * H, 0.006);
        cone(s + "carpal_proximal_interphalangeal_" + n, pip, dip, fr[k] * 0.92 * H, fr[k] * 0.85 * H, 0.005);
        cone(s + "carpal_distal_interphalangeal_" + n, dip, tip, fr[k] * 0.85 * H, fr[k] * 0.75 * H, 0.004);
      }
      const glm::dvec3 cmc1 = c(s + "carpometacarpal_1"), mcp1 = c(s + "metacarpophalangeal_1"),
                       ip1 = c(s + "carpal_interphalangeal_1");
      cone(s + "carpometacarpal_1", cmc1, mcp1, 0.010 * H, 0.0075 * H, 0.012);
      cone(s + "metacarpophalangeal_1", mcp1, ip1, 0.0072 * H, 0.0066 * H, 0.005);
      cone(s + "carpal_interphalangeal_1", ip1, ip1 + glm::normalize(ip1 - mcp1) * (0.018 * H / 1.65), 0.0066 * H,
           0.0055 * H, 0.004);
      // Leg and foot.
      cone(s + "hip", c(s + "hip") + glm::dvec3(sg * 0.006 * H, 0, 0), c(s + "knee"), p.thighRadius * H,
           p.calfRadius * 1.0 * H, 0.055);
      cone(s + "knee", c(s + "knee"), c(s + "talocrural"), p.calfRadius * 0.95 * H, p.ankleRadius * H, 0.03);
      ell(s + "knee", glm::mix(c(s + "knee"), c(s + "talocrural"), 0.3) + glm::dvec3(0, 0, -0.008 * H),
          glm::dvec3(0.025, 0.060, 0.027) * H, 0.04);  // calf muscle
      const SolePoints sole = solePoints(p, side == 0);
      const double footR = 0.020 * H, ballR = 0.013 * H, toeR = 0.010 * H;
      cone(s + "talocrural", c(s + "talocrural"), sole.heel + glm::dvec3(0, footR, 0.01 * H), p.ankleRadius * H, footR,
           0.02);
      cone(s + "tarsometatarsal_2", sole.heel + glm::dvec3(0, footR, 0.012 * H), sole.ball + glm::dvec3(0, ballR, 0),
           footR * 0.95, ballR, 0.02);
      cone(s + "tarsometatarsal_2", c(s + "tarsometatarsal_2") + glm::dvec3(-sg * 0.004 * H, 0, 0),
           sole.ball + glm::dvec3(sg * 0.009 * H, ballR * 0.9, 0), ballR * 1.1, ballR * 0.9, 0.02);  // instep width
      cone(s + "metatarsophalangeal_2", sole.ball + glm::dvec3(0, ballR, 0), sole.toe + glm::dvec3(0, toeR, -toeR),
           ballR, toeR, 0.015);
    }
    // Tree distances for the adjacency rule.
    depth_.resize(joints.size());
    for (size_t i = 0; i < joints.size(); ++i)
      depth_[i] = joints[i].parent < 0 ? 0 : depth_[size_t(joints[i].parent)] + 1;
    for (const Part& q : parts_) {
      const std::string& n = joints[size_t(q.joint)].name;
      trunk_.push_back(n == "sacroiliac" || n[0] == 'v' || n == "skullbase" ? 1 : 0);
    }
    adjacent_.assign(parts_.size() * parts_.size(), 0);
    for (size_t i = 0; i < parts_.size(); ++i)
      for (size_t j = 0; j < parts_.size(); ++j) {
        adjacent_[i * parts_.size() + j] = isAdjacent(parts_[i].joint, parts_[j].joint);
        shareWeights_.push_back(isAdjacent(parts_[i].joint, parts_[j].joint, 2));
      }
  }

  const std::vector<Part>& parts() const { return parts_; }

  // Parts blend (and share weights) when their joints are at most three steps apart in the
  // skeleton and not on opposite sides; digits of different fingers never blend.
  bool isAdjacent(int a, int b, int maxSteps = 3) const {
    const std::string& na = joints_[size_t(a)].name;
    const std::string& nb = joints_[size_t(b)].name;
    if ((na[0] == 'l' && nb[0] == 'r' && na[1] == '_' && nb[1] == '_') ||
        (na[0] == 'r' && nb[0] == 'l' && na[1] == '_' && nb[1] == '_'))
      return false;
    auto digit = [](const std::string& n) {
      if (n.find("carp") == std::string::npos && n.find("phalangeal") == std::string::npos) return 0;
      return n.back() - '0';
    };
    const int da = digit(na), db = digit(nb);
    int x = a, y = b, steps = 0;
    while (x != y) {
      if (depth_[size_t(x)] >= depth_[size_t(y)])
        x = joints_[size_t(x)].parent;
      else
        y = joints_[size_t(y)].parent;
      ++steps;
    }
    if (da && db && da != db && steps > 2) return false;
    return steps <= maxSteps;
  }
  bool adjacent(size_t i, size_t j) const { return adjacent_[i * parts_.size() + j] != 0; }
  // Weights are shared more narrowly (two steps), so a limb never drags the trunk it passes.
  bool sharesWeights(size_t i, size_t j) const { return shareWeights_[i * parts_.size() + j] != 0; }

  double field(const glm::dvec3& p) const {
    // The trunk (pelvis, spine, neck) is one chained smooth union; every other pair of adjacent
    // parts is smoothly joined, and all of it is combined with min.
    thread_local std::vector<double> d;
    d.resize(parts_.size());
    double best = 1e9, trunk = 1e9;
    bool trunkStarted = false;
    for (size_t i = 0; i < parts_.size(); ++i) {
      d[i] = partDistance(parts_[i], p);
      best = std::min(best, d[i]);
      if (trunk_[i]) {
        trunk = trunkStarted ? smin(trunk, d[i], parts_[i].blend) : d[i];
        trunkStarted = true;
      }
    }
    double f = std::min(best, trunk);
    const double reach = 0.12;  // beyond the widest blend: farther parts cannot change the result
    for (size_t i = 0; i < parts_.size(); ++i) {
      if (d[i] > best + reach) continue;
      for (size_t j = i + 1; j < parts_.size(); ++j) {
        if ((trunk_[i] && trunk_[j]) || d[j] > best + reach || !adjacent(i, j)) continue;
        f = std::min(f, smin(d[i], d[j], std::max(parts_[i].blend, parts_[j].blend)));
      }
    }
    return f;
  }

  glm::dvec3 gradient(const glm::dvec3& p) const {
    const double e = 0.0005;
    return glm::dvec3(field(p + glm::dvec3(e, 0, 0)) - field(p - glm::dvec3(e, 0, 0)),
                      field(p + glm::dvec3(0, e, 0)) - field(p - glm::dvec3(0, e, 0)),
                      field(p + glm::dvec3(0, 0, e)) - field(p - glm::dvec3(0, 0, e))) /
           (2 * e);
  }

 private:
  const std::vector<JointDef>& joints_;
  std::vector<Part> parts_;
  std::vector<int> depth_;
  std::vector<char> adjacent_;
  std::vector<char> trunk_;
  std::vector<char> shareWeights_;
};

// Grid coordinates along one axis: spacing `coarse`, `fine` inside the given intervals.
std::vector<double> axisNodes(double lo, double hi, double coarse, double fine,
                              const std::vector<std::pair<double, double>>& fineRanges) {
  std::vector<double> v;
  double x = lo;
  while (x < hi) {
    v.push_back(x);
    double h = coarse;
    for (const auto& r : fineRanges)
      if (x >= r.first - coarse && x <= r.second) h = fine;
    x += h;
  }
  v.push_back(x);
  return v;
}

}  // namespace

SkinMesh buildSkin(const std::vector<JointDef>& joints, const BodyProportions& p) {
  const Body body(joints, p);
  const double H = p.height;
  const double coarse = 0.0160 * H / 1.65, fine = 0.0055 * H / 1.65;
  const double handX = joints[size_t(findJoint(joints, "l_radiocarpal"))].center.x;
  const std::vector<double> xs =
      axisNodes(-0.36 * H / 1.65, 0.36 * H / 1.65, coarse, fine,
                {{-handX - 0.035, -handX + 0.095}, {handX - 0.095, handX + 0.035}});  // arms, hands, trunk sides
  const double handTop = joints[size_t(findJoint(joints, "l_radiocarpal"))].center.y;
  const std::vector<double> ys = axisNodes(-0.012, H + 0.012, coarse, coarse, {});
  const std::vector<double> zs =
      axisNodes(-0.20 * H / 1.65, 0.26 * H / 1.65, coarse, fine, {{-0.07 * H / 1.65, 0.09 * H / 1.65}});
  (void)handTop;
  const size_t nx = xs.size(), ny = ys.size(), nz = zs.size();
  auto at = [&](size_t i, size_t j, size_t k) { return (k * ny + j) * nx + i; };
  std::vector<float> f(nx * ny * nz);
  for (size_t k = 0; k < nz; ++k)
    for (size_t j = 0; j < ny; ++j)
      for (size_t i = 0; i < nx; ++i) f[at(i, j, k)] = float(body.field({xs[i], ys[j], zs[k]}));

  // Surface nets: one vertex per cell that the surface crosses, at the mean of its edge crossings.
  std::vector<int> cellVertex((nx - 1) * (ny - 1) * (nz - 1), -1);
  auto cell = [&](size_t i, size_t j, size_t k) { return (k * (ny - 1) + j) * (nx - 1) + i; };
  SkinMesh m;
  static const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                   {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  static const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                   {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (size_t k = 0; k + 1 < nz; ++k)
    for (size_t j = 0; j + 1 < ny; ++j)
      for (size_t i = 0; i + 1 < nx; ++i) {
        double v[8];
        glm::dvec3 pos[8];
        int inside = 0;
        for (int c = 0; c < 8; ++c) {
          const size_t ii = i + size_t(corner[c][0]), jj = j + size_t(corner[c][1]), kk = k + size_t(corner[c][2]);
          v[c] = f[at(ii, jj, kk)];
          pos[c] = {xs[ii], ys[jj], zs[kk]};
          if (v[c] < 0) ++inside;
        }
        if (inside == 0 || inside == 8) continue;
        glm::dvec3 sum(0.0);
        int n = 0;
        for (const auto& e : edges) {
          const double a = v[e[0]], b = v[e[1]];
          if ((a < 0) == (b < 0)) continue;
          const double t = a / (a - b);
          sum += pos[e[0]] + (pos[e[1]] - pos[e[0]]) * t;
          ++n;
        }
        cellVertex[cell(i, j, k)] = int(m.positions.size());
        m.positions.push_back(sum / double(n));
      }
  // Quads across every grid edge with a sign change, wound so the outside (field > 0) is in front.
  auto quad = [&](int a, int b, int c, int d, bool flip) {
    if (a < 0 || b < 0 || c < 0 || d < 0) return;
    if (flip) std::swap(b, d);
    const glm::dvec3 &pa = m.positions[size_t(a)], &pb = m.positions[size_t(b)], &pc = m.positions[size_t(c)],
                     &pd = m.positions[size_t(d)];
    if (glm::length(pa - pc) <= glm::length(pb - pd)) {
      m.triangles.insert(m.triangles.end(),
                         {uint32_t(a), uint32_t(b), uint32_t(c), uint32_t(a), uint32_t(c), uint32_t(d)});
    } else {
      m.triangles.insert(m.triangles.end(),
                         {uint32_t(a), uint32_t(b), uint32_t(d), uint32_t(b), uint32_t(c), uint32_t(d)});
    }
  };
  for (size_t k = 1; k + 1 < nz; ++k)
    for (size_t j = 1; j + 1 < ny; ++j)
      for (size_t i = 1; i + 1 < nx; ++i) {
        const bool in = f[at(i, j, k)] < 0;
        if (i + 1 < nx && in != (f[at(i + 1, j, k)] < 0))  // x edge: cells around it in y, z
          quad(cellVertex[cell(i, j - 1, k - 1)], cellVertex[cell(i, j, k - 1)], cellVertex[cell(i, j, k)],
               cellVertex[cell(i, j - 1, k)], !in);
        if (j + 1 < ny && in != (f[at(i, j + 1, k)] < 0))  // y edge: cells around it in z, x
          quad(cellVertex[cell(i - 1, j, k - 1)], cellVertex[cell(i - 1, j, k)], cellVertex[cell(i, j, k)],
               cellVertex[cell(i, j, k - 1)], !in);
        if (k + 1 < nz && in != (f[at(i, j, k + 1)] < 0))  // z edge: cells around it in x, y
          quad(cellVertex[cell(i - 1, j - 1, k)], cellVertex[cell(i, j - 1, k)], cellVertex[cell(i, j, k)],
               cellVertex[cell(i - 1, j, k)], !in);
      }
  // Pull vertices onto the implicit surface and take its gradient as the (smooth) normal.
  m.normals.resize(m.positions.size());
  for (size_t v = 0; v < m.positions.size(); ++v) {
    glm::dvec3 x = m.positions[v];
    for (int it = 0; it < 3; ++it) {
      const glm::dvec3 g = body.gradient(x);
      const double g2 = glm::dot(g, g);
      if (g2 < 1e-12) break;
      const glm::dvec3 step = body.field(x) * g / g2;
      if (glm::length(step) > coarse) break;
      x -= step;
    }
    x.y = std::max(x.y, 0.0);  // soles exactly on the ground, never below
    m.positions[v] = x;
    glm::dvec3 g = body.gradient(x);
    m.normals[v] = glm::length(g) > 1e-12 ? glm::normalize(g) : glm::dvec3(0, 1, 0);
  }
  // Positions are written with 0.1 mm resolution: round now, weld vertices that land on the same
  // point, and drop triangles that become degenerate, so readers see no zero-area faces.
  {
    std::map<std::tuple<long, long, long>, uint32_t> seen;
    std::vector<uint32_t> remap(m.positions.size());
    SkinMesh w;
    for (size_t v = 0; v < m.positions.size(); ++v) {
      const glm::dvec3 q = glm::round(m.positions[v] * 10000.0);
      const auto key = std::make_tuple(long(q.x), long(q.y), long(q.z));
      auto it = seen.find(key);
      if (it != seen.end()) {
        remap[v] = it->second;
        continue;
      }
      remap[v] = uint32_t(w.positions.size());
      seen.emplace(key, remap[v]);
      w.positions.push_back(q / 10000.0);
      w.normals.push_back(m.normals[v]);
    }
    for (size_t t = 0; t + 2 < m.triangles.size(); t += 3) {
      const uint32_t a = remap[m.triangles[t]], b = remap[m.triangles[t + 1]], c = remap[m.triangles[t + 2]];
      if (a == b || b == c || a == c) continue;
      const glm::dvec3 &pa = w.positions[a], &pb = w.positions[b], &pc = w.positions[c];
      const double size2 =
          std::max({glm::dot(pb - pa, pb - pa), glm::dot(pc - pa, pc - pa), glm::dot(pc - pb, pc - pb)});
      if (!(glm::length(glm::cross(pb - pa, pc - pa)) > 1e-6 * size2)) continue;
      w.triangles.insert(w.triangles.end(), {a, b, c});
    }
    // Drop vertices no triangle uses any more.
    std::vector<int> used(w.positions.size(), -1);
    SkinMesh u;
    for (uint32_t& i : w.triangles) {
      if (used[i] < 0) {
        used[i] = int(u.positions.size());
        u.positions.push_back(w.positions[i]);
        u.normals.push_back(w.normals[i]);
      }
      i = uint32_t(used[i]);
    }
    u.triangles = w.triangles;
    m = u;
  }
  // Each triangle faces the way the surface normal points (outwards).
  for (size_t t = 0; t + 2 < m.triangles.size(); t += 3) {
    const glm::dvec3 &a = m.positions[m.triangles[t]], &b = m.positions[m.triangles[t + 1]],
                     &c = m.positions[m.triangles[t + 2]];
    const glm::dvec3 n = glm::cross(b - a, c - a);
    if (glm::dot(n, m.normals[m.triangles[t]] + m.normals[m.triangles[t + 1]] + m.normals[m.triangles[t + 2]]) < 0)
      std::swap(m.triangles[t + 1], m.triangles[t + 2]);
  }
  // Weights: every part near the vertex (relative to the nearest) that may blend with it.
  const auto& parts = body.parts();
  m.influences.resize(m.positions.size());
  std::vector<double> d(parts.size());
  for (size_t v = 0; v < m.positions.size(); ++v) {
    size_t owner = 0;
    for (size_t i = 0; i < parts.size(); ++i) {
      d[i] = partDistance(parts[i], m.positions[v]);
      if (d[i] < d[owner]) owner = i;
    }
    std::map<int, double> perJoint;
    for (size_t i = 0; i < parts.size(); ++i) {
      if (i != owner && !body.adjacent(owner, i)) continue;
      const double sigma = std::max(0.004, 1.1 * std::min(parts[i].blend, parts[owner].blend));
      const double x = (d[i] - d[owner]) / sigma;
      const double w = std::exp(-x * x);
      if (w < 0.01) continue;
      perJoint[parts[i].joint] = std::max(perJoint[parts[i].joint], w);
    }
    std::vector<Influence> inf;
    for (const auto& [j, w] : perJoint) inf.push_back({j, w});
    std::stable_sort(inf.begin(), inf.end(),
                     [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
    if (inf.size() > 4) inf.resize(4);
    double sum = 0.0;
    for (const auto& i : inf) sum += i.weight;
    for (auto& i : inf) i.weight /= sum;
    m.influences[v] = quantiseSkinWeights(inf);
  }
  return m;
}

}  // namespace hanim::samples
