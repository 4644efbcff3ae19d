// The x3d2ogre program (architecture.md §4): options, outputs, exit codes, the JSON report, the
// stylesheets (a user's edited copy changes the output; the security preferences hold), and bad
// input (errors with places, exit 1 or 2, never a crash or a partial output).
#include "core/ogre_xml.h"
#include "tests/support/ogre_oracle.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <fstream>

using namespace hanim;
using namespace hanim::test;

namespace {

const std::string kTool = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";
const std::string kXslt = std::string(HANIM_SOURCE_DIR) + "/xslt";

std::string doc(const std::string& scene) {
  return "<?xml version='1.0' encoding='UTF-8'?>\n<X3D profile='Immersive' version='4.0'>\n<Scene>\n" + scene +
         "\n</Scene>\n</X3D>\n";
}

// A small humanoid with one segment box and one clip.
const std::string kFigure = doc(R"(<HAnimHumanoid name='fig'>
  <HAnimJoint DEF='R' containerField='skeleton' name='humanoid_root' center='0 1 0'>
    <HAnimSegment name='sacrum'><Shape><Appearance><Material diffuseColor='0.5 0.5 0.5'/></Appearance><Box size='0.2 0.2 0.2'/></Shape></HAnimSegment>
    <HAnimJoint DEF='K' name='l_ankle' center='0.1 0.1 0'/>
  </HAnimJoint>
</HAnimHumanoid>
<TimeSensor DEF='Bob' cycleInterval='2'/>
<PositionInterpolator DEF='P' key='0 0.5 1' keyValue='0 0 0 0 0.1 0 0 0 0'/>
<ROUTE fromNode='Bob' fromField='fraction_changed' toNode='P' toField='set_fraction'/>
<ROUTE fromNode='P' fromField='value_changed' toNode='R' toField='set_translation'/>)");

void makeDir(const std::string& d) { ::mkdir(d.c_str(), 0755); }

void copyDir(const std::string& from, const std::string& to) {
  makeDir(to);
  for (const std::string& f : listDir(from)) writeText(to + "/" + f, readText(from + "/" + f));
}

}  // namespace

TEST(X3d2OgreCli, HelpVersionAndUsageErrors) {
  RunResult h = run({kTool, "--help"});
  EXPECT_EQ(h.exitCode, 0);
  EXPECT_NE(h.out.find("--clips-only"), std::string::npos);
  EXPECT_EQ(run({kTool, "--version"}).exitCode, 0);
  EXPECT_EQ(run({kTool}).exitCode, 2);
  EXPECT_EQ(run({kTool, "--bogus", "x.x3d"}).exitCode, 2);
  EXPECT_EQ(run({kTool, "a.x3d", "b.x3d", "--name", "n"}).exitCode, 2);
  EXPECT_EQ(run({kTool, "a.x3d", "-j", "0"}).exitCode, 2);
  RunResult missing = run({kTool, "/nonexistent/file.x3d", "-o", "/tmp"});
  EXPECT_EQ(missing.exitCode, 2);  // unreadable file
  EXPECT_NE(missing.err.find("/nonexistent/file.x3d"), std::string::npos);
}

