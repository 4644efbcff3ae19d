// The sample humanoids read back from the committed X3D files (pha-spec R3.1-R3.5,
// hanim.md §5): sizes, weights, and how the skin holds up when joints bend 90 degrees, skinned
// with core::skin (OGRE's linear blend skinning), not with generator code.
#include "core/hanim_tables.h"
#include "core/mesh.h"
#include "tests/samples/sample_x3d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hanim::test {
namespace {

const std::string kHumanoids = std::string(HANIM_SOURCE_DIR) + "/samples/humanoids/";

TEST(SampleHumanoids, JointsFollowTheStandardAtTheirLoa) {
  for (auto [file, loa, count] : {std::tuple{"Mira.x3d", 2, 71u}, std::tuple{"Tomas.x3d", 1, 18u}}) {
    SCOPED_TRACE(file);
    const SampleFile f = readSample(kHumanoids + file);
    ASSERT_EQ(f.joints.size(), count);
    for (const auto& j : f.joints) {
      EXPECT_EQ(j.def, "hanim_" + j.name) << "R3.4";
      EXPECT_EQ(expectedParent(j.name, loa).value_or("?"), j.parent < 0 ? "" : f.joints[size_t(j.parent)].name)
          << j.name;
      EXPECT_GE(j.center.y, 0.0);
      // R3.1: +X is the humanoid's left.
      if (j.name.rfind("l_", 0) == 0) {
        EXPECT_GT(j.center.x, 0.0) << j.name;
      }
      if (j.name.rfind("r_", 0) == 0) {
        EXPECT_LT(j.center.x, 0.0) << j.name;
      }
    }
    // Sites for the head top, hands and feet.
    EXPECT_TRUE(f.sites.count("skull_vertex_pt"));
    EXPECT_NEAR(f.sites.at("skull_vertex_pt").y, loa == 2 ? 1.65 : 1.85, 1e-4);
    for (const char* s : {"l_", "r_"}) {
      EXPECT_TRUE(f.sites.count(std::string(s) + "calcaneus_posterior_pt"));
      EXPECT_TRUE(f.sites.count(std::string(s) + (loa == 2 ? "carpal_distal_phalanx_3_tip" : "ulnar_styloid_pt")));
    }
  }
}

TEST(SampleHumanoids, MiraHasOneSkinWithWeightsSummingToOne) {
  const SampleFile f = readSample(kHumanoids + "Mira.x3d");
  const size_t n = f.skinPoints.size();
  EXPECT_GE(n, 3000u);
  EXPECT_LE(n, 21000u);
  std::vector<double> sum(n, 0.0);
  std::vector<int> influences(n, 0);
  for (const auto& j : f.joints) {
    ASSERT_EQ(j.skinIndex.size(), j.skinWeight.size()) << j.name << ": one weight per index (hanim.md §5)";
    for (size_t i = 0; i < j.skinIndex.size(); ++i) {
      ASSERT_GE(j.skinIndex[i], 0);
      ASSERT_LT(size_t(j.skinIndex[i]), n);
      EXPECT_GT(j.skinWeight[i], 0.0);
      sum[size_t(j.skinIndex[i])] += j.skinWeight[i];
      ++influences[size_t(j.skinIndex[i])];
    }
  }
  for (size_t v = 0; v < n; ++v) {
    ASSERT_NEAR(sum[v], 1.0, 1e-9) << "vertex " << v;
    ASSERT_GE(influences[v], 1);
    ASSERT_LE(influences[v], 4) << "OGRE keeps 4 influences";
  }
  // R3.1/R3.2: 1.65 m tall, soles on the ground.
  double lo = 1e9, hi = -1e9;
  for (const auto& p : f.skinPoints) lo = std::min(lo, p.y), hi = std::max(hi, p.y);
  EXPECT_NEAR(hi, 1.65, 0.01);
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(lo, 0.003);
}

// Skins the rest mesh with one joint turned, and measures the skin around that joint: the
// vertices that were within `radius` of the joint centre should keep their distance from it
// (a collapsing joint pulls them in towards the centre).
struct BendResult {
  double minRatio;   // smallest distance after / before, over the region
  double meanRatio;  // mean distance after / mean distance before
};
BendResult bend(const SampleFile& f, const std::string& joint, const glm::dquat& q, double radius) {
  const Skeleton skel = f.skeleton();
  Geometry g;
  for (const auto& p : f.skinPoints) g.positions.push_back(glm::vec3(p));
  std::vector<BoneAssignment> a;
  for (size_t j = 0; j < f.joints.size(); ++j)
    for (size_t i = 0; i < f.joints[j].skinIndex.size(); ++i)
      a.push_back({uint32_t(f.joints[j].skinIndex[i]), uint16_t(j), float(f.joints[j].skinWeight[i])});
  std::vector<Transform> local = skel.bindLocal();
  const int ji = f.find(joint);
  local[size_t(ji)].rotation = glm::quat(q);
  const auto posed = skin(g, a, skel.bindModel(), skel.toModel(local));
  const glm::dvec3 c = f.joints[size_t(ji)].center;  // the joint's own centre does not move
  double minRatio = 1e9, before = 0, after = 0;
  int count = 0;
  for (size_t v = 0; v < f.skinPoints.size(); ++v) {
    const double d0 = glm::length(f.skinPoints[v] - c);
    if (d0 > radius) continue;
    const double d1 = glm::length(glm::dvec3(posed.positions[v]) - c);
    minRatio = std::min(minRatio, d1 / d0);
    before += d0;
    after += d1;
    ++count;
  }
  EXPECT_GT(count, 50) << joint;
  return {minRatio, after / before};
}

TEST(SampleHumanoids, MiraKeepsVolumeWhenHipsKneesAndShouldersBendNinetyDegrees) {
  const SampleFile f = readSample(kHumanoids + "Mira.x3d");
  struct Case {
    const char* joint;
    glm::dquat q;
    double radius;
  };
  const double a = M_PI / 2;
  const Case cases[] = {{"l_knee", glm::angleAxis(a, glm::dvec3(1, 0, 0)), 0.08},
                        {"l_hip", glm::angleAxis(-a, glm::dvec3(1, 0, 0)), 0.11},
                        {"l_shoulder", glm::angleAxis(a, glm::dvec3(0, 0, 1)), 0.08},
                        {"l_shoulder", glm::angleAxis(-a, glm::dvec3(1, 0, 0)), 0.08},
                        {"l_elbow", glm::angleAxis(-a, glm::dvec3(1, 0, 0)), 0.06}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.joint);
    const BendResult r = bend(f, c.joint, c.q, c.radius);
    // A collapsed joint pinches the inside of the bend onto the joint centre (ratio -> 0) and
    // thins the whole region. Rigid parts keep ratio 1; linear blend skinning with equal weights
    // on both sides of a 90 degree bend puts a vertex at the mean of its two rigid positions,
    // cos(45°) = 0.71 of its distance, so a smooth blend band gives a mean a little above
    // 1 - 0.29 * (share of the region in the band); with about half of the region in the band
    // that is ~0.85. Thresholds: no vertex nearer than half its rest distance, mean above 0.8.
    std::printf("  %s bent 90 degrees: min distance ratio %.3f, mean %.3f\n", c.joint, r.minRatio, r.meanRatio);
    EXPECT_GT(r.minRatio, 0.5);
    EXPECT_GT(r.meanRatio, 0.8);
  }
}

}  // namespace
}  // namespace hanim::test
