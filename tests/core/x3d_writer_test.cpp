// core/x3d_writer: skin weights in thousandths, a skin of several parts (Material fields, DEF/USE,
// ImageTexture, TextureCoordinate, no Normal when there are none), the follow viewpoint, and what
// the writer refuses. (The sample generator's files, written by it, are compared byte for byte by
// tests/samples/generator_test.cpp.)
#include "core/x3d_writer.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace hanim;

namespace {

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

X3dHumanoidScene oneJoint() {
  X3dHumanoidScene s;
  s.name = "T";
  X3dJoint root;
  root.name = "humanoid_root";
  root.center = {0.0, 1.0, 0.0};
  s.joints.push_back(root);
  X3dClip c;
  c.name = "clip";
  c.fractions = {0.0, 1.0};
  s.clips.push_back(c);
  return s;
}

}  // namespace

TEST(X3dWriter, SkinWeightsInThousandthsSumToExactlyOne) {
  // 0.5 stays, 0.3333 -> 0.333, 0.1667 -> 0.167 (worked by hand); 0.0004 rounds to 0 and is dropped
  const std::vector<X3dInfluence> q =
      quantiseSkinWeights({{2, 0.1667}, {0, 0.5}, {5, 0.0004}, {1, 0.3333}});  // sum 1.0004
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(q[0].joint, 0);
  EXPECT_EQ(q[1].joint, 1);
  EXPECT_EQ(q[2].joint, 2);
  EXPECT_DOUBLE_EQ(q[1].weight, 0.333);
  EXPECT_DOUBLE_EQ(q[2].weight, 0.167);
  EXPECT_DOUBLE_EQ(q[0].weight, 0.5);  // the largest takes the rest: 1000 - 333 - 167
  // weights are divided by their sum first
  const std::vector<X3dInfluence> even = quantiseSkinWeights({{3, 2.0}, {4, 2.0}});
  EXPECT_DOUBLE_EQ(even[0].weight, 0.5);
  EXPECT_DOUBLE_EQ(even[1].weight, 0.5);
  EXPECT_THROW(quantiseSkinWeights({}), std::invalid_argument);
  EXPECT_THROW(quantiseSkinWeights({{0, 0.0}}), std::invalid_argument);
}

TEST(X3dWriter, SkinPartsWithMaterialsTexturesAndSharedPoints) {
  X3dHumanoidScene s = oneJoint();
  X3dSkin skin;
  skin.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  skin.texCoords = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  X3dSkinPart a, b, c;
  a.triangles = {0, 1, 2};
  a.material.def = "Cloth";
  a.material.diffuse = {0.25, 0.5, 1.0};
  a.material.emissive = {0.1, 0.0, 0.0};
  a.material.transparency = 0.25;
  a.material.ambientIntensity = 0.5;
  a.textureUrls = {"../m/cloth.png", "cloth.png"};
  b.triangles = {1, 3, 2};
  b.material.def = "Cloth";  // the same material again: USEd
  b.textureUrls = {"cloth.png"};
  c.triangles = {0, 2, 3};  // no DEF, no texture, X3D's default optional fields
  skin.parts = {a, b, c};
  s.skin = skin;
  s.joints[0].skinIndex = {0, 1, 2, 3};
  s.joints[0].skinWeight = {1, 1, 1, 1};
  const std::string x = writeX3dHumanoid(s);
  EXPECT_EQ(count(x, "<Shape containerField='skin'>"), 3u);
  EXPECT_EQ(count(x, "<Coordinate USE='SkinCoord'/>"), 3u);
  EXPECT_EQ(count(x, "Normal"), 0u);  // no normals given: none written, browsers compute them
  EXPECT_NE(x.find("<Material DEF='Cloth' diffuseColor='0.25 0.5 1' specularColor='0.1 0.1 0.1' shininess='0.1' "
                   "ambientIntensity='0.5' emissiveColor='0.1 0 0' transparency='0.25'/>"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<Material USE='Cloth'/>"), std::string::npos);
  EXPECT_NE(x.find("<Material diffuseColor='0.8 0.8 0.8' specularColor='0.1 0.1 0.1' shininess='0.1'/>"),
            std::string::npos);
  EXPECT_NE(x.find("<ImageTexture url='\"../m/cloth.png\" \"cloth.png\"'/>"), std::string::npos);
  EXPECT_NE(x.find("<TextureCoordinate DEF='SkinTexCoord' point='0 0 1 0 0 1 1 1'/>"), std::string::npos);
  EXPECT_EQ(count(x, "<TextureCoordinate USE='SkinTexCoord'/>"), 1u);  // the second textured part
  EXPECT_EQ(count(x, "<ImageTexture"), 2u);

  // refused: a triangle outside the points, a textured part without texture coordinates
  X3dHumanoidScene bad = s;
  bad.skin->parts[2].triangles = {0, 2, 4};
  EXPECT_THROW(writeX3dHumanoid(bad), std::invalid_argument);
  bad = s;
  bad.skin->texCoords.clear();
  EXPECT_THROW(writeX3dHumanoid(bad), std::invalid_argument);
  bad = s;
  bad.skin->parts.clear();
  EXPECT_THROW(writeX3dHumanoid(bad), std::invalid_argument);
}

TEST(X3dWriter, FollowViewpointIsBoundFirstAndMovedByItsClip) {
  X3dHumanoidScene s = oneJoint();
  X3dFollowViewpoint f;
  f.positions = {{0, 1, 3}, {0, 1, 5}};
  f.orientation = glm::angleAxis(0.5, glm::dvec3(0, 1, 0));
  f.centerOfRotation = {0, 1, 0};
  s.followViewpoint = f;
  const std::string x = writeX3dHumanoid(s);
  const size_t follow = x.find(
      "<Viewpoint DEF='FollowView' description='Follow' position='0 1 3' orientation='0 1 0 "
      "0.5' centerOfRotation='0 1 0'/>");
  ASSERT_NE(follow, std::string::npos) << x;
  EXPECT_LT(follow, x.find("<Viewpoint description='Front'"));  // the first Viewpoint: browsers bind it
  EXPECT_NE(x.find("<PositionInterpolator DEF='clip_FollowView_position' key='0 1'\n      keyValue='0 1 3, 0 1 5'/>"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<ROUTE fromNode='clip' fromField='fraction_changed' toNode='clip_FollowView_position' "
                   "toField='set_fraction'/>"),
            std::string::npos);
  EXPECT_NE(x.find("<ROUTE fromNode='clip_FollowView_position' fromField='value_changed' toNode='FollowView' "
                   "toField='position'/>"),
            std::string::npos);
  s.followViewpoint->positions.pop_back();  // one position per key of its clip
  EXPECT_THROW(writeX3dHumanoid(s), std::invalid_argument);
  s.followViewpoint->positions = f.positions;
  s.followViewpoint->clip = 1;  // no such clip
  EXPECT_THROW(writeX3dHumanoid(s), std::invalid_argument);
}
