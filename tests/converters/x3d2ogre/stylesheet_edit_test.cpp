// The stylesheets hold the mapping (docs/x3d2ogre.md "The XSLT / C++ split"): an edited copy of
// xslt/ changes the names, clips and materials of the output in the intended way, and the files
// stay consistent — OGRE itself (OgreXMLConverter, then libOgreMain) loads the mesh with its
// skeleton and finds every submesh's material in the .material file, and the clips play on the
// renamed bones. An edit that cannot give consistent files is refused [xslt] at the stylesheet line
// of the element that broke it, and nothing is written.
#include "core/ogre_xml.h"
#include "tests/support/ogre_oracle.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>

using namespace hanim;
using namespace hanim::test;

namespace {

const std::string kTool = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";
const std::string kXslt = std::string(HANIM_SOURCE_DIR) + "/xslt";

// Two segments with their own materials, an H-Anim 1.x name (l_ankle), three clips.
const std::string kFigure = R"(<?xml version='1.0' encoding='UTF-8'?>
<X3D profile='Immersive' version='4.0'><Scene>
<HAnimHumanoid DEF='hanim_fig' name='fig' version='2.0'>
  <HAnimJoint DEF='hanim_humanoid_root' containerField='skeleton' name='humanoid_root' center='0 1 0'>
    <HAnimSegment name='sacrum'><Shape><Appearance><Material DEF='Skin' diffuseColor='0.8 0.6 0.5'/></Appearance>
      <Box size='0.3 0.2 0.2'/></Shape></HAnimSegment>
    <HAnimJoint DEF='hanim_l_ankle' name='l_ankle' center='0.1 0.1 0'>
      <HAnimSegment name='l_foot'><Shape><Appearance><Material DEF='Shoe' diffuseColor='0.1 0.1 0.1'/></Appearance>
        <Box size='0.1 0.05 0.2'/></Shape></HAnimSegment>
    </HAnimJoint>
  </HAnimJoint>
</HAnimHumanoid>
<TimeSensor DEF='Walk' cycleInterval='2'/>
<TimeSensor DEF='Walk_Slow' cycleInterval='4'/>
<TimeSensor DEF='Kick' cycleInterval='1'/>
<OrientationInterpolator DEF='A' key='0 1' keyValue='1 0 0 0 1 0 0 0.5'/>
<ROUTE fromNode='Walk' fromField='fraction_changed' toNode='A' toField='set_fraction'/>
<ROUTE fromNode='Walk_Slow' fromField='fraction_changed' toNode='A' toField='set_fraction'/>
<ROUTE fromNode='Kick' fromField='fraction_changed' toNode='A' toField='set_fraction'/>
<ROUTE fromNode='A' fromField='value_changed' toNode='hanim_l_ankle' toField='set_rotation'/>
</Scene></X3D>
)";

/// A copy of xslt/ in `dir`/xsl with `from` replaced by `to` in `file` (which must contain it).
void editedCopy(const TempDir& dir, const std::string& file, const std::string& from, const std::string& to) {
  ::mkdir(dir.file("xsl").c_str(), 0755);
  for (const std::string& f : listDir(kXslt)) writeText(dir.file("xsl/" + f), readText(kXslt + "/" + f));
  std::string text = readText(dir.file("xsl/" + file));
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << file << " no longer contains: " << from;
  text.replace(at, from.size(), to);
  writeText(dir.file("xsl/" + file), text);
}

/// The 1-based line of the first occurrence of `what` in the edited stylesheet.
int lineOf(const TempDir& dir, const std::string& file, const std::string& what) {
  const std::string text = readText(dir.file("xsl/" + file));
  const size_t at = text.find(what);
  return at == std::string::npos ? 0 : int(std::count(text.begin(), text.begin() + long(at), '\n')) + 1;
}

RunResult convert(const TempDir& dir, bool edited) {
  writeText(dir.file("fig.x3d"), kFigure);
  std::vector<std::string> args{kTool, dir.file("fig.x3d"), "-o", dir.file("out"), "--binary", "--force"};
  if (edited) args.insert(args.end(), {"--xslt-dir", dir.file("xsl")});
  return run(args);
}

std::vector<std::string> boneNames(const SkeletonFile& sk) {
  std::vector<std::string> r;
  for (const Bone& b : sk.skeleton.bones) r.push_back(b.name);
  return r;
}