TEST(X3d2OgreCli, WritesTheThreeFilesOgreAcceptsThemAndBytesAreDeterministic) {
  TempDir dir;
  writeText(dir.file("fig.x3d"), kFigure);
  RunResult r = run({kTool, dir.file("fig.x3d"), "-o", dir.file("out"), "--binary"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* f : {"fig.mesh.xml", "fig.skeleton.xml", "fig.material", "fig.mesh", "fig.skeleton"})
    EXPECT_TRUE(fileExists(dir.file("out/") + f)) << f;
  // The 1.x name l_ankle became l_talocrural, with a note.
  EXPECT_NE(r.err.find("note: joint 'l_ankle'"), std::string::npos) << r.err;
  SkeletonFile sk = readSkeletonXmlFile(dir.file("out/fig.skeleton.xml"));
  EXPECT_GE(sk.skeleton.find("l_talocrural"), 0);
  OgreOracle ogre(dir.file("out"));
  EXPECT_EQ(ogre.animations("fig.skeleton"), std::vector<std::string>{"Bob"});
  // t = 1 s: translation (0, 0.1, 0) on top of the centre (0, 1, 0).
  auto bones = ogre.pose("fig.skeleton", {{"Bob", 1.0f, 1.0f}});
  EXPECT_NEAR(bones[0].position.y, 1.1, 1e-6);
  // Existing outputs need --force; with it the bytes are the same.
  const std::string before = readText(dir.file("out/fig.skeleton.xml")) + readText(dir.file("out/fig.mesh.xml"));
  RunResult again = run({kTool, dir.file("fig.x3d"), "-o", dir.file("out")});
  EXPECT_EQ(again.exitCode, 2);
  EXPECT_NE(again.err.find("--force"), std::string::npos);
  ASSERT_EQ(run({kTool, dir.file("fig.x3d"), "-o", dir.file("out"), "--force"}).exitCode, 0);
  EXPECT_EQ(readText(dir.file("out/fig.skeleton.xml")) + readText(dir.file("out/fig.mesh.xml")), before);
}

TEST(X3d2OgreCli, ClipsOnlyNameKeepNamesAndJsonReport) {
  TempDir dir;
  writeText(dir.file("fig.x3d"), kFigure);
  RunResult r = run({kTool, dir.file("fig.x3d"), "-o", dir.path(), "--clips-only", "--name", "Lib", "--keep-names",
                     "--report", "json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fileExists(dir.file("Lib.skeleton.xml")));
  EXPECT_FALSE(fileExists(dir.file("Lib.mesh.xml")));
  EXPECT_FALSE(fileExists(dir.file("Lib.material")));
  EXPECT_GE(readSkeletonXmlFile(dir.file("Lib.skeleton.xml")).skeleton.find("l_ankle"), 0);
  nlohmann::json j = nlohmann::json::parse(r.out);
  const auto& f = j.at("files").at(0);
  EXPECT_EQ(f.at("status"), "converted");
  EXPECT_EQ(f.at("humanoid"), "fig");
  EXPECT_EQ(f.at("joints"), 2);
  EXPECT_EQ(f.at("bones"), 2);
  EXPECT_EQ(f.at("clips").at(0).at("name"), "Bob");
  EXPECT_DOUBLE_EQ(f.at("clips").at(0).at("length").get<double>(), 2.0);
  // Keys: 0, 1, 2 s; no rotation so no extra keys: 3 keys in 1 track.
  EXPECT_EQ(f.at("clips").at(0).at("keys"), 3);
  EXPECT_TRUE(f.at("diagnostics").is_array());
}

TEST(X3d2OgreCli, FolderInputInParallel) {
  TempDir dir;
  makeDir(dir.file("in"));
  writeText(dir.file("in/a.x3d"), kFigure);
  writeText(dir.file("in/b.x3d"), kFigure);
  writeText(dir.file("in/c.x3d"), doc("<Shape><Box/></Shape>"));  // no humanoid
  RunResult r = run({kTool, dir.file("in"), "-o", dir.file("out"), "-j", "2"});
  EXPECT_EQ(r.exitCode, 1);  // c.x3d fails, the others convert
  EXPECT_TRUE(fileExists(dir.file("out/a.skeleton.xml")));
  EXPECT_TRUE(fileExists(dir.file("out/b.skeleton.xml")));
  EXPECT_FALSE(fileExists(dir.file("out/c.skeleton.xml")));
  EXPECT_NE(r.err.find("c.x3d: error: no humanoid"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("\r"), std::string::npos) << "no progress bar when stderr is not a terminal";
}

// The structural mapping is the stylesheet's: an edited copy changes the output.
TEST(X3d2OgreCli, EditedStylesheetChangesTheOutput) {
  TempDir dir;
  writeText(dir.file("fig.x3d"), kFigure);
  copyDir(kXslt, dir.file("xsl"));
  std::string sk = readText(dir.file("xsl/skeleton.xsl"));
  const size_t at = sk.find("blendmode=\"average\"");
  ASSERT_NE(at, std::string::npos);
  sk.replace(at, 19, "blendmode=\"cumulative\"");
  writeText(dir.file("xsl/skeleton.xsl"), sk);
  ASSERT_EQ(run({kTool, dir.file("fig.x3d"), "-o", dir.file("a")}).exitCode, 0);
  ASSERT_EQ(run({kTool, dir.file("fig.x3d"), "-o", dir.file("b"), "--xslt-dir", dir.file("xsl")}).exitCode, 0);
  EXPECT_FALSE(readSkeletonXmlFile(dir.file("a/fig.skeleton.xml")).cumulative);
  EXPECT_TRUE(readSkeletonXmlFile(dir.file("b/fig.skeleton.xml")).cumulative);
  // Meshes are untouched by that edit.
  EXPECT_EQ(readText(dir.file("a/fig.mesh.xml")), readText(dir.file("b/fig.mesh.xml")));
}

// A stylesheet that produces an invalid skeleton is an error, not a bad file.
TEST(X3d2OgreCli, BrokenStylesheetOutputIsAnError) {
  TempDir dir;
  writeText(dir.file("fig.x3d"), kFigure);
  copyDir(kXslt, dir.file("xsl"));
  std::string sk = readText(dir.file("xsl/skeleton.xsl"));
  sk.replace(sk.find("<bonehierarchy>"), 15, "<bonehierarchyX>");
  sk.replace(sk.find("</bonehierarchy>"), 16, "</bonehierarchyX>");
  writeText(dir.file("xsl/skeleton.xsl"), sk);
  RunResult r = run({kTool, dir.file("fig.x3d"), "-o", dir.file("o"), "--xslt-dir", dir.file("xsl")});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("[xslt]"), std::string::npos) << r.err;
  EXPECT_TRUE(listDir(dir.file("o")).empty());
}

// The mesh stylesheet maps structure and leaves placeholders for the bulk lists C++ writes
// (docs/x3d2ogre.md): a stylesheet that drops or duplicates one is an error, and nothing is written.
TEST(X3d2OgreCli, MissingOrDuplicatedBulkPlaceholderIsAnError) {
  for (const bool duplicate : {false, true}) {
    TempDir dir;
    writeText(dir.file("fig.x3d"), kFigure);
    copyDir(kXslt, dir.file("xsl"));
    std::string me = readText(dir.file("xsl/mesh.xsl"));
    const std::string ph = "<h:vertices submesh=\"{@index}\"/>";
    const size_t at = me.find(ph);
    ASSERT_NE(at, std::string::npos);
    me.replace(at, ph.size(), duplicate ? ph + ph : std::string());
    writeText(dir.file("xsl/mesh.xsl"), me);
    RunResult r = run({kTool, dir.file("fig.x3d"), "-o", dir.file("o"), "--xslt-dir", dir.file("xsl")});
    EXPECT_EQ(r.exitCode, 1) << (duplicate ? "duplicated" : "missing") << "\n" << r.err;
    EXPECT_NE(r.err.find("[xslt]"), std::string::npos) << r.err;
    EXPECT_TRUE(listDir(dir.file("o")).empty());
  }
}

// Security preferences: no file writes, no folder creation, no reads outside the stylesheet folder.
TEST(X3d2OgreCli, StylesheetsCannotWriteFilesOrReadOutside) {
  TempDir dir;
  writeText(dir.file("fig.x3d"), kFigure);
  writeText(dir.file("secret.txt"), "<secret>s3cret</secret>");
  copyDir(kXslt, dir.file("xsl"));
  std::string sk = readText(dir.file("xsl/skeleton.xsl"));
  const std::string writer = R"(<xsl:template match="/"><exsl:document xmlns:exsl="http://exslt.org/common" href=")" +
                             dir.file("made/evil.xml") + R"("><x/></exsl:document><skeleton/></xsl:template>)";
  std::string w = sk;
  const std::string root = "<xsl:template match=\"/\">";
  ASSERT_NE(w.find(root), std::string::npos);
  w.replace(w.find(root), root.size(), writer + "<xsl:template match=\"/unused\">");
  writeText(dir.file("xsl/skeleton.xsl"), w);
  RunResult r = run({kTool, dir.file("fig.x3d"), "-o", dir.file("o"), "--xslt-dir", dir.file("xsl")});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_FALSE(fileExists(dir.file("made/evil.xml")));
  EXPECT_FALSE(fileExists(dir.file("made")));

  std::string rd = sk;
  const std::string top = "<skeleton blendmode=\"average\" h:humanoid=\"{$hi}\">";
  ASSERT_NE(rd.find(top), std::string::npos);
  rd.replace(rd.find(top), top.size(),
             top + "<xsl:attribute name=\"leak\"><xsl:value-of select=\"document('" + dir.file("secret.txt") +
                 "')\"/></xsl:attribute>");
  writeText(dir.file("xsl/skeleton.xsl"), rd);
  RunResult r2 = run({kTool, dir.file("fig.x3d"), "-o", dir.file("o2"), "--xslt-dir", dir.file("xsl")});
  EXPECT_EQ(r2.exitCode, 1) << r2.err;
  if (fileExists(dir.file("o2/fig.skeleton.xml"))) {
    EXPECT_EQ(readText(dir.file("o2/fig.skeleton.xml")).find("s3cret"), std::string::npos);
  }
}

// Bad input: a clear diagnostic with file:line:col and a rule, exit 1 (2 for unreadable), no output.
TEST(X3d2OgreCli, BadInputNeverCrashesAndWritesNothing) {
  TempDir dir;
  const std::string figure = kFigure;
  struct Case {
    std::string name, text, rule;
    int exit;
  };
  std::vector<Case> cases = {
      {"notxml", "this is not XML at all", "[format]", 1},  // neither XML nor VRML: what it is not, not an XML error
      {"notx3d", "<?xml version='1.0'?><html><body/></html>", "[x3d]", 1},
      {"truncated", figure.substr(0, figure.size() / 2), "[xml]", 1},
      {"bomb",
       "<?xml version='1.0'?><!DOCTYPE X3D [<!ENTITY a 'aaaaaaaaaa'><!ENTITY b "
       "'&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;'><!ENTITY c '&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;'>]>"
       "<X3D><Scene><WorldInfo title='&c;'/></Scene></X3D>",
       "[xml.entity]", 1},
      {"external",
       "<?xml version='1.0'?><!DOCTYPE X3D [<!ENTITY x SYSTEM 'file:///etc/passwd'>]><X3D><Scene><WorldInfo "
       "title='&x;'/></Scene></X3D>",
       "[xml", 1},  // [xml] or [xml.entity]: refused either way; /etc/passwd is never read
      {"route",
       figure.substr(0, figure.find("</Scene>")) +
           "<ROUTE fromNode='P' fromField='value_changed' toNode='Ghost' toField='translation'/>\n</Scene></X3D>",
       "[x3d.route]", 1},
      {"nan",
       doc("<HAnimHumanoid name='n'><HAnimJoint containerField='skeleton' name='humanoid_root' center='0 NaN "
           "0'/></HAnimHumanoid>"),
       "[x3d.number]", 1},
      {"inf",
       doc("<HAnimHumanoid name='n'><HAnimJoint containerField='skeleton' name='humanoid_root' center='0 1e999 "
           "0'/></HAnimHumanoid>"),
       "[x3d.number]", 1},
      {"negative",
       doc("<HAnimHumanoid name='n'><HAnimJoint containerField='skeleton' name='humanoid_root'><HAnimSegment "
           "name='sacrum'><Shape><IndexedFaceSet coordIndex='0 1 -5 -1'>"
           "<Coordinate point='0 0 0 1 0 0 0 1 "
           "0'/></IndexedFaceSet></Shape></HAnimSegment></HAnimJoint></HAnimHumanoid>"),
       "[x3d.geometry.index]", 1},
      {"range",
       doc("<HAnimHumanoid name='n'><HAnimJoint containerField='skeleton' name='humanoid_root'><HAnimSegment "
           "name='sacrum'><Shape><IndexedFaceSet coordIndex='0 1 7 -1'>"
           "<Coordinate point='0 0 0 1 0 0 0 1 "
           "0'/></IndexedFaceSet></Shape></HAnimSegment></HAnimJoint></HAnimHumanoid>"),
       "[x3d.geometry.index]", 1},
      {"skinrange",
       doc("<HAnimHumanoid name='n'><HAnimJoint containerField='skeleton' name='humanoid_root' skinCoordIndex='0 9' "
           "skinCoordWeight='1 1'/>"
           "<Coordinate DEF='C' containerField='skinCoord' point='0 0 0 1 0 0 0 1 0'/><Shape "
           "containerField='skin'><IndexedFaceSet coordIndex='0 1 2'>"
           "<Coordinate USE='C'/></IndexedFaceSet></Shape></HAnimHumanoid>"),
       "[skin.index-range]", 1},
  };
  // A 20 MB attribute (libxml2's attribute limit is 10 MB without XML_PARSE_HUGE).
  cases.push_back({"hugeattr", doc("<WorldInfo title='" + std::string(20u << 20, 'x') + "'/>"), "[xml]", 1});
  for (const Case& c : cases) {
    const std::string in = dir.file(c.name + ".x3d"), out = dir.file("out_" + c.name);
    writeText(in, c.text);
    RunResult r = run({kTool, in, "-o", out});
    EXPECT_EQ(r.exitCode, c.exit) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.rule), std::string::npos) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(in + ":"), std::string::npos) << c.name << ": " << r.err;
    EXPECT_TRUE(listDir(out).empty()) << c.name << " left output";
  }
  // 1 GB (sparse) file: refused by size before it is read.
  const std::string big = dir.file("big.x3d");
  {
    int fd = ::open(big.c_str(), O_CREAT | O_WRONLY, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::ftruncate(fd, off_t(1) << 30), 0);
    ::close(fd);
  }
  RunResult r = run({kTool, big, "-o", dir.file("out_big")});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("[limit]"), std::string::npos) << r.err;
  // The line/column of a bad number is the element's.
  RunResult nan = run({kTool, dir.file("nan.x3d"), "-o", dir.file("o_nan")});
  EXPECT_NE(nan.err.find("nan.x3d:4:"), std::string::npos) << nan.err;
}
