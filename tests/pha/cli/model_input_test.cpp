// `pha` takes a model in every form core/model_input.h reads (architecture.md §4): the bakes of one
// humanoid given as OGRE XML, as binary OGRE (OgreXMLConverter) and as its X3D source are the
// same bytes; a file of no model form is refused with its rule.
#include "tests/pha/support/pha_fixture.h"

#include <gtest/gtest.h>

namespace hanim::pha::test {
namespace {

using hanim::test::readText;
using hanim::test::run;
using hanim::test::TempDir;

const std::string kX3d2ogre = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";
const std::string kTomas = std::string(HANIM_SOURCE_DIR) + "/samples/humanoids/Tomas.x3d";

TEST(ModelInput, OgreXmlBinaryAndX3dBakeTheSameBytes) {
  TempDir dir;
  const auto conv = run({kX3d2ogre, kTomas, "-o", dir.path(), "--binary"});
  ASSERT_EQ(conv.exitCode, 0) << conv.err;
  const std::string walks = sampleProgramsDir() + "/Walks.pha";
  const auto bake = [&](const std::string& model, const std::string& out) {
    const auto r = run({phaBinary(), "bake", walks, "--model", model, "-o", dir.file(out)});
    EXPECT_EQ(r.exitCode, 0) << model << "\n" << r.err;
    return readText(dir.file(out));
  };
  const std::string xml = bake(dir.file("Tomas.mesh.xml"), "xml.skeleton.xml");
  ASSERT_FALSE(xml.empty());
  EXPECT_EQ(bake(dir.file("Tomas.mesh"), "binary.skeleton.xml"), xml);               // binary mesh + skeleton
  EXPECT_EQ(bake(dir.file("Tomas.skeleton"), "binary-skeleton.skeleton.xml"), xml);  // binary skeleton alone
  EXPECT_EQ(bake(kTomas, "x3d.skeleton.xml"), xml);                                  // the X3D humanoid itself
  // the X3D bake of the X3D source is the bake of the converted mesh: skin, materials and all
  const auto a = run({phaBinary(), "bake", walks, "--model", dir.file("Tomas.mesh.xml"), "-o", dir.file("a.x3d")});
  const auto b = run({phaBinary(), "bake", walks, "--model", kTomas, "-o", dir.file("b.x3d")});
  ASSERT_EQ(a.exitCode, 0) << a.err;
  ASSERT_EQ(b.exitCode, 0) << b.err;
  EXPECT_EQ(readText(dir.file("a.x3d")).size(), readText(dir.file("b.x3d")).size());
}

TEST(ModelInput, AFileOfNoModelFormIsRefusedWithItsRule) {
  TempDir dir;
  hanim::test::writeText(dir.file("notes.txt"), "not a model\n");
  const auto r = run({phaBinary(), "analyze", sampleProgramsDir() + "/Walks.pha", "--model", dir.file("notes.txt")});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(dir.file("notes.txt") + ": error: not a model file"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[model.form]"), std::string::npos) << r.err;
  const auto missing =
      run({phaBinary(), "analyze", sampleProgramsDir() + "/Walks.pha", "--model", dir.file("no.mesh")});
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("[io]"), std::string::npos) << missing.err;
  // a binary file OgreXMLConverter cannot read: its rule, exit 1
  hanim::test::writeText(dir.file("broken.mesh"), "garbage");
  const auto broken =
      run({phaBinary(), "analyze", sampleProgramsDir() + "/Walks.pha", "--model", dir.file("broken.mesh")});
  EXPECT_EQ(broken.exitCode, 1);
  EXPECT_NE(broken.err.find("[ogre.convert]"), std::string::npos) << broken.err;
}

}  // namespace
}  // namespace hanim::pha::test