/// OGRE loads the mesh with its skeleton, and every submesh's material is defined.
void expectOgreLoadsItAll(const TempDir& dir, const std::vector<std::string>& materials) {
  OgreOracle ogre(dir.file("out"));
  std::vector<std::string> names;
  for (const OgreOracle::SubmeshMaterial& m : ogre.meshMaterials("fig.mesh")) {
    EXPECT_TRUE(m.defined) << "OGRE finds no material '" << m.material << "' in fig.material";
    names.push_back(m.material);
  }
  EXPECT_EQ(names, materials);
}

}  // namespace

TEST(StylesheetEdits, TheDefaultsTheEditsChange) {
  TempDir dir;
  RunResult r = convert(dir, false);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const SkeletonFile sk = readSkeletonXmlFile(dir.file("out/fig.skeleton.xml"));
  EXPECT_EQ(boneNames(sk), (std::vector<std::string>{"humanoid_root", "l_talocrural"}));
  std::vector<std::string> clips;
  for (const Clip& c : sk.clips) clips.push_back(c.name);
  EXPECT_EQ(clips, (std::vector<std::string>{"Walk", "Walk_Slow", "Kick"}));
  expectOgreLoadsItAll(dir, {"fig/Skin", "fig/Shoe"});
}

TEST(StylesheetEdits, KeepHanim1Names) {
  TempDir dir;
  editedCopy(dir, "skeleton.xsl", R"x(<xsl:param name="keep-names" select="'false'"/>)x",
             R"x(<xsl:param name="keep-names" select="'true'"/>)x");
  RunResult r = convert(dir, true);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err.find("[name.alias]"), std::string::npos) << r.err;
  const SkeletonFile sk = readSkeletonXmlFile(dir.file("out/fig.skeleton.xml"));
  EXPECT_EQ(boneNames(sk), (std::vector<std::string>{"humanoid_root", "l_ankle"}));
  ASSERT_NE(sk.clips.at(0).track("l_ankle"), nullptr);  // the clips follow the names
  expectOgreLoadsItAll(dir, {"fig/Skin", "fig/Shoe"});
  // OGRE plays Walk on the renamed bone: 0.5 rad about X at the end.
  OgreOracle ogre(dir.file("out"));
  for (const OgreBone& b : ogre.pose("fig.skeleton", {{"Walk", 2.0f, 1.0f}}))
    if (b.name == "l_ankle") EXPECT_NEAR(2 * std::acos(std::min(1.0, std::abs(b.orientation.w))), 0.5, 1e-5);
}

TEST(StylesheetEdits, PrefixEveryBone) {
  TempDir dir;
  editedCopy(dir, "skeleton.xsl", R"x(<xsl:attribute name="name">
        <xsl:value-of select="@base"/>)x",
             R"x(<xsl:attribute name="name">
        <xsl:value-of select="concat('fig_', @base)"/>)x");
  RunResult r = convert(dir, true);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const SkeletonFile sk = readSkeletonXmlFile(dir.file("out/fig.skeleton.xml"));
  EXPECT_EQ(boneNames(sk), (std::vector<std::string>{"fig_humanoid_root", "fig_l_talocrural"}));
  EXPECT_EQ(sk.skeleton.bones[1].parent, 0);
  for (const Clip& c : sk.clips) {
    ASSERT_EQ(c.tracks.size(), 1u);
    EXPECT_EQ(c.tracks[0].bone, "fig_l_talocrural");
  }
  expectOgreLoadsItAll(dir, {"fig/Skin", "fig/Shoe"});
}

TEST(StylesheetEdits, ExportOnlyClipsWhoseNameMatches) {
  TempDir dir;
  editedCopy(dir, "skeleton.xsl", R"x(<xsl:for-each select="$clips">)x",
             R"x(<xsl:for-each select="$clips[starts-with(@base, 'Walk')]">)x");
  RunResult r = convert(dir, true);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::vector<std::string> clips;
  for (const Clip& c : readSkeletonXmlFile(dir.file("out/fig.skeleton.xml")).clips) clips.push_back(c.name);
  EXPECT_EQ(clips, (std::vector<std::string>{"Walk", "Walk_Slow"}));
  OgreOracle ogre(dir.file("out"));
  EXPECT_EQ(ogre.animations("fig.skeleton"), (std::vector<std::string>{"Walk", "Walk_Slow"}));
  expectOgreLoadsItAll(dir, {"fig/Skin", "fig/Shoe"});
}

