#include "samples/generator/segment_shapes.h"

#include "samples/generator/sample_x3d.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hanim::samples {

namespace {

const std::string kIndent = "                ";

std::string appearance(const char* def, const glm::dvec3& colour, bool first) {
  std::ostringstream o;
  o << kIndent << "  <Appearance>\n" << kIndent << "    ";
  auto fmt = [](const glm::dvec3& c) {
    return formatNumber(c.x, 3) + " " + formatNumber(c.y, 3) + " " + formatNumber(c.z, 3);
  };
  if (first)
    o << "<Material DEF='" << def << "' diffuseColor='" << fmt(colour)
      << "' specularColor='0.15 0.15 0.15' shininess='0.2'/>\n";
  else
    o << "<Material USE='" << def << "'/>\n";
  o << kIndent << "  </Appearance>\n";
  return o.str();
}

std::string v3(const glm::dvec3& v) {
  return formatNumber(v.x, 4) + " " + formatNumber(v.y, 4) + " " + formatNumber(v.z, 4);
}

// A closed tapered capsule from a (radius ra) to b (radius rb), flattened by `flat` across the
// body's Z axis (depth), as an IndexedFaceSet with per-vertex normals (smooth shading).
std::string capsule(const glm::dvec3& a, const glm::dvec3& b, double ra, double rb, double flatZ) {
  const int around = 16, rings = 4;
  const glm::dvec3 axis = glm::normalize(b - a);
  glm::dvec3 u = glm::normalize(glm::cross(axis, std::fabs(axis.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0)));
  glm::dvec3 w = glm::cross(axis, u);
  std::vector<glm::dvec3> pts, nor;
  // Rings: a hemisphere at a (pointing -axis), a hemisphere at b (pointing +axis).
  for (int end = 0; end < 2; ++end) {
    for (int r = 0; r <= rings; ++r) {
      const double phi =
          (end == 0 ? -1.0 : 1.0) * M_PI / 2.0 * (end == 0 ? double(rings - r) / rings : double(r) / rings);
      const double rad = end == 0 ? ra : rb;
      const glm::dvec3 c = end == 0 ? a : b;
      for (int k = 0; k < around; ++k) {
        const double t = 2.0 * M_PI * k / around;
        glm::dvec3 dir = std::cos(phi) * (std::cos(t) * u + std::sin(t) * w) + std::sin(phi) * axis;
        glm::dvec3 p = c + dir * rad;
        p.z = c.z + (p.z - c.z) * flatZ;
        pts.push_back(p);
        glm::dvec3 n = dir;
        n.z /= flatZ;
        nor.push_back(glm::normalize(n));
      }
    }
  }
  std::ostringstream o;
  o << kIndent << "  <IndexedFaceSet solid='true' coordIndex='";
  const int ringCount = 2 * (rings + 1);
  bool firstFace = true;
  for (int r = 0; r + 1 < ringCount; ++r)
    for (int k = 0; k < around; ++k) {
      const int k1 = (k + 1) % around;
      const int i0 = r * around + k, i1 = r * around + k1, i2 = (r + 1) * around + k1, i3 = (r + 1) * around + k;
      o << (firstFace ? "" : " ") << i0 << " " << i1 << " " << i2 << " " << i3 << " -1";
      firstFace = false;
    }
  o << "'>\n" << kIndent << "    <Coordinate point='";
  for (size_t i = 0; i < pts.size(); ++i) o << (i ? ", " : "") << v3(pts[i]);
  o << "'/>\n" << kIndent << "    <Normal vector='";
  for (size_t i = 0; i < nor.size(); ++i)
    o << (i ? ", " : "") << formatNumber(nor[i].x, 3) << " " << formatNumber(nor[i].y, 3) << " "
      << formatNumber(nor[i].z, 3);
  o << "'/>\n" << kIndent << "  </IndexedFaceSet>\n";
  return o.str();
}

}  // namespace

