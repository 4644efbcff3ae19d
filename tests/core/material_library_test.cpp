// core/material_library: the materials of a model's scripts by name, with OGRE's defaults, each
// script read once, the first of two same-named materials kept (the parsing itself is core's,
// tests/core/material_test.cpp).
#include "core/material_library.h"

#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace hanim {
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
  const ScriptMaterial* sm = lib.find("Jin/skin");
  ASSERT_NE(sm, nullptr);
  const Material& m = sm->material;
  EXPECT_EQ(m.ambient, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(m.diffuse, glm::vec3(0.9f, 0.5f, 0.25f));
  EXPECT_EQ(m.alpha, 0.75f);
  EXPECT_EQ(m.specular, glm::vec3(0.5f, 0.5f, 0.5f));
  EXPECT_EQ(m.shininess, 32.0f);
  EXPECT_EQ(m.emissive, glm::vec3(0.0f));  // OGRE's default
  EXPECT_EQ(m.texture, "skin.png");
  EXPECT_EQ(m.line, 3);  // "// comment" is line 1, import line 2
  EXPECT_EQ(sm->scriptDir, dir.path());
  EXPECT_EQ(sm->file, dir.file("a.material"));
  const ScriptMaterial* c = lib.find("Jin/cloth");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->material.diffuse, glm::vec3(0.2f, 0.3f, 0.4f));
  EXPECT_EQ(c->material.alpha, 1.0f);
  EXPECT_EQ(c->material.ambient, glm::vec3(1.0f));  // OGRE's default, not X3D's 0.16
  EXPECT_EQ(c->material.shininess, 0.0f);
  EXPECT_EQ(c->material.texture, "");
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
  EXPECT_EQ(lib.find("M")->material.diffuse, glm::vec3(1.0f));  // the bad line left the default; first kept
  EXPECT_EQ(lib.find("M")->material.line, 1);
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
  EXPECT_EQ(lib.find("A")->material.cullHardware, CullHardware::Clockwise);
  EXPECT_EQ(lib.find("B")->material.cullHardware, CullHardware::None);
  EXPECT_EQ(lib.find("C")->material.cullHardware, CullHardware::Anticlockwise);
  EXPECT_EQ(lib.find("D")->material.cullHardware, CullHardware::Clockwise);
}

// pha-view reads the mesh's folder and the resource folders; the model's folder is often one of
// them, under another spelling (samples/programs/../humanoids): each script is read once.
TEST(MaterialLibrary, EachScriptIsReadOnceWhateverFolderNameLedToIt) {
  TempDir dir;
  std::filesystem::create_directories(dir.file("models"));
  std::filesystem::create_directories(dir.file("programs"));
  writeText(dir.file("models/m.material"), "material A\n{\n technique { pass { diffuse 1 0 0 } }\n}\n");
  MaterialLibrary lib;
  Diagnostics d;
  lib.loadFolder(dir.file("models"), d);
  lib.loadFolder(dir.file("programs/../models"), d);
  lib.loadFolder(dir.file("models/"), d);
  lib.loadScript(dir.file("./models/m.material"), d);
  std::filesystem::create_symlink(dir.file("models"), dir.file("linked"));
  lib.loadFolder(dir.file("linked"), d);
  EXPECT_EQ(d.items.size(), 0u) << d.format();  // no "defined again"
  EXPECT_EQ(lib.size(), 1u);
  // another file defining the same name is still a duplicate
  writeText(dir.file("programs/n.material"), "material A\n{\n technique { pass { diffuse 0 1 0 } }\n}\n");
  lib.loadFolder(dir.file("programs"), d);
  ASSERT_EQ(d.items.size(), 1u) << d.format();
  EXPECT_EQ(d.items[0].rule, "material.duplicate");
  EXPECT_EQ(lib.find("A")->material.diffuse, glm::vec3(1, 0, 0));
}

TEST(MaterialLibrary, ScriptsInMemoryAndUnreadableFiles) {
  MaterialLibrary lib;
  Diagnostics d;
  lib.addScript("material M { technique { pass { cull_hardware none } } }", "(built-in).material", "", d);
  EXPECT_EQ(d.items.size(), 0u) << d.format();
  ASSERT_NE(lib.find("M"), nullptr);
  EXPECT_EQ(lib.find("M")->file, "(built-in).material");
  EXPECT_EQ(lib.find("M")->material.cullHardware, CullHardware::None);
  lib.loadScript("/nonexistent/x.material", d);
  ASSERT_EQ(d.items.size(), 1u);
  EXPECT_EQ(d.items[0].rule, "material.read");
  EXPECT_EQ(d.items[0].severity, Severity::Warning);
}

}  // namespace
}  // namespace hanim
