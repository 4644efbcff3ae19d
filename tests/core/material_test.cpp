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

TEST(MaterialScriptReader, StartsFromTheGivenDefaultsAndKeepsTheLineOfEachMaterial) {
  Diagnostics d;
  const auto m = readMaterialScript(
      "// line 1\nmaterial a\n{\n technique { pass { diffuse 0.5 0.5 0.5 } }\n}\nmaterial b { technique { pass { } } "
      "}\n",
      "t.material", ogrePassDefaults(), d);
  EXPECT_EQ(d.items.size(), 0u) << d.format();
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].line, 2);
  EXPECT_EQ(m[1].line, 6);
  // OGRE's pass defaults where the script says nothing
  EXPECT_EQ(m[1].ambient, glm::vec3(1.0f));
  EXPECT_EQ(m[1].diffuse, glm::vec3(1.0f));
  EXPECT_EQ(m[1].specular, glm::vec3(0.0f));
  EXPECT_EQ(m[1].emissive, glm::vec3(0.0f));
  EXPECT_EQ(m[1].shininess, 0.0f);
  EXPECT_EQ(m[1].alpha, 1.0f);
  EXPECT_EQ(m[1].cullHardware, CullHardware::Clockwise);
  EXPECT_EQ(m[0].ambient, glm::vec3(1.0f));
}

TEST(MaterialScriptReader, CullHardwareIsReadAndWrittenWhenNotTheDefault) {
  Material a;
  a.name = "two_sided";
  a.cullHardware = CullHardware::None;
  Material b;
  b.name = "inverted";
  b.cullHardware = CullHardware::Anticlockwise;
  Material c;
  c.name = "plain";
  const std::string text = writeMaterialScript({a, b, c});
  EXPECT_NE(text.find("cull_hardware none"), std::string::npos);
  EXPECT_NE(text.find("cull_hardware anticlockwise"), std::string::npos);
  EXPECT_EQ(text.find("cull_hardware clockwise"), std::string::npos);  // the default is left out
  const auto back = readMaterialScript(text);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0], a);
  EXPECT_EQ(back[1], b);
  EXPECT_EQ(back[2], c);
  EXPECT_GT(back[2].line, back[1].line);  // read from the script, compared without it
}

TEST(MaterialScriptReader, ProblemsAreWarningsAtTheirLinesAndReadingGoesOn) {
  Diagnostics d;
  const auto m = readMaterialScript(
      "material a\n"                        // 1
      "{\n"                                 // 2
      " technique\n"                        // 3
      " {\n"                                // 4
      "  pass\n"                            // 5
      "  {\n"                               // 6
      "   diffuse 1 x 0\n"                  // 7: not a number: skipped
      "   ambient 0.5 0.5\n"                // 8: two numbers: skipped
      "   specular 0.1 0.2 0.3 +7\n"        // 9: a sign is a number
      "   cull_hardware sideways\n"         // 10
      "   emissive 0.25 0.25 0.25\n"        // 11: kept
      "  }\n }\n}\n"                        // 12-14
      "material\n"                          // 15: no name (the next token is a brace)
      "{ }\n"                               // 16
      "material c { technique { pass {\n",  // 17: cut short
      "p.material", ogrePassDefaults(), d);
  ASSERT_EQ(d.items.size(), 5u) << d.format();
  const int lines[] = {7, 8, 10, 15, 17};
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(d.items[i].line, lines[i]) << d.items[i].format();
    EXPECT_EQ(d.items[i].severity, Severity::Warning);
    EXPECT_EQ(d.items[i].rule, "material.syntax");
    EXPECT_EQ(d.items[i].file, "p.material");
  }
  EXPECT_NE(d.items[0].message.find("'x' is not a number"), std::string::npos);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].diffuse, glm::vec3(1.0f));
  EXPECT_EQ(m[0].ambient, glm::vec3(1.0f));
  EXPECT_EQ(m[0].specular, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(m[0].shininess, 7.0f);
  EXPECT_EQ(m[0].cullHardware, CullHardware::Clockwise);
  EXPECT_EQ(m[0].emissive, glm::vec3(0.25f));
  EXPECT_EQ(m[1].name, "c");  // kept as far as it was read
  // the strict form throws the first of them
  try {
    readMaterialScript("material a\n{\n technique { pass {\n ambient 1 1\n } }\n}\n", "s.material");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "s.material:4: 'ambient' needs 3 or 4 numbers");
  }
}

TEST(MaterialScriptReader, TheTextureIsTheFirstOfTheFirstPassTextureUnits) {
  const auto m = readMaterialScript(
      "material a { technique {\n"
      " pass {\n"
      "  texture_unit { cubic_texture sky.png combinedUVW }\n"
      "  texture_unit { texture skin.png\n tex_address_mode wrap }\n"
      "  texture_unit { texture second.png }\n"
      " }\n"
      " pass { texture_unit { texture other.png } }\n"
      "} }\n"
      "material b { technique { pass { } }\n technique { pass { texture_unit { texture late.png } } } }\n",
      "t.material");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].texture, "skin.png");
  EXPECT_EQ(m[1].texture, "");
}
