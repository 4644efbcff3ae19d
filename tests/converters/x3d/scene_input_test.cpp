// The encoding by content (converters/x3d/scene_input.h): gzip under any name (.wrl.gz, .x3dv.gz,
// .x3dz, a plain .x3d), a gzip bomb refused while inflating, broken gzip, and files of other
// formats named for what they look like.
#include "converters/x3d/scene_input.h"
#include "converters/x3d/scene.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::x3d;
using namespace hanim::test;

namespace {

const char* kVrml = "#VRML V2.0 utf8\nDEF T Transform { translation 1 2 3 }\n";
const char* kClassic = "#X3D V3.3 utf8\nDEF T Transform { translation 1 2 3 }\n";
const char* kXml = "<X3D version='3.3'><Scene><Transform DEF='T' translation='1 2 3'/></Scene></X3D>\n";

std::string translationOf(const Scene& s) {
  for (const Node* n : s.allNodes())
    if (n->def == "T") return n->field("translation")->value;
  return "(no T)";
}

Diagnostic errorOf(const std::string& path, const LoadOptions& lo = {}) {
  try {
    Scene::load(path, lo);
  } catch (const InputError& e) {
    return e.diagnostic;
  }
  ADD_FAILURE() << path << " loaded";
  return {};
}

}  // namespace

TEST(SceneInput, GzipIsToldByItsContentUnderAnyName) {
  TempDir dir;
  struct Case {
    const char* file;
    const char* text;
    Encoding encoding;
  };
  const Case cases[] = {
      {"a.wrl.gz", kVrml, Encoding::Vrml97}, {"b.x3dv.gz", kClassic, Encoding::Classic},
      {"c.x3dz", kXml, Encoding::Xml},       {"d.x3d", kVrml, Encoding::Vrml97},  // gzip VRML named .x3d
      {"e", kClassic, Encoding::Classic},    {"f.wrl", kXml, Encoding::Xml},      // XML named .wrl
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const bool zipped = std::string(c.file) != "f.wrl";
    writeText(dir.file(c.file), zipped ? gzip(c.text) : std::string(c.text));
    auto s = Scene::load(dir.file(c.file));
    EXPECT_EQ(s->encoding, c.encoding);
    EXPECT_EQ(s->gzipped, zipped);
    EXPECT_EQ(translationOf(*s), "1 2 3");
    // Places are in the inflated text: T is on line 2 of the VRML, line 1 of the XML.
    for (const Node* n : s->allNodes())
      if (n->def == "T") {
        EXPECT_EQ(n->place.line, c.encoding == Encoding::Xml ? 1 : 2);
      }
  }
  // Two gzip members one after the other (cat a.gz b.gz) inflate to both texts.
  const std::string two = gzip("#VRML V2.0 utf8\nDEF T Transform { ") + gzip("translation 1 2 3 }\n");
  EXPECT_EQ(gunzip(two, "two.gz", 1 << 20), std::string(kVrml));
}

// 64 MiB of zeros compress to about 64 KiB. Against a 1 MiB limit the inflater stops at the limit
// with "limit"; the default limit (512 MiB) reads the file.
TEST(SceneInput, AGzipBombIsRefusedWhileInflating) {
  TempDir dir;
  const std::string bomb = gzipZeros(64ull << 20);
  ASSERT_LT(bomb.size(), 200u << 10);
  writeText(dir.file("bomb.wrl.gz"), bomb);
  LoadOptions lo;
  lo.limits.maxFileBytes = 1 << 20;
  const Diagnostic d = errorOf(dir.file("bomb.wrl.gz"), lo);
  EXPECT_EQ(d.rule, "limit");
  EXPECT_NE(d.message.find("1048576 bytes once inflated"), std::string::npos) << d.message;
  EXPECT_EQ(d.file, dir.file("bomb.wrl.gz"));
  // Under the default limit it inflates, and the zeros are then not a scene file.
  EXPECT_EQ(errorOf(dir.file("bomb.wrl.gz")).rule, "format");
}

TEST(SceneInput, BrokenGzipIsAnIoError) {
  TempDir dir;
  const std::string good = gzip(kVrml);
  writeText(dir.file("cut.wrl.gz"), good.substr(0, good.size() / 2));
  std::string bad = good;
  bad[12] = char(bad[12] ^ 0x55);
  writeText(dir.file("bad.wrl.gz"), bad);
  for (const char* f : {"cut.wrl.gz", "bad.wrl.gz"}) {
    const Diagnostic d = errorOf(dir.file(f));
    EXPECT_EQ(d.rule, "io") << f;
    EXPECT_NE(d.message.find("gzip: cannot inflate"), std::string::npos) << d.message;
  }
}

TEST(SceneInput, OtherFormatsAreNamedNotParsedAsXml) {
  TempDir dir;
  struct Case {
    const char* file;
    std::string bytes;
    const char* looks;
  };
  const Case cases[] = {
      {"a.glb", std::string("glTF\x02\x00\x00\x00", 8) + std::string(20, '\0'), "looks like binary glTF"},
      {"b.gltf", "{\n \"asset\": {\"version\": \"2.0\"}, \"scenes\": []\n}", "looks like glTF (JSON)"},
      {"c.fbx", std::string("Kaydara FBX Binary  \x00\x1a\x00", 23), "looks like FBX"},
      {"d.obj", "# a cube\nmtllib c.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "looks like Wavefront OBJ"},
      {"e.x3dj", "{ \"X3D\": { \"@version\": \"4.0\" } }", "X3D JSON encoding"},
      {"f.x3d", "hello", "not an X3D or VRML file;"},
      {"g.wrl.gz", gzip("glTF\x02"), "looks like binary glTF (.glb), inside gzip)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    writeText(dir.file(c.file), c.bytes);
    const Diagnostic d = errorOf(dir.file(c.file));
    EXPECT_EQ(d.rule, "format");
    EXPECT_EQ(d.line, 1);
    EXPECT_NE(d.message.find(c.looks), std::string::npos) << d.message;
  }
}

TEST(SceneInput, StemsOfSceneFileNames) {
  EXPECT_EQ(sceneStem("a/b/Mira.wrl.gz"), "Mira");
  EXPECT_EQ(sceneStem("Mira.x3dv"), "Mira");
  EXPECT_EQ(sceneStem("Mira.X3DZ"), "Mira");
  EXPECT_EQ(sceneStem("Mira.x3d"), "Mira");
  EXPECT_EQ(sceneStem("Mira.wrl"), "Mira");
  EXPECT_EQ(sceneStem("Mira.obj"), "Mira.obj");
  EXPECT_TRUE(hasSceneExtension("x.wrl.gz"));
  EXPECT_TRUE(hasSceneExtension("x.x3dv"));
  EXPECT_FALSE(hasSceneExtension("x.skeleton.xml"));
}
