// core/material.h: OGRE .material scripts written by the converter and read by the viewer.
#include "core/material.h"

#include <gtest/gtest.h>

using namespace hanim;

TEST(MaterialScript, WriteThenReadGivesTheSameMaterials) {
  Material a;
  a.name = "Jin/skin";
  a.diffuse = {0.3f, 0.3f, 0.6f};
  a.ambient = {0.06f, 0.06f, 0.12f};
  a.specular = {0.1f, 0.2f, 0.3f};
  a.shininess = 12.8f;
  a.emissive = {0.3f, 0.3f, 0.6f};
  a.alpha = 0.5f;
  a.texture = "Jin.png";
  Material b;
  b.name = "Jin/default";
  const std::string text = writeMaterialScript({a, b});
  EXPECT_NE(text.find("scene_blend alpha_blend"), std::string::npos);  // alpha < 1
  EXPECT_NE(text.find("texture Jin.png"), std::string::npos);
  const auto back = readMaterialScript(text);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0], a);
  EXPECT_EQ(back[1], b);
}

TEST(MaterialScript, ReadsHandWrittenScripts) {
  const std::string text = R"(// a comment
vertex_program Foo glsl { source foo.vert }
material Red : Base
{
  receive_shadows on
  technique
  {
    pass First
    {
      diffuse 1 0 0
      ambient 0.5 0.25 0
      specular 1 1 1 1 64
      texture_unit { texture red.png 2d }
    }
    pass Second { diffuse 0 1 0 }
  }
  technique { pass { diffuse 0 0 1 } }
}
/* block
   comment */
material "Two Words" { technique { pass { emissive 0.1 0.2 0.3 } } }
)";
  const auto m = readMaterialScript(text);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].name, "Red");
  EXPECT_EQ(m[0].diffuse, glm::vec3(1, 0, 0));  // the first pass of the first technique only
  EXPECT_EQ(m[0].ambient, glm::vec3(0.5f, 0.25f, 0));
  EXPECT_FLOAT_EQ(m[0].alpha, 1.0f);  // 3 components: the default alpha
  EXPECT_EQ(m[0].texture, "red.png");
  EXPECT_EQ(m[1].name, "Two Words");
  EXPECT_EQ(m[1].emissive, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(m[1].diffuse, glm::vec3(0.8f));  // not given: the default
}

TEST(MaterialScript, Errors) {
  Material m;
  m.name = "has space";
  EXPECT_THROW(writeMaterialScript({m}), std::invalid_argument);
  m.name = "a";
  EXPECT_THROW(writeMaterialScript({m, m}), std::invalid_argument);
  EXPECT_THROW(readMaterialScript("material X { technique { pass { diffuse 1 0 0 }"), std::runtime_error);
  try {
    readMaterialScript("material X\n{\n technique\n {\n  pass\n  {\n   diffuse one 0 0\n  }\n }\n}\n", "m.material");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("m.material:7:", 0), 0u) << e.what();
  }
}