TEST(StylesheetEdits, RenameAMaterial) {
  TempDir dir;
  editedCopy(dir, "mesh.xsl",
             R"x(<xsl:when test="$n = 1"><xsl:value-of select="concat($name, '/', @base)"/></xsl:when>)x",
             R"x(<xsl:when test="$n = 1"><xsl:value-of select="concat('Studio/', $name, '_', @base)"/></xsl:when>)x");
  RunResult r = convert(dir, true);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string script = readText(dir.file("out/fig.material"));
  EXPECT_NE(script.find("material Studio/fig_Skin"), std::string::npos) << script;
  EXPECT_EQ(script.find("material fig/Skin"), std::string::npos) << script;
  expectOgreLoadsItAll(dir, {"Studio/fig_Skin", "Studio/fig_Shoe"});
}

// Edits that cannot give consistent files: the error names the stylesheet line; nothing is written.
TEST(StylesheetEdits, InconsistentEditsAreRefusedAtTheirLine) {
  struct Case {
    const char* what;
    std::string file, from, to, lineOf, message;
  };
  const Case cases[] = {
      {"scaled bone positions", "skeleton.xsl", R"x(<position x="{$b/@x}" y="{$b/@y}" z="{$b/@z}"/>)x",
       R"x(<position x="{$b/@x * 2}" y="{$b/@y * 2}" z="{$b/@z * 2}"/>)x", "<position x=", "is not the bind pose"},
      {"a bone renamed in <bones> only", "skeleton.xsl", R"x(<bone id="{@index}" name="{@name}" h:joint="{@index}">)x",
       R"x(<bone id="{@index}" name="{concat('x_', @name)}" h:joint="{@index}">)x",
       "<boneparent bone=", "there is no such bone"},
      {"a joint left out", "skeleton.xsl", R"x(<xsl:for-each select="$bones">)x",
       R"x(<xsl:for-each select="$bones[@index = 0]">)x", "<bones>", "has no bone"},
      {"an animation with its own length", "skeleton.xsl", R"x(<animation name="{$final}" length="{@length}">)x",
       R"x(<animation name="{$final}" length="{@length * 2}">)x", "<animation name=", "is not its clip's length"},
      {"hand-written tracks", "skeleton.xsl", R"x(<h:tracks clip="{@index}"/>)x", R"x(<track bone="humanoid_root"/>)x",
       "<track bone=", "is not part of what the OGRE writer writes"},
      {"a material name with a space", "mesh.xsl",
       R"x(<submesh material="{translate($material, string($script-unsafe), '________')}")x",
       R"x(<submesh material="{concat($material, ' x')}")x",
       "<submesh material=", "cannot stand in an OGRE .material script"},
      {"two submeshes with one material", "mesh.xsl",
       R"x(<xsl:when test="$n = 1"><xsl:value-of select="concat($name, '/', @base)"/></xsl:when>)x",
       R"x(<xsl:when test="$n = 1"><xsl:value-of select="'Same'"/></xsl:when>)x",
       "<submesh material=", "a second submesh uses the material"},
      {"another skeleton link", "mesh.xsl", R"x(<skeletonlink name="{$skeleton}"/>)x",
       R"x(<skeletonlink name="other.skeleton"/>)x",
       "<skeletonlink name=", "the skeleton is written as 'fig.skeleton'"},
  };
  for (const Case& c : cases) {
    TempDir dir;
    editedCopy(dir, c.file, c.from, c.to);
    RunResult r = convert(dir, true);
    EXPECT_EQ(r.exitCode, 1) << c.what << "\n" << r.err;
    const std::string place =
        dir.file("xsl/" + c.file) + ":" + std::to_string(lineOf(dir, c.file, c.lineOf)) + ": error:";
    EXPECT_NE(r.err.find(place), std::string::npos) << c.what << ": expected " << place << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.what << "\n" << r.err;
    EXPECT_NE(r.err.find("[xslt]"), std::string::npos) << c.what << "\n" << r.err;
    EXPECT_TRUE(listDir(dir.file("out")).empty()) << c.what << ": something was written";
  }
}