std::map<int, std::string> buildSegmentShapes(const std::vector<JointDef>& joints, const BodyProportions& p) {
  const double H = p.height;
  std::map<int, std::string> out;
  auto idx = [&](const std::string& n) {
    int j = findJoint(joints, n);
    if (j < 0) throw std::logic_error("segments: no joint " + n);
    return j;
  };
  auto c = [&](const std::string& n) { return joints[size_t(idx(n))].center; };
  const glm::dvec3 skin{0.87, 0.68, 0.56}, shirt{0.20, 0.36, 0.62}, trousers{0.25, 0.26, 0.30}, shoes{0.12, 0.10, 0.09};
  bool firstSkin = true, firstShirt = true, firstTrousers = true, firstShoes = true;
  auto material = [&](const glm::dvec3& colour) {
    if (colour == skin) {
      bool f = firstSkin;
      firstSkin = false;
      return appearance("SkinColour", skin, f);
    }
    if (colour == shirt) {
      bool f = firstShirt;
      firstShirt = false;
      return appearance("ShirtColour", shirt, f);
    }
    if (colour == trousers) {
      bool f = firstTrousers;
      firstTrousers = false;
      return appearance("TrouserColour", trousers, f);
    }
    bool f = firstShoes;
    firstShoes = false;
    return appearance("ShoeColour", shoes, f);
  };
  // A capsule between two points given in humanoid coordinates, relative to joint `j`.
  auto capsuleShape = [&](const std::string& joint, glm::dvec3 a, glm::dvec3 b, double ra, double rb, double flat,
                          const glm::dvec3& colour) {
    const glm::dvec3 o = c(joint);
    std::string s =
        kIndent + "<Shape>\n" + material(colour) + capsule(a - o, b - o, ra, rb, flat) + kIndent + "</Shape>\n";
    out[idx(joint)] = s;
  };
  // A primitive in a nested Transform (offset from the joint centre, optional scale).
  auto primitive = [&](const std::string& joint, const glm::dvec3& at, const glm::dvec3& scale,
                       const std::string& geometry, const glm::dvec3& colour) {
    const glm::dvec3 off = at - c(joint);
    std::ostringstream o;
    o << kIndent << "<Transform translation='" << v3(off) << "' scale='" << v3(scale) << "'>\n";
    o << kIndent << "  <Shape>\n";
    std::string m = material(colour);
    // Re-indent the appearance by two spaces inside the nested Transform.
    std::string line;
    std::istringstream in(m);
    while (std::getline(in, line)) o << "  " << line << "\n";
    o << kIndent << "    " << geometry << "\n" << kIndent << "  </Shape>\n" << kIndent << "</Transform>\n";
    out[idx(joint)] = o.str();
  };
  const double hipY = p.hipHeight * H;
  primitive("humanoid_root", {0, hipY + 0.01 * H, -0.01 * H}, {1.0, 0.55, 0.7},
            "<Sphere radius='" + formatNumber(0.06 * H, 4) + "'/>", trousers);
  // Pelvis: a capsule across the hips; trunk: a capsule from the waist to below the chin, both
  // flattened front to back.
  const double pelvisR = 0.060 * H;
  capsuleShape("sacroiliac", {-(p.hipsHalfWidth * H - pelvisR), hipY + 0.025 * H, -0.010 * H},
               {p.hipsHalfWidth * H - pelvisR, hipY + 0.025 * H, -0.010 * H}, pelvisR, pelvisR, 0.75, trousers);
  const double chestR = p.chestHalfWidth * H * 0.9;
  capsuleShape("vl5", {0, c("vl5").y + 0.02 * H, -0.012 * H}, {0, p.shoulderHeight * H - 0.045 * H, -0.012 * H},
               p.waistHalfWidth * H, chestR, 0.62, shirt);
  // Neck and head as one tapered capsule whose top is the stature exactly.
  const double headR = p.headRadius * H * 1.08;
  capsuleShape("skullbase", {0, p.shoulderHeight * H + 0.02 * H, -0.012 * H}, {0, H - headR, 0.004 * H}, 0.030 * H,
               headR, 1.0, skin);
  for (int side = 0; side < 2; ++side) {
    const std::string s = side == 0 ? "l_" : "r_";
    capsuleShape(s + "hip", c(s + "hip"), c(s + "knee"), p.thighRadius * H, p.calfRadius * 1.1 * H, 1.0, trousers);
    capsuleShape(s + "knee", c(s + "knee"), c(s + "talocrural"), p.calfRadius * H, p.ankleRadius * H, 1.0, trousers);
    const SolePoints sole = solePoints(p, side == 0);
    const double footH = 0.045 * H / 1.65;
    primitive(s + "talocrural", glm::dvec3(sole.heel.x, footH / 2, 0.5 * (sole.heel.z + sole.ball.z) - 0.01 * H),
              {1, 1, 1}, "<Box size='" + v3({0.085 * H / 1.65, footH, sole.ball.z - sole.heel.z + 0.03 * H}) + "'/>",
              shoes);
    primitive(s + "metatarsophalangeal_2",
              glm::dvec3(sole.ball.x, 0.014 * H / 1.65, 0.5 * (sole.ball.z + sole.toe.z) + 0.005 * H), {1, 1, 1},
              "<Box size='" + v3({0.08 * H / 1.65, 0.028 * H / 1.65, sole.toe.z - sole.ball.z}) + "'/>", shoes);
    capsuleShape(s + "shoulder", c(s + "shoulder"), c(s + "elbow"), p.upperArmRadius * H, p.upperArmRadius * 0.85 * H,
                 1.0, shirt);
    capsuleShape(s + "elbow", c(s + "elbow"), c(s + "radiocarpal"), p.forearmRadius * H, p.wristRadius * H, 1.0, skin);
    const glm::dvec3 w = c(s + "radiocarpal");
    primitive(s + "radiocarpal", w + glm::dvec3(0, -0.05 * H, 0.004 * H), {1, 1, 1},
              "<Box size='" + v3(glm::dvec3(0.016, 0.095, 0.05) * H) + "'/>", skin);
  }
  return out;
}

}  // namespace hanim::samples
