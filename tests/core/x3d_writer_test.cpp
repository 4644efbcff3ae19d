// core/x3d_writer: skin weights in thousandths, a skin of several parts (Material fields, DEF/USE,
// ImageTexture, TextureCoordinate, no Normal when there are none), the follow viewpoint, and what
// the writer refuses. (The sample generator's files, written by it, are compared byte for byte by
// tests/samples/generator_test.cpp.)
#include "core/x3d_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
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

// Numbers are the correctly rounded decimals printf's "%.*f" gives (glibc: exact, ties to even),
// trailing zeros, a bare point and "-0" removed: compared with printf itself on a million values
// of every magnitude the writer meets, on exact ties (0.125 to 2 places) and on values a hair
// beside them, and beyond the fast path (1e20, 1e300, NaN's neighbours excluded).
TEST(X3dWriter, DecimalsAreWhatPrintfGivesTrimmed) {
  auto printfTrimmed = [](double v, int d) {
    char b[512];
    std::snprintf(b, sizeof b, "%.*f", d, v);
    std::string s = b;
    if (s.find('.') != std::string::npos) {
      while (s.back() == '0') s.pop_back();
      if (s.back() == '.') s.pop_back();
    }
    return s == "-0" ? std::string("0") : s;
  };
  uint64_t state = 88172645463325252ull;  // xorshift64: a fixed sequence
  auto next = [&] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  for (int i = 0; i < 1'000'000; ++i) {
    const double mantissa = double(next() >> 11) / double(1ull << 53) * 2.0 - 1.0;
    const double v = std::ldexp(mantissa, int(next() % 40) - 20);
    const int d = int(next() % 10);
    ASSERT_EQ(formatDecimal(v, d), printfTrimmed(v, d)) << v << " " << d;
  }
  for (double v : {0.125, -0.125, 0.375, 2.5, -2.5, 0.5, 1.0 / 3.0, 1e-7, -1e-9, 123456789.123456789, 1e20, -1e300, 0.0,
                   -0.0, 0.05, 0.15, 0.25, 1.0005, 999999.9999995})
    for (int d = 0; d <= 9; ++d) {
      EXPECT_EQ(formatDecimal(v, d), printfTrimmed(v, d)) << v << " " << d;
      EXPECT_EQ(formatDecimal(std::nextafter(v, 1e308), d), printfTrimmed(std::nextafter(v, 1e308), d)) << v;
      EXPECT_EQ(formatDecimal(std::nextafter(v, -1e308), d), printfTrimmed(std::nextafter(v, -1e308), d)) << v;
    }
  EXPECT_EQ(formatDecimal(2.0, 3), "2");
  EXPECT_EQ(formatDecimal(-0.0001, 3), "0");
  EXPECT_EQ(formatDecimal(0.125, 2), "0.12");  // the tie goes to even, as printf rounds it
}
