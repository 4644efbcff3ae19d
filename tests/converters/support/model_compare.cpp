#include "tests/converters/support/model_compare.h"

#include <gtest/gtest.h>

#include "core/clip.h"

#include <cmath>

namespace hanim::test {

namespace {

void near3(const glm::vec3& a, const glm::vec3& b, double tol, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

void nearTransform(const Transform& a, const Transform& b, double tol, const std::string& what) {
  near3(a.translation, b.translation, tol, what + " translation");
  near3(a.scale, b.scale, tol, what + " scale");
  const float sign = glm::dot(a.rotation, b.rotation) < 0 ? -1.0f : 1.0f;
  const glm::quat q = b.rotation * sign;
  EXPECT_NEAR(a.rotation.w, q.w, tol) << what << " rotation";
  EXPECT_NEAR(a.rotation.x, q.x, tol) << what << " rotation";
  EXPECT_NEAR(a.rotation.y, q.y, tol) << what << " rotation";
  EXPECT_NEAR(a.rotation.z, q.z, tol) << what << " rotation";
}

void sameGeometry(const Geometry& a, const Geometry& b, double tol, const std::string& what) {
  ASSERT_EQ(a.positions.size(), b.positions.size()) << what;
  ASSERT_EQ(a.normals.size(), b.normals.size()) << what;
  ASSERT_EQ(a.uvs.size(), b.uvs.size()) << what;
  ASSERT_EQ(a.colours.size(), b.colours.size()) << what;
  int reported = 0;  // a handful of mismatches say enough
  for (size_t i = 0; i < a.positions.size() && reported < 5; ++i) {
    const bool same = glm::length(a.positions[i] - b.positions[i]) <= tol &&
                      (a.normals.empty() || glm::length(a.normals[i] - b.normals[i]) <= 10 * tol);
    if (!same) {
      ++reported;
      near3(a.positions[i], b.positions[i], tol, what + " vertex " + std::to_string(i));
      if (!a.normals.empty()) near3(a.normals[i], b.normals[i], 10 * tol, what + " normal " + std::to_string(i));
    }
  }
  for (size_t s = 0; s < a.uvs.size(); ++s) {
    ASSERT_EQ(a.uvs[s].size(), b.uvs[s].size()) << what;
    for (size_t i = 0; i < a.uvs[s].size(); ++i)
      if (glm::length(a.uvs[s][i] - b.uvs[s][i]) > tol) {
        ADD_FAILURE() << what << " uv " << i;
        break;
      }
  }
}

void sameAssignments(const std::vector<BoneAssignment>& a, const std::vector<BoneAssignment>& b, double tol,
                     const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].vertex, b[i].vertex) << what << " " << i;
    ASSERT_EQ(a[i].bone, b[i].bone) << what << " " << i;
    ASSERT_NEAR(a[i].weight, b[i].weight, tol) << what << " " << i;
  }
}

}  // namespace

void expectSameModel(const x3d::Conversion& a, const x3d::Conversion& b, double tol, bool compareClips) {
  const auto& ba = a.skeleton.skeleton.bones;
  const auto& bb = b.skeleton.skeleton.bones;
  ASSERT_EQ(ba.size(), bb.size());
  for (size_t i = 0; i < ba.size(); ++i) {
    EXPECT_EQ(ba[i].name, bb[i].name);
    EXPECT_EQ(ba[i].parent, bb[i].parent) << ba[i].name;
    nearTransform(ba[i].bind, bb[i].bind, tol, "bone " + ba[i].name);
  }
  if (compareClips) {
    ASSERT_EQ(a.skeleton.clips.size(), b.skeleton.clips.size());
  }
  for (size_t c = 0; compareClips && c < a.skeleton.clips.size(); ++c) {
    const Clip& ca = a.skeleton.clips[c];
    const Clip& cb = b.skeleton.clips[c];
    EXPECT_EQ(ca.name, cb.name);
    EXPECT_NEAR(ca.length, cb.length, tol) << ca.name;
    ASSERT_EQ(ca.tracks.size(), cb.tracks.size()) << ca.name;
    for (size_t t = 0; t < ca.tracks.size(); ++t) {
      const Track& ta = ca.tracks[t];
      const Track& tb = cb.tracks[t];
      EXPECT_EQ(ta.bone, tb.bone);
      // Sampled (slerp) at every key time of either: a value that crosses the converter's
      // rotation-step threshold by a float's rounding gets extra keys on one side only, on the
      // same curve.
      std::vector<float> times;
      for (const Key& k : ta.keys) times.push_back(k.time);
      for (const Key& k : tb.keys) times.push_back(k.time);
      for (float time : times) {
        nearTransform(sampleTrack(ta, time, true), sampleTrack(tb, time, true), tol,
                      ca.name + " " + ta.bone + " at " + std::to_string(time));
        if (::testing::Test::HasFailure()) return;
      }
    }
  }
  sameGeometry(a.mesh.shared, b.mesh.shared, tol, "shared geometry");
  sameAssignments(a.mesh.sharedAssignments, b.mesh.sharedAssignments, tol, "shared assignments");
  ASSERT_EQ(a.mesh.submeshes.size(), b.mesh.submeshes.size());
  for (size_t s = 0; s < a.mesh.submeshes.size(); ++s) {
    const SubMesh& sa = a.mesh.submeshes[s];
    const SubMesh& sb = b.mesh.submeshes[s];
    const std::string what = "submesh " + std::to_string(s);
    EXPECT_EQ(sa.material, sb.material) << what;
    EXPECT_EQ(sa.indices, sb.indices) << what;
    sameGeometry(sa.geometry, sb.geometry, tol, what);
    sameAssignments(sa.assignments, sb.assignments, tol, what);
  }
  EXPECT_EQ(a.summary.vertices, b.summary.vertices);
  EXPECT_EQ(a.summary.triangles, b.summary.triangles);
}

std::map<std::string, int> ruleCounts(const Diagnostics& d) {
  std::map<std::string, int> m;
  for (const Diagnostic& x : d.items) ++m[x.rule];
  return m;
}

}  // namespace hanim::test
