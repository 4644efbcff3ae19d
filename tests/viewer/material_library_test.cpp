// viewer/material_library: the colours and texture of the first pass of the first technique.
#include "viewer/material_library.h"

#include "tests/support/test_util.h"

#include <gtest/gtest.h>

namespace hanim::viewer {
namespace {

using hanim::test::TempDir;
using hanim::test::writeText;

TEST(MaterialLibrary, ReadsColoursTextureAndSkipsOtherPassesAndComments) {
  TempDir dir;
  writeText(dir.file("a.material"), R"(// comment
import * from "base.material"
material Jin/skin
{
  receive_shadows on
  technique
  {
    pass first
    {
      ambient 0.1 0.2 0.3
      diffuse 0.9 0.5 0.25 0.75 /* alpha */
      specular 0.5 0.5 0.5 1 32
      texture_unit
      {
        texture skin.png
        tex_address_mode wrap
      }
      texture_unit { texture second.png }
    }
    pass second
    {
      diffuse 0 1 0
    }
  }
  technique
  {
    pass { diffuse 1 0 0 }
  }
}
material "Jin/cloth" { technique { pass { diffuse 0.2 0.3 0.4 } } }
)");
  MaterialLibrary lib;
  Diagnostics d;
  lib.loadFolder(dir.path(), d);
  EXPECT_EQ(d.items.size(), 0u) << d.format();
  ASSERT_EQ(lib.size(), 2u);
  const ViewerMaterial* m = lib.find("Jin/skin");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->ambient, glm::vec4(0.1f, 0.2f, 0.3f, 1.0f));
  EXPECT_EQ(m->diffuse, glm::vec4(0.9f, 0.5f, 0.25f, 0.75f));
  EXPECT_EQ(m->specular, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  EXPECT_EQ(m->shininess, 32.0f);
  EXPECT_EQ(m->texture, "skin.png");
  EXPECT_EQ(m->line, 3);  // "// comment" is line 1, import line 2
  EXPECT_EQ(m->scriptDir, dir.path());
  const ViewerMaterial* c = lib.find("Jin/cloth");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->diffuse, glm::vec4(0.2f, 0.3f, 0.4f, 1.0f));
  EXPECT_EQ(c->texture, "");
  EXPECT_EQ(lib.find("Jin/hair"), nullptr);
}

TEST(MaterialLibrary, BadNumbersAndDuplicatesAreWarningsWithLines) {
  TempDir dir;
  writeText(dir.file("b.material"),
            "material M\n{\n technique\n {\n  pass\n  {\n   diffuse 1 x 0\n  }\n }\n}\n"
            "material M\n{\n technique { pass { diffuse 0 0 1 } }\n}\n");
  MaterialLibrary lib;
  Diagnostics d;
  lib.loadScript(dir.file("b.material"), d);
  ASSERT_EQ(d.items.size(), 2u) << d.format();
  EXPECT_EQ(d.items[0].line, 7);
  EXPECT_NE(d.items[0].message.find("'x' is not a number"), std::string::npos);
  EXPECT_EQ(d.items[1].line, 11);
  ASSERT_NE(lib.find("M"), nullptr);
  EXPECT_EQ(lib.find("M")->diffuse, glm::vec4(1.0f));  // the bad line left the default; first kept
}

TEST(MaterialLibrary, CullHardwareDefaultsToClockwiseAsInOgre) {
  TempDir dir;
  writeText(dir.file("c.material"),
            "material A\n{\n technique\n {\n  pass\n  {\n   diffuse 1 0 0\n  }\n }\n}\n"
            "material B\n{\n technique { pass {\n cull_hardware none\n } }\n}\n"
            "material C\n{\n technique { pass {\n cull_hardware anticlockwise\n } }\n}\n"
            "material D\n{\n technique { pass {\n cull_hardware sideways\n } }\n}\n");
  MaterialLibrary lib;
  Diagnostics d;
  lib.loadScript(dir.file("c.material"), d);
  ASSERT_EQ(d.items.size(), 1u) << d.format();
  EXPECT_EQ(d.items[0].line, 26);  // A takes lines 1-10, B and C 6 each, D's 4th line: 10 + 12 + 4
  EXPECT_EQ(lib.find("A")->cullHardware, "clockwise");
  EXPECT_EQ(lib.find("B")->cullHardware, "none");
  EXPECT_EQ(lib.find("C")->cullHardware, "anticlockwise");
  EXPECT_EQ(lib.find("D")->cullHardware, "clockwise");
}

}  // namespace
}  // namespace hanim::viewer
