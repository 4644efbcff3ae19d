// x3d2ogre on small hand-written X3D files, one feature each, with expectations worked out by hand
// (the arithmetic is in the comments). The library entry point convertX3d() is used, so the
// numbers come from the skeleton and mesh as read back from the stylesheets' OGRE XML.
#include "converters/x3d2ogre/conversion.h"
#include "core/clip.h"
#include "core/quaternion.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>

using namespace hanim;
using namespace hanim::x3d;
using namespace hanim::test;

namespace {

std::string doc(const std::string& scene, const std::string& version = "4.0") {
  return "<?xml version='1.0' encoding='UTF-8'?>\n<X3D profile='Immersive' version='" + version + "'>\n<Scene>\n" +
         scene + "\n</Scene>\n</X3D>\n";
}

struct Converted {
  TempDir dir;
  Conversion c;
  Diagnostics d;
};

std::unique_ptr<Converted> convert(const std::string& text, ConvertOptions opt = {},
                                   const std::string& name = "t.x3d") {
  auto r = std::make_unique<Converted>();
  const std::string path = r->dir.file(name);
  writeText(path, text);
  r->c = convertX3d(path, opt, r->d);
  return r;
}

glm::dvec3 bindPos(const SkeletonFile& f, const std::string& bone) {
  const int i = f.skeleton.find(bone);
  EXPECT_GE(i, 0) << bone;
  if (i < 0) return glm::dvec3(NAN);
  return glm::dvec3(f.skeleton.bindModel()[size_t(i)].translation);
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-6) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

bool hasRule(const Diagnostics& d, const std::string& rule, Severity s) {
  for (const auto& i : d.items)
    if (i.rule == rule && i.severity == s) return true;
  return false;
}

const Clip* clip(const SkeletonFile& f, const std::string& name) {
  for (const Clip& c : f.clips)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace

// hanim.md §4.1/§4.5: pivots are G_j * c_j with G = H * M_root * ... ; H = T(0 1 0) S(2).
TEST(X3d2OgreFeatures, HumanoidScaleRestRotationAndTranslationOffsets) {
  auto r = convert(doc(R"(<HAnimHumanoid name='t' translation='0 1 0' scale='2 2 2'>
  <HAnimJoint containerField='skeleton' name='humanoid_root' center='0 1 0'>
    <HAnimJoint name='sacroiliac' center='0 1.5 0' rotation='0 0 1 1.5707963267948966'>
      <HAnimJoint name='l_hip' center='0 2 0'/>
    </HAnimJoint>
    <HAnimJoint name='vl5' translation='0.5 0 0'/>
  </HAnimJoint>
</HAnimHumanoid>)"));
  const SkeletonFile& f = r->c.skeleton;
  ASSERT_EQ(f.skeleton.bones.size(), 4u);
  // root: H * (0,1,0) = (0, 1 + 2*1, 0)
  expectNear(bindPos(f, "humanoid_root"), {0, 3, 0});
  // sacroiliac: M_A c_A = c_A, so H * (0,1.5,0) = (0, 1 + 3, 0)
  expectNear(bindPos(f, "sacroiliac"), {0, 4, 0});
  // l_hip: M_A c_B = c_A + Rz90 (c_B - c_A) = (0,1.5,0) + Rz90 (0,0.5,0) = (-0.5, 1.5, 0); H -> (-1, 4, 0)
  expectNear(bindPos(f, "l_hip"), {-1, 4, 0});
  // vl5: offset in translation, centre 0: H * T(0.5,0,0) * 0 = H * (0.5,0,0) = (1, 1, 0)
  expectNear(bindPos(f, "vl5"), {1, 1, 0});
  // The rest rotation is the bind rotation: Rz(90°) in model space. The humanoid's uniform scale is
  // baked into the translations (docs/x3d2ogre.md "Humanoid scale"): no bone carries a scale.
  const Transform sac = f.skeleton.bindModel()[size_t(f.skeleton.find("sacroiliac"))];
  EXPECT_NEAR(angleBetween(glm::dquat(sac.rotation), quatFromAxisAngle(glm::dvec3(0, 0, 1), M_PI / 2)), 0.0, 1e-6);
  for (const Bone& b : f.skeleton.bones) expectNear(glm::dvec3(b.bind.scale), {1, 1, 1});
  // l_hip's local translation: (c_B - c_A) = (0, 0.5, 0) in sacroiliac's frame, times 2.
  expectNear(glm::dvec3(f.skeleton.bones[size_t(f.skeleton.find("l_hip"))].bind.translation), {0, 1, 0});
}

// A non-uniform humanoid scale cannot be moved past rotations: the top-level bone keeps it.
TEST(X3d2OgreFeatures, NonUniformHumanoidScaleStaysOnTheRootBone) {
  auto r = convert(doc(R"(<HAnimHumanoid name='t' scale='1 2 1'>
  <HAnimJoint containerField='skeleton' name='humanoid_root' center='0 1 0'>
    <HAnimJoint name='sacroiliac' center='0 1.5 0'/>
  </HAnimJoint>
</HAnimHumanoid>)"));
  const SkeletonFile& f = r->c.skeleton;
  expectNear(glm::dvec3(f.skeleton.bones[size_t(f.skeleton.find("humanoid_root"))].bind.scale), {1, 2, 1});
  expectNear(bindPos(f, "sacroiliac"), {0, 3, 0});  // (0, 1.5, 0) scaled by 2 in y
}

// Rotation (keys 0, 1) and translation (keys 0, .5, 1) of one joint merge to common times; long
// rotation steps get extra slerp keys (maxRotationStep 0.1 rad).
TEST(X3d2OgreFeatures, TracksMergeToCommonKeysWithSlerp) {
  auto r = convert(doc(R"(<HAnimHumanoid name='t'>
  <HAnimJoint DEF='J_root' containerField='skeleton' name='humanoid_root' center='0 1 0'/>
</HAnimHumanoid>
<TimeSensor DEF='Turn' cycleInterval='2' loop='true'/>
<OrientationInterpolator DEF='O' key='0 1' keyValue='0 1 0 0 0 2 0 1.5707963267948966'/>
<PositionInterpolator DEF='P' key='0 0.5 1' keyValue='0 0 0 1 0 0 1 0 0'/>
<ROUTE fromNode='Turn' fromField='fraction_changed' toNode='O' toField='set_fraction'/>
<ROUTE fromNode='Turn' fromField='fraction_changed' toNode='P' toField='fraction'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='J_root' toField='set_rotation'/>
<ROUTE fromNode='P' fromField='value' toNode='J_root' toField='translation'/>)"));
  const Clip* c = clip(r->c.skeleton, "Turn");
  ASSERT_NE(c, nullptr);
  EXPECT_FLOAT_EQ(c->length, 2.0f);  // cycleInterval
  ASSERT_EQ(c->tracks.size(), 1u);
  // Times 0, 1, 2 (0.5 * 2 s); each second turns 45° = 0.785 rad -> ceil(0.785 / 0.1) = 8 steps,
  // 7 extra keys per interval: 3 + 14 = 17 keys.
  EXPECT_EQ(c->tracks[0].keys.size(), 17u);
  // At t = 1: half way by slerp = 45° about +Y (the axis (0,2,0) normalised); translation (1,0,0)
  // plus the centre (0,1,0).
  const Transform at1 = sampleTrack(c->tracks[0], 1.0f, true);
  EXPECT_NEAR(angleBetween(glm::dquat(at1.rotation), quatFromAxisAngle(glm::dvec3(0, 1, 0), M_PI / 4)), 0.0, 1e-6);
  expectNear(glm::dvec3(at1.translation), {1, 1, 0});
  // At t = 0.5 (between keys 0 and 1 s): 22.5°, translation (0.5, 1, 0).
  const Transform at05 = sampleTrack(c->tracks[0], 0.5f, true);
  EXPECT_NEAR(angleBetween(glm::dquat(at05.rotation), quatFromAxisAngle(glm::dvec3(0, 1, 0), M_PI / 8)), 0.0, 1e-6);
  expectNear(glm::dvec3(at05.translation), {0.5, 1, 0}, 1e-6);
}

// H-Anim 1.1 humanoid as prototypes: Humanoid.humanoidBody, Joint, Segment with fieldValues; the
// 1.x root name becomes humanoid_root (unless --keep-names).
TEST(X3d2OgreFeatures, ProtoInstanceHumanoid) {
  const std::string protos = R"(
<ProtoDeclare name='Joint'><ProtoInterface>
 <field name='name' type='SFString' accessType='inputOutput' value=''/>
 <field name='center' type='SFVec3f' accessType='inputOutput' value='0 0 0'/>
 <field name='rotation' type='SFRotation' accessType='inputOutput' value='0 0 1 0'/>
 <field name='translation' type='SFVec3f' accessType='inputOutput' value='0 0 0'/>
 <field name='children' type='MFNode' accessType='inputOutput'/>
</ProtoInterface><ProtoBody><Transform><IS><connect nodeField='center' protoField='center'/><connect nodeField='rotation' protoField='rotation'/><connect nodeField='children' protoField='children'/></IS></Transform></ProtoBody></ProtoDeclare>
<ProtoDeclare name='Segment'><ProtoInterface>
 <field name='name' type='SFString' accessType='inputOutput' value=''/>
 <field name='children' type='MFNode' accessType='inputOutput'/>
</ProtoInterface><ProtoBody><Group><IS><connect nodeField='children' protoField='children'/></IS></Group></ProtoBody></ProtoDeclare>
<ProtoDeclare name='Humanoid'><ProtoInterface>
 <field name='name' type='SFString' accessType='inputOutput' value=''/>
 <field name='humanoidBody' type='MFNode' accessType='inputOutput'/>
</ProtoInterface><ProtoBody><Group><IS><connect nodeField='children' protoField='humanoidBody'/></IS></Group></ProtoBody></ProtoDeclare>
<ProtoInstance name='Humanoid' DEF='H'><fieldValue name='name' value='old'/><fieldValue name='humanoidBody'>
 <ProtoInstance name='Joint' DEF='hanim_HumanoidRoot'><fieldValue name='name' value='HumanoidRoot'/><fieldValue name='center' value='0 1 0'/>
  <fieldValue name='children'>
   <ProtoInstance name='Joint' DEF='hanim_l_hip'><fieldValue name='name' value='l_hip'/><fieldValue name='center' value='0.1 0.9 0'/>
    <fieldValue name='children'><ProtoInstance name='Segment'><fieldValue name='name' value='l_thigh'/><fieldValue name='children'>
      <Transform translation='0.1 0.9 0'><Shape><Box size='0.1 0.1 0.1'/></Shape></Transform>
    </fieldValue></ProtoInstance></fieldValue>
   </ProtoInstance>
  </fieldValue>
 </ProtoInstance>
</fieldValue></ProtoInstance>)";
  auto r = convert(doc(protos, "3.0"));
  const SkeletonFile& f = r->c.skeleton;
  ASSERT_EQ(f.skeleton.bones.size(), 2u);
  EXPECT_EQ(f.skeleton.bones[0].name, "humanoid_root");
  EXPECT_TRUE(hasRule(r->d, "name.alias", Severity::Note));
  expectNear(bindPos(f, "humanoid_root"), {0, 1, 0});
  expectNear(glm::dvec3(f.skeleton.bones[1].bind.translation), {0.1, -0.1, 0});  // c_hip - c_root
  // The segment's Box: 24 vertices, 12 triangles, corners at (0.1,0.9,0) +- 0.05, all on l_hip.
  ASSERT_EQ(r->c.mesh.submeshes.size(), 1u);
  const SubMesh& sm = r->c.mesh.submeshes[0];
  EXPECT_EQ(sm.geometry.vertexCount(), 24u);
  EXPECT_EQ(sm.indices.size(), 36u);
  for (const glm::vec3& p : sm.geometry.positions) {
    EXPECT_NEAR(std::abs(p.x - 0.1f), 0.05f, 1e-6f);
    EXPECT_NEAR(std::abs(p.y - 0.9f), 0.05f, 1e-6f);
    EXPECT_NEAR(std::abs(p.z), 0.05f, 1e-6f);
  }
  for (const BoneAssignment& a : sm.assignments) EXPECT_EQ(a.bone, 1u);
  EXPECT_EQ(sm.assignments.size(), 24u);

  ConvertOptions keep;
  keep.keepNames = true;
  auto k = convert(doc(protos, "3.0"), keep);
  EXPECT_EQ(k->c.skeleton.skeleton.bones[0].name, "HumanoidRoot");
}

// DEF/USE: one Shape DEF'd in a segment and USE'd in another joint's segment; the copy follows
// the second joint. Inline of a local file inside a segment; a missing Inline is a warning.
TEST(X3d2OgreFeatures, DefUseAndInline) {
  TempDir dir;
  writeText(dir.file("part.x3d"), doc("<Shape><Box size='1 1 1'/></Shape>"));
  writeText(dir.file("h.x3d"), doc(R"(<HAnimHumanoid name='t'>
  <HAnimJoint containerField='skeleton' name='humanoid_root' center='0 1 0'>
    <HAnimSegment name='sacrum'><Shape DEF='S'><Box size='0.2 0.2 0.2'/></Shape></HAnimSegment>
    <HAnimJoint name='l_hip' center='0.1 0.9 0' rotation='0 0 1 3.141592653589793'>
      <HAnimSegment name='l_thigh'><Shape USE='S'/><Inline url='"part.x3d"'/><Inline url='"missing.x3d"'/></HAnimSegment>
    </HAnimJoint>
  </HAnimJoint>
</HAnimHumanoid>)"));
  Diagnostics d;
  Conversion c = convertX3d(dir.file("h.x3d"), {}, d);
  EXPECT_TRUE(hasRule(d, "x3d.inline", Severity::Warning));
  EXPECT_FALSE(d.hasErrors()) << d.format();
  // One submesh (one default material), 3 boxes of 24 vertices.
  ASSERT_EQ(c.mesh.submeshes.size(), 1u);
  const SubMesh& sm = c.mesh.submeshes[0];
  ASSERT_EQ(sm.geometry.vertexCount(), 72u);
  // Box 1 (sacrum, bone 0): corners +-0.1 at the origin. Box 2 (USE under l_hip, rotated 180° about
  // Z about its centre (0.1,0.9,0)): p -> c + Rz180 (p - c) = (0.2 - x, 1.8 - y, z): corners at
  // (0.2 +- 0.1, 1.8 +- 0.1); bone 1. Box 3 (Inline, size 1) likewise around (0.2, 1.8, 0) +- 0.5.
  for (size_t v = 0; v < 72; ++v) {
    const glm::vec3 p = sm.geometry.positions[v];
    const float half = v < 48 ? 0.1f : 0.5f;
    const glm::vec3 centre = v < 24 ? glm::vec3(0) : glm::vec3(0.2f, 1.8f, 0);
    EXPECT_NEAR(std::abs(p.x - centre.x), half, 1e-5f) << v;
    EXPECT_NEAR(std::abs(p.y - centre.y), half, 1e-5f) << v;
    EXPECT_NEAR(std::abs(p.z - centre.z), half, 1e-5f) << v;
  }
  for (const BoneAssignment& a : sm.assignments) EXPECT_EQ(a.bone, a.vertex < 24 ? 0u : 1u);
}

// Concave polygon (an L of three unit squares, convex='false') -> 4 triangles of total area 3;
// creaseAngle: a cube of 8 points and 6 quads gives 24 vertices at creaseAngle 0 (faceted) and 8
// at creaseAngle 3.14 (smooth).
TEST(X3d2OgreFeatures, ConcavePolygonAndCreaseAngle) {
  auto seg = [](const std::string& geometry) {
    return doc(
        "<HAnimHumanoid name='t'><HAnimJoint containerField='skeleton' name='humanoid_root'><HAnimSegment "
        "name='sacrum'><Shape>" +
        geometry + "</Shape></HAnimSegment></HAnimJoint></HAnimHumanoid>");
  };
  auto l =
      convert(seg("<IndexedFaceSet convex='false' coordIndex='0 1 2 3 4 5 -1'><Coordinate point='0 0 0 2 0 0 2 1 0 1 1 "
                  "0 1 2 0 0 2 0'/></IndexedFaceSet>"));
  const SubMesh& sm = l->c.mesh.submeshes.at(0);
  ASSERT_EQ(sm.indices.size(), 12u);
  double area = 0;
  for (size_t t = 0; t < sm.indices.size(); t += 3) {
    const glm::dvec3 a = sm.geometry.positions[sm.indices[t]], b = sm.geometry.positions[sm.indices[t + 1]],
                     c = sm.geometry.positions[sm.indices[t + 2]];
    const glm::dvec3 n = glm::cross(b - a, c - a);
    EXPECT_GT(n.z, 0) << "counter-clockwise seen from +Z";
    area += glm::length(n) / 2;
  }
  EXPECT_NEAR(area, 3.0, 1e-6);

  const std::string cube = "<Coordinate point='0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1'/></IndexedFaceSet>";
  const std::string faces = "coordIndex='0 3 2 1 -1 4 5 6 7 -1 0 1 5 4 -1 1 2 6 5 -1 2 3 7 6 -1 3 0 4 7 -1'";
  auto flat = convert(seg("<IndexedFaceSet creaseAngle='0' " + faces + ">" + cube));
  auto smooth = convert(seg("<IndexedFaceSet creaseAngle='3.14' " + faces + ">" + cube));
  EXPECT_EQ(flat->c.mesh.submeshes.at(0).geometry.vertexCount(), 24u);
  EXPECT_EQ(smooth->c.mesh.submeshes.at(0).geometry.vertexCount(), 8u);
}

// Primitives in segments, placed by the segment Transform: Sphere radius 0.5 at (0,1,0): every
// vertex 0.5 from it; Cylinder height 2 radius 0.25: y in [-1, 1] + 1.
TEST(X3d2OgreFeatures, Primitives) {
  auto r = convert(doc(
      R"(<HAnimHumanoid name='t'><HAnimJoint containerField='skeleton' name='humanoid_root'><HAnimSegment name='sacrum'>
    <Transform translation='0 1 0'><Shape><Appearance><Material diffuseColor='1 0 0'/></Appearance><Sphere radius='0.5'/></Shape>
    <Shape><Appearance><Material diffuseColor='0 1 0'/></Appearance><Cylinder radius='0.25' height='2'/></Shape></Transform>
  </HAnimSegment></HAnimJoint></HAnimHumanoid>)"));
  ASSERT_EQ(r->c.mesh.submeshes.size(), 2u);  // two materials
  for (const glm::vec3& p : r->c.mesh.submeshes[0].geometry.positions)
    EXPECT_NEAR(glm::length(p - glm::vec3(0, 1, 0)), 0.5f, 1e-5f);
  for (const glm::vec3& p : r->c.mesh.submeshes[1].geometry.positions) {
    EXPECT_GE(p.y, -1e-5f);
    EXPECT_LE(p.y, 2 + 1e-5f);
    EXPECT_LE(std::hypot(p.x, p.z), 0.25f + 1e-5f);
  }
  ASSERT_EQ(r->c.materials.size(), 2u);
  EXPECT_EQ(r->c.materials[0].diffuse, glm::vec3(1, 0, 0));
  EXPECT_EQ(r->c.materials[1].diffuse, glm::vec3(0, 1, 0));
  // X3D defaults: ambient = 0.2 * diffuse, shininess 0.2 * 128.
  EXPECT_FLOAT_EQ(r->c.materials[0].ambient.r, 0.2f);
  EXPECT_FLOAT_EQ(r->c.materials[0].shininess, 25.6f);
  EXPECT_NE(r->c.materialScript.find("material t/material1"), std::string::npos);
}

// TriangleStripSet (stripCount 4 -> 2 triangles) and TriangleFanSet (fanCount 5 -> 3 triangles) in one
// segment: 5 triangles in all, every vertex from the given coordinates (a unit square strip at
// y = 1 and a fan around (0, 2, 0)).
TEST(X3d2OgreFeatures, TriangleStripAndFanSets) {
  auto r = convert(doc(
      R"(<HAnimHumanoid name='t'><HAnimJoint containerField='skeleton' name='humanoid_root'><HAnimSegment name='sacrum'>
    <Shape><TriangleStripSet stripCount='4'><Coordinate point='0 1 0  1 1 0  0 2 0  1 2 0'/></TriangleStripSet></Shape>
    <Shape><TriangleFanSet fanCount='5'><Coordinate point='0 2 0  1 2 0  1 3 0  0 3 0  -1 3 0'/></TriangleFanSet></Shape>
  </HAnimSegment></HAnimJoint></HAnimHumanoid>)"));
  size_t triangles = 0;
  for (const SubMesh& s : r->c.mesh.submeshes) {
    triangles += s.indices.size() / 3;
    for (const glm::vec3& p : s.geometry.positions) {
      EXPECT_GE(p.y, 1.0f - 1e-6f);
      EXPECT_LE(p.y, 3.0f + 1e-6f);
    }
  }
  EXPECT_EQ(triangles, 5u);
}

// Skin: one vertex weighted by 6 joints (0.3 0.25 0.2 0.15 0.06 0.04): OGRE keeps the 4 largest,
// renormalised by their sum 0.9: 0.3333, 0.2778, 0.2222, 0.1667; a warning says so.
TEST(X3d2OgreFeatures, MoreThanFourWeights) {
  std::string joints;
  const char* w[] = {"0.3", "0.25", "0.2", "0.15", "0.06", "0.04"};
  const char* names[] = {"sacroiliac", "l_hip", "r_hip", "vl5", "l_knee", "r_knee"};
  for (int i = 0; i < 6; ++i)
    joints += std::string("<HAnimJoint name='") + names[i] + "' center='0 " + std::to_string(1 + i) +
              " 0' skinCoordIndex='0' skinCoordWeight='" + w[i] + "'/>";
  auto r =
      convert(doc("<HAnimHumanoid name='t'><HAnimJoint containerField='skeleton' name='humanoid_root' "
                  "skinCoordIndex='1 2' skinCoordWeight='1 1'>" +
                  joints +
                  "</HAnimJoint><Coordinate DEF='SC' containerField='skinCoord' point='0 0 0 1 0 0 0 1 0'/>"
                  "<Shape containerField='skin'><IndexedFaceSet coordIndex='0 1 2 -1'><Coordinate "
                  "USE='SC'/></IndexedFaceSet></Shape></HAnimHumanoid>"));
  EXPECT_TRUE(hasRule(r->d, "skin.limit", Severity::Warning)) << r->d.format();
  const SubMesh& sm = r->c.mesh.submeshes.at(0);
  std::vector<float> w0;
  for (const BoneAssignment& a : sm.assignments)
    if (a.vertex == 0) w0.push_back(a.weight);
  ASSERT_EQ(w0.size(), 4u);
  EXPECT_NEAR(w0[0], 0.3 / 0.9, 1e-6);
  EXPECT_NEAR(w0[1], 0.25 / 0.9, 1e-6);
  EXPECT_NEAR(w0[2], 0.2 / 0.9, 1e-6);
  EXPECT_NEAR(w0[3], 0.15 / 0.9, 1e-6);
}

// Non-identity rest rotation on a skinned humanoid: the OGRE bind pose is the skin's binding pose
// (identity joint rotations, BASIC) and every clip carries the rest rotation as a track.
TEST(X3d2OgreFeatures, SkinnedRestRotationBecomesAClipTrack) {
  auto r = convert(doc(R"(<HAnimHumanoid name='t'>
 <HAnimJoint DEF='R' containerField='skeleton' name='humanoid_root' center='0 1 0' skinCoordIndex='0 1 2' skinCoordWeight='1 1 1'>
  <HAnimJoint DEF='K' name='l_knee' center='0 0.5 0' rotation='1 0 0 0.5'/>
 </HAnimJoint>
 <Coordinate DEF='SC' containerField='skinCoord' point='0 0 0 1 0 0 0 1 0'/>
 <Shape containerField='skin'><IndexedFaceSet coordIndex='0 1 2 -1'><Coordinate USE='SC'/></IndexedFaceSet></Shape>
</HAnimHumanoid>
<TimeSensor DEF='T'/><OrientationInterpolator DEF='O' key='0 1' keyValue='0 1 0 0 0 1 0 1'/>
<ROUTE fromNode='T' fromField='fraction_changed' toNode='O' toField='set_fraction'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='R' toField='rotation'/>)"));
  const SkeletonFile& f = r->c.skeleton;
  const int knee = f.skeleton.find("l_knee");
  ASSERT_GE(knee, 0);
  EXPECT_NEAR(angleBetween(glm::dquat(f.skeleton.bones[size_t(knee)].bind.rotation), glm::dquat(1, 0, 0, 0)), 0.0,
              1e-7);
  const Clip* c = clip(f, "T");
  ASSERT_NE(c, nullptr);
  const Track* kt = c->track("l_knee");
  ASSERT_NE(kt, nullptr);
  for (const Key& k : kt->keys)
    EXPECT_NEAR(angleBetween(glm::dquat(k.pose.rotation), quatFromAxisAngle(glm::dvec3(1, 0, 0), 0.5)), 0.0, 1e-6);
}

// HAnimMotion (angle unit: degrees, docs/x3d2ogre.md): 2 frames, 0.5 s apart; channel order per
// joint; HumanoidRoot in the motion matches humanoid_root in the skeleton; IGNORED is skipped.
TEST(X3d2OgreFeatures, HAnimMotionDegreesAndChannelOrder) {
  auto r = convert(doc(R"(<HAnimHumanoid name='t'>
 <HAnimJoint containerField='skeleton' name='humanoid_root' center='0 1 0'><HAnimJoint name='l_hip' center='0.1 0.9 0'/></HAnimJoint>
 <HAnimMotion DEF='M' name='dance' frameDuration='0.5' joints='HumanoidRoot IGNORED l_hip'
   channels='6 Xposition Yposition Zposition Zrotation Xrotation Yrotation 1 Xrotation 2 Yrotation Xrotation'
   values='0 0 0 0 0 0  5  0 0   1 2 3 90 0 0  5  90 90'/>
</HAnimHumanoid>)"));
  const Clip* c = clip(r->c.skeleton, "dance");
  ASSERT_NE(c, nullptr);
  EXPECT_FLOAT_EQ(c->length, 0.5f);  // (2 frames - 1) * 0.5 s
  const Transform root = sampleTrack(*c->track("humanoid_root"), 0.5f, true);
  // frame 1: translation (1,2,3) + centre (0,1,0); rotation Rz(90°)
  expectNear(glm::dvec3(root.translation), {1, 3, 3}, 1e-6);
  EXPECT_NEAR(angleBetween(glm::dquat(root.rotation), quatFromAxisAngle(glm::dvec3(0, 0, 1), M_PI / 2)), 0.0, 1e-6);
  // l_hip: Yrotation 90 then Xrotation 90, in the listed order: Ry(90°) * Rx(90°).
  const Transform hip = sampleTrack(*c->track("l_hip"), 0.5f, true);
  const glm::dquat expect =
      quatFromAxisAngle(glm::dvec3(0, 1, 0), M_PI / 2) * quatFromAxisAngle(glm::dvec3(1, 0, 0), M_PI / 2);
  EXPECT_NEAR(angleBetween(glm::dquat(hip.rotation), expect), 0.0, 1e-6);
}

// Names: an empty name becomes unnamed_DEF, a duplicate gets _2, both with warnings; the clip's tracks
// follow the renaming. Clip names: TimeSensor DEF, else clipN in document order.
TEST(X3d2OgreFeatures, NamesAndClipNames) {
  auto r = convert(doc(R"(<HAnimHumanoid name='t'>
 <HAnimJoint containerField='skeleton' name='humanoid_root'>
  <HAnimJoint DEF='Joe_x' center='0 1 0'/>
  <HAnimJoint DEF='A' name='l_hip' center='0.1 1 0'/>
  <HAnimJoint DEF='B' name='l_hip' center='-0.1 1 0'/>
 </HAnimJoint>
</HAnimHumanoid>
<TimeSensor/><OrientationInterpolator DEF='O' key='0 1' keyValue='0 1 0 0 0 1 0 1'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='B' toField='rotation'/>
<TimeSensor DEF='Named'/>)"));
  const Skeleton& s = r->c.skeleton.skeleton;
  EXPECT_GE(s.find("unnamed_Joe_x"), 0);
  EXPECT_GE(s.find("l_hip_2"), 0);
  EXPECT_TRUE(hasRule(r->d, "name.missing", Severity::Warning));
  EXPECT_TRUE(hasRule(r->d, "name.duplicate", Severity::Warning));
  // The unnamed TimeSensor drives nothing (no ROUTE from it): no clip at all.
  EXPECT_TRUE(r->c.skeleton.clips.empty());

  auto r2 = convert(doc(R"(<HAnimHumanoid name='t'>
 <HAnimJoint containerField='skeleton' name='humanoid_root'><HAnimJoint DEF='B' name='l_hip' center='0.1 1 0'/><HAnimJoint DEF='C' name='l_hip' center='-0.1 1 0'/></HAnimJoint>
</HAnimHumanoid>
<TimeSensor DEF='Ts'/><TimeSensor/><OrientationInterpolator DEF='O' key='0 1' keyValue='0 1 0 0 0 1 0 1'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='C' toField='rotation'/>)"));
  EXPECT_TRUE(r2->c.skeleton.clips.empty());
}

TEST(X3d2OgreFeatures, ClipThroughProtoBodyIsConnect) {
  const std::string scene = R"(<HAnimHumanoid name='t'>
 <HAnimJoint containerField='skeleton' name='humanoid_root'><HAnimJoint DEF='B' name='l_hip' center='0.1 1 0'/><HAnimJoint DEF='C' name='l_hip' center='-0.1 1 0'/></HAnimJoint>
</HAnimHumanoid>
<ProtoDeclare name='Anim'><ProtoInterface><field name='out' type='SFRotation' accessType='outputOnly'/></ProtoInterface>
<ProtoBody><Group><TimeSensor DEF='IN'/><OrientationInterpolator DEF='O' key='0 1' keyValue='0 1 0 0 0 1 0 1'><IS><connect nodeField='value_changed' protoField='out'/></IS></OrientationInterpolator></Group>
<ROUTE fromNode='IN' fromField='fraction_changed' toNode='O' toField='set_fraction'/></ProtoBody></ProtoDeclare>
<ProtoInstance DEF='A1' name='Anim'/>
<ROUTE fromNode='A1' fromField='out' toNode='C' toField='set_rotation'/>
<TimeSensor DEF='Second'/><OrientationInterpolator DEF='O2' key='0 1' keyValue='0 1 0 0 0 1 0 2'/>
<ROUTE fromNode='Second' fromField='fraction_changed' toNode='O2' toField='set_fraction'/>
<ROUTE fromNode='O2' fromField='value_changed' toNode='B' toField='rotation'/>)";
  auto r = convert(doc(scene));
  ASSERT_EQ(r->c.skeleton.clips.size(), 2u);
  // Through IS/connect: the proto body's TimeSensor 'IN' drives l_hip_2 (the renamed duplicate).
  EXPECT_EQ(r->c.skeleton.clips[0].name, "IN");
  ASSERT_EQ(r->c.skeleton.clips[0].tracks.size(), 1u);
  EXPECT_EQ(r->c.skeleton.clips[0].tracks[0].bone, "l_hip_2");
  EXPECT_EQ(r->c.skeleton.clips[1].name, "Second");
}

// A TimeSensor without DEF (wired through IS/connect) is named clipN: N = its place among the
// clips in document order (architecture.md §4).
TEST(X3d2OgreFeatures, ClipWithoutDefIsNumbered) {
  auto r = convert(doc(
      R"(<HAnimHumanoid name='t'><HAnimJoint DEF='R' containerField='skeleton' name='humanoid_root'/></HAnimHumanoid>
<TimeSensor DEF='First'/><OrientationInterpolator DEF='O1' key='0 1' keyValue='0 1 0 0 0 1 0 1'/>
<ROUTE fromNode='First' fromField='fraction_changed' toNode='O1' toField='set_fraction'/>
<ROUTE fromNode='O1' fromField='value_changed' toNode='R' toField='rotation'/>
<ProtoDeclare name='Clock'><ProtoInterface><field name='frac' type='SFFloat' accessType='outputOnly'/></ProtoInterface>
<ProtoBody><TimeSensor cycleInterval='4'><IS><connect nodeField='fraction_changed' protoField='frac'/></IS></TimeSensor></ProtoBody></ProtoDeclare>
<ProtoInstance DEF='C' name='Clock'/>
<OrientationInterpolator DEF='O2' key='0 1' keyValue='0 1 0 0 0 1 0 2'/>
<ROUTE fromNode='C' fromField='frac' toNode='O2' toField='set_fraction'/>
<ROUTE fromNode='O2' fromField='value_changed' toNode='R' toField='set_rotation'/>)"));
  ASSERT_EQ(r->c.skeleton.clips.size(), 2u);
  EXPECT_EQ(r->c.skeleton.clips[0].name, "First");
  EXPECT_EQ(r->c.skeleton.clips[1].name, "clip2");
  EXPECT_FLOAT_EQ(r->c.skeleton.clips[1].length, 4.0f);
}

TEST(X3d2OgreFeatures, NoJointsAndNoHumanoid) {
  TempDir dir;
  writeText(dir.file("a.x3d"), doc("<Shape><Box/></Shape>"));
  Diagnostics d;
  try {
    convertX3d(dir.file("a.x3d"), {}, d);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.rule, "humanoid.missing");
  }
  writeText(dir.file("b.x3d"), doc("<HAnimHumanoid name='empty'/>"));
  EXPECT_THROW(convertX3d(dir.file("b.x3d"), {}, d), InputError);
}

TEST(X3d2OgreFeatures, ClipsFromX3dForPha) {
  TempDir dir;
  writeText(
      dir.file("c.x3d"),
      doc(R"(<HAnimHumanoid name='t'><HAnimJoint DEF='R' containerField='skeleton' name='humanoid_root' center='0 1 0'/></HAnimHumanoid>
<TimeSensor DEF='Wave' cycleInterval='3'/><OrientationInterpolator DEF='O' key='0 1' keyValue='0 1 0 0 0 1 0 0.05'/>
<ROUTE fromNode='Wave' fromField='fraction_changed' toNode='O' toField='set_fraction'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='R' toField='rotation'/>)"));
  Diagnostics d;
  SkeletonFile f = convertClipsFromX3d(dir.file("c.x3d"), d);
  ASSERT_EQ(f.clips.size(), 1u);
  EXPECT_EQ(f.clips[0].name, "Wave");
  EXPECT_FLOAT_EQ(f.clips[0].length, 3.0f);
  // 0.05 rad in one step: no extra keys; 2 keys.
  EXPECT_EQ(f.clips[0].tracks.at(0).keys.size(), 2u);
}

// H-Anim 2.0 binding fields (hanim.md §4.4): with skeletalConfiguration other than BASIC, the skin
// is in a binding pose and each `joints` entry has B = T(position) R(rotation) S(scale), applied to
// a skin vertex before the joint: v' = H J B v. Here the arm is bound raised: l_shoulder (centre
// c = (0.2, 1.4, 0)) has B = T(c) Rz(-90°) T(-c) = T(c - Rz(-90°) c) Rz(-90°); Rz(-90°) c =
// (1.4, -0.2, 0), so position = (0.2 - 1.4, 1.4 + 0.2, 0) = (-1.2, 1.6, 0). H = T(1, 0, 0).
TEST(X3d2OgreFeatures, JointBindingFieldsGiveTheBindPose) {
  const std::string humanoid = R"(<HAnimHumanoid name='t' translation='1 0 0' skeletalConfiguration='RAISED_ARM'
    jointBindingPositions='0 0 0 -1.2 1.6 0' jointBindingRotations='0 0 1 0 0 0 1 -1.5707963267948966'>
 <HAnimJoint DEF='R' containerField='skeleton' name='humanoid_root' center='0 1 0'>
  <HAnimJoint DEF='S' name='l_shoulder' center='0.2 1.4 0' skinCoordIndex='0 1 2' skinCoordWeight='1 1 1'/>
 </HAnimJoint>
 <HAnimJoint USE='R' containerField='joints'/><HAnimJoint USE='S' containerField='joints'/>
 <Coordinate DEF='SC' containerField='skinCoord' point='0.6 1.4 0 0.6 1.5 0 0.5 1.4 0'/>
 <Shape containerField='skin'><IndexedFaceSet coordIndex='0 1 2 -1'><Coordinate USE='SC'/></IndexedFaceSet></Shape>
</HAnimHumanoid>
<TimeSensor DEF='T'/><OrientationInterpolator DEF='O' key='0 1' keyValue='0 0 1 0 0 0 1 1.5707963267948966'/>
<ROUTE fromNode='T' fromField='fraction_changed' toNode='O' toField='set_fraction'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='S' toField='rotation'/>)";
  auto r = convert(doc(humanoid));
  EXPECT_FALSE(hasRule(r->d, "hanim.binding", Severity::Warning));
  const SkeletonFile& f = r->c.skeleton;
  const int s = f.skeleton.find("l_shoulder");
  ASSERT_GE(s, 0);
  // Bone model = H B^-1 T(c) = H T(c) Rz(90°): position (1.2, 1.4, 0), rotation Rz(90°); the root
  // (identity binding) is at H c_root = (1, 1, 0), so the local bind is (0.2, 0.4, 0), Rz(90°).
  expectNear(bindPos(f, "l_shoulder"), {1.2, 1.4, 0});
  expectNear(bindPos(f, "humanoid_root"), {1, 1, 0});
  expectNear(glm::dvec3(f.skeleton.bones[size_t(s)].bind.translation), {0.2, 0.4, 0});
  EXPECT_NEAR(angleBetween(glm::dquat(f.skeleton.bones[size_t(s)].bind.rotation),
                           quatFromAxisAngle(glm::dvec3(0, 0, 1), M_PI / 2)),
              0.0, 1e-6);
  // The mesh is the skin in the binding pose: H v = v + (1, 0, 0). Skinned with OGRE's formula:
  // at t = 0 (J = I) v' = H B v: v - c = (0.4, 0, 0) -> Rz(-90°) (0, -0.4, 0) -> c + that = (0.2, 1, 0),
  // + H = (1.2, 1, 0); likewise (0.6, 1.5) -> (1.3, 1, 0) and (0.5, 1.4) -> (1.2, 1.1, 0). At t = 1
  // the joint turns +90° about its centre, J = B^-1, so v' = H v: the mesh as written.
  ASSERT_EQ(r->c.mesh.submeshes.size(), 1u);
  const SubMesh& sm = r->c.mesh.submeshes[0];
  const Clip* c = clip(f, "T");
  ASSERT_NE(c, nullptr);
  const std::vector<Transform> bind = f.skeleton.bindModel();
  const std::vector<std::pair<glm::dvec3, glm::dvec3>> expectAt0{
      {{1.6, 1.4, 0}, {1.2, 1.0, 0}}, {{1.6, 1.5, 0}, {1.3, 1.0, 0}}, {{1.5, 1.4, 0}, {1.2, 1.1, 0}}};
  for (double t : {0.0, 1.0}) {
    const SkinnedVertices v =
        skin(sm.geometry, sm.assignments, bind, f.skeleton.toModel(samplePose(*c, f.skeleton, float(t))));
    for (const auto& [rest, at0] : expectAt0) {
      size_t k = 0;
      while (k < sm.geometry.positions.size() && glm::length(glm::dvec3(sm.geometry.positions[k]) - rest) > 1e-6) ++k;
      ASSERT_LT(k, sm.geometry.positions.size()) << "no mesh vertex at the binding position";
      expectNear(glm::dvec3(v.positions[k]), t == 0.0 ? at0 : rest, 1e-5);
    }
  }
  // BASIC: the binding fields are unused (hanim.md §4.4) — a warning, and the bind pose is T(c).
  std::string basic = humanoid;
  basic.replace(basic.find("RAISED_ARM"), 10, "BASIC");
  auto b = convert(doc(basic));
  EXPECT_TRUE(hasRule(b->d, "hanim.binding", Severity::Warning));
  expectNear(bindPos(b->c.skeleton, "l_shoulder"), {1.2, 1.4, 0});
  const int bs = b->c.skeleton.skeleton.find("l_shoulder");
  EXPECT_NEAR(angleBetween(glm::dquat(b->c.skeleton.skeleton.bones[size_t(bs)].bind.rotation), glm::dquat(1, 0, 0, 0)),
              0.0, 1e-7);
}

// One binding value applies to every joint (and, as X_ITE does, a shorter list's last value to the
// rest): jointBindingPositions '0 -0.5 0' moves both bones' bind up by 0.5 (B^-1 = T(0, 0.5, 0)).
TEST(X3d2OgreFeatures, OneJointBindingValueAppliesToAll) {
  auto r = convert(doc(R"(<HAnimHumanoid name='t' skeletalConfiguration='LIFTED' jointBindingPositions='0 -0.5 0'>
 <HAnimJoint DEF='R' containerField='skeleton' name='humanoid_root' center='0 1 0' skinCoordIndex='0 1 2' skinCoordWeight='1 1 1'>
  <HAnimJoint DEF='K' name='l_hip' center='0.1 0.9 0'/>
 </HAnimJoint>
 <HAnimJoint USE='R' containerField='joints'/><HAnimJoint USE='K' containerField='joints'/>
 <Coordinate DEF='SC' containerField='skinCoord' point='0 0 0 1 0 0 0 1 0'/>
 <Shape containerField='skin'><IndexedFaceSet coordIndex='0 1 2 -1'><Coordinate USE='SC'/></IndexedFaceSet></Shape>
</HAnimHumanoid>)"));
  // model = B^-1 T(c) = T(c + (0, 0.5, 0)): root (0, 1.5, 0), l_hip (0.1, 1.4, 0)
  expectNear(bindPos(r->c.skeleton, "humanoid_root"), {0, 1.5, 0});
  expectNear(bindPos(r->c.skeleton, "l_hip"), {0.1, 1.4, 0});
}

// skinBindingCoords/skinBindingNormals (hanim.md §4.4; X_ITE): the skin's rest mesh in the binding
// pose, indexed like skinCoord, which then holds the default-pose skin. The raised-arm humanoid of
// JointBindingFieldsGiveTheBindPose with its binding-pose points moved to skinBindingCoords and
// skinCoord holding the default pose (worked out there: H B v - H): the mesh is H times the binding
// points, and OGRE's skinning at t = 0 gives the same default pose as before.
const char* kBoundSkin = R"(<HAnimHumanoid name='t' translation='1 0 0' skeletalConfiguration='RAISED_ARM'
    jointBindingPositions='0 0 0 -1.2 1.6 0' jointBindingRotations='0 0 1 0 0 0 1 -1.5707963267948966'>
 <HAnimJoint DEF='R' containerField='skeleton' name='humanoid_root' center='0 1 0'>
  <HAnimJoint DEF='S' name='l_shoulder' center='0.2 1.4 0' skinCoordIndex='0 1 2' skinCoordWeight='1 1 1'/>
 </HAnimJoint>
 <HAnimJoint USE='R' containerField='joints'/><HAnimJoint USE='S' containerField='joints'/>
 <Coordinate DEF='SC' containerField='skinCoord' point='0.2 1 0 0.3 1 0 0.2 1.1 0'/>
 <Coordinate containerField='skinBindingCoords' point='BINDING'/>
 <Normal DEF='SN' containerField='skinNormal' vector='0 0 1 0 0 1 0 0 1'/>
 <Normal containerField='skinBindingNormals' vector='0 1 0 1 0 0 0 0 -1'/>
 <Shape containerField='skin'><IndexedFaceSet coordIndex='0 1 2 -1'><Coordinate USE='SC'/><Normal USE='SN'/></IndexedFaceSet></Shape>
</HAnimHumanoid>
<TimeSensor DEF='T'/><OrientationInterpolator DEF='O' key='0 1' keyValue='0 0 1 0 0 0 1 1.5707963267948966'/>
<ROUTE fromNode='T' fromField='fraction_changed' toNode='O' toField='set_fraction'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='S' toField='rotation'/>)";

std::string boundSkin(const std::string& binding) {
  std::string s = kBoundSkin;
  s.replace(s.find("BINDING"), 7, binding);
  return doc(s);
}

TEST(X3d2OgreFeatures, SkinBindingCoordsAreTheRestMesh) {
  auto r = convert(boundSkin("0.6 1.4 0 0.6 1.5 0 0.5 1.4 0"));
  EXPECT_FALSE(hasRule(r->d, "hanim.binding", Severity::Warning));
  ASSERT_EQ(r->c.mesh.submeshes.size(), 1u);
  const SubMesh& sm = r->c.mesh.submeshes[0];
  const SkeletonFile& f = r->c.skeleton;
  const Clip* c = clip(f, "T");
  ASSERT_NE(c, nullptr);
  const SkinnedVertices at0 =
      skin(sm.geometry, sm.assignments, f.skeleton.bindModel(), f.skeleton.toModel(samplePose(*c, f.skeleton, 0.0f)));
  // {rest (H v_binding), skinned at t = 0, binding normal}: vertex k is skin coordinate k
  const std::vector<std::array<glm::dvec3, 3>> expect{{{{1.6, 1.4, 0}, {1.2, 1.0, 0}, {0, 1, 0}}},
                                                      {{{1.6, 1.5, 0}, {1.3, 1.0, 0}, {1, 0, 0}}},
                                                      {{{1.5, 1.4, 0}, {1.2, 1.1, 0}, {0, 0, -1}}}};
  ASSERT_EQ(sm.geometry.positions.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    expectNear(glm::dvec3(sm.geometry.positions[k]), expect[k][0]);
    expectNear(glm::dvec3(at0.positions[k]), expect[k][1], 1e-5);
    expectNear(glm::dvec3(sm.geometry.normals[k]), expect[k][2]);
  }
}

// A skinBindingCoords whose size is not skinCoord's is ignored with a warning; the mesh is skinCoord.
TEST(X3d2OgreFeatures, SkinBindingCoordsOfTheWrongSizeAreIgnored) {
  auto r = convert(boundSkin("0.6 1.4 0 0.6 1.5 0"));
  bool warned = false;
  for (const auto& i : r->d.items)
    warned |= i.rule == "hanim.binding" && i.message.find("skinBindingCoords: 2 values for the 3 of skinCoord") == 0;
  EXPECT_TRUE(warned);
  ASSERT_EQ(r->c.mesh.submeshes.size(), 1u);
  expectNear(glm::dvec3(r->c.mesh.submeshes[0].geometry.positions[1]), {1.3, 1, 0});  // H (0.3, 1, 0)
  expectNear(glm::dvec3(r->c.mesh.submeshes[0].geometry.normals[1]), {1, 0, 0});      // the normals still apply
}
