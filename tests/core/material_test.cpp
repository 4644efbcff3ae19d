// OGRE .material scripts as other tools write them (the viewer reads them; core/material.h).
#include "core/material.h"

#include <gtest/gtest.h>

using namespace hanim;

TEST(MaterialScriptReader, SpecularWithAlphaTakesTheLastNumberAsShininess) {
  // OGRE: `specular r g b [a] shininess`
  const auto m = readMaterialScript(
      "material a\n{\n technique\n {\n  pass\n  {\n   specular 0.1 0.2 0.3 0.5 40\n  }\n }\n}\n"
      "material b\n{\n technique\n {\n  pass\n  {\n   specular 0.4 0.5 0.6 12\n  }\n }\n}\n",
      "t.material");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_FLOAT_EQ(m[0].specular.b, 0.3f);
  EXPECT_FLOAT_EQ(m[0].shininess, 40.0f);
  EXPECT_FLOAT_EQ(m[1].specular.r, 0.4f);
  EXPECT_FLOAT_EQ(m[1].shininess, 12.0f);
}

TEST(MaterialScriptReader, OneLineTopLevelStatementsDoNotSwallowTheNextMaterial) {
  const auto m = readMaterialScript(
      "import * from \"base.material\"\n"
      "material skin\n{\n technique\n {\n  pass\n  {\n   diffuse 0.8 0.6 0.5\n  }\n }\n}\n"
      "vertex_program vp glsl\n{\n source x.vert\n}\n"
      "material cloth\n{\n technique\n {\n  pass\n  {\n   diffuse 0.1 0.2 0.3 0.5\n  }\n }\n}\n",
      "t.material");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].name, "skin");
  EXPECT_FLOAT_EQ(m[0].diffuse.r, 0.8f);
  EXPECT_EQ(m[1].name, "cloth");
  EXPECT_FLOAT_EQ(m[1].alpha, 0.5f);
}
