// The module loader (pha-spec.md R4.4/R4.5, R5.1/R5.2, D4.5, D4.9, D4.11; R11.4 rootDir): ROOT,
// dotted names to files, the order of clip-file kinds, nothing outside ROOT, read once, no deep
// recursion.
#include "pha/loader.h"
#include "pha/cli/program.h"
#include "tests/pha/support/pha_fixture.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::pha::test;
namespace fs = std::filesystem;

namespace {

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

Program load(const std::string& entry, Diagnostics& d, LoadOptions lo = {}) { return loadProgram(entry, lo, d); }

}  // namespace

TEST(Loader, RootDefaultsToTheFilesFolderAndNamesAreItsPathD4_9) {
  Root r;
  r.writeClips("feet/Steps.skeleton.xml", {swingClip("left_step", 1.0f, "l_hip", 10)});
  r.write("programs/daily/Morning.pha",
          module("<procedure name=\"main\"><call name=\"x\" duration=\"1\"/></procedure>"));
  Diagnostics d;
  // ROOT = the file's folder by default: the module is then called plain "Morning"
  Program p = load(r.path() + "/programs/daily/Morning.pha", d);
  EXPECT_EQ(p.root, r.path() + "/programs/daily");
  EXPECT_EQ(p.modules[0].dottedName, "Morning");
  // with --root, its dotted name is its path from ROOT
  LoadOptions lo;
  lo.root = r.path() + "/";
  p = load(r.path() + "/programs/daily/Morning.pha", d, lo);
  EXPECT_EQ(p.root, r.path());
  EXPECT_EQ(p.modules[0].dottedName, "programs.daily.Morning");
  EXPECT_EQ(dottedNameOf(r.path() + "/programs/daily/Morning.pha", r.path()), "programs.daily.Morning");
  EXPECT_EQ(dottedNameOf("/elsewhere/Other.pha", r.path()), "Other");  // outside ROOT: its bare name
}

TEST(Loader, RootFromTheConfigurationR11_4) {
  Root r;
  r.writeClips("lib/feet/Steps.skeleton.xml", {swingClip("left_step", 1.0f, "l_hip", 10)});
  r.write("lib/Main.pha", module("<load src=\"feet.Steps\"/>\n<procedure name=\"main\"><call name=\"left_step\" "
                                 "duration=\"1\"/></procedure>"));
  r.write("conf/pha.config.xml",
          "<phaConfig><rootDir value=\"../lib\"/><model value=\"M.mesh\"/><material value=\"Skin\"/>"
          "<transition value=\"1\"/><file value=\"Main.pha\"/><colour value=\"x\"/></phaConfig>");
  Diagnostics d;
  const Config c = readConfig(r.path() + "/conf/pha.config.xml", d);
  EXPECT_EQ(c.rootDir, r.path() + "/conf/../lib");        // relative to the configuration's folder
  EXPECT_EQ(c.file, r.path() + "/conf/../lib/Main.pha");  // relative to rootDir
  EXPECT_EQ(c.model, "M.mesh");
  EXPECT_EQ(c.material, "Skin");
  EXPECT_EQ(c.transition, 1);
  ASSERT_EQ(d.items.size(), 1u);  // unknown settings are warnings
  EXPECT_EQ(d.items[0].severity, Severity::Warning);
  LoadOptions lo;
  lo.config = c;
  const Program p = load(c.file, d, lo);
  EXPECT_FALSE(d.hasErrors()) << d.format();
  EXPECT_EQ(p.clipFiles.size(), 1u);
  EXPECT_EQ(p.clipFiles[0].source, "feet/Steps.skeleton.xml");
  Diagnostics bad;
  r.write("conf/bad.xml", "<phaConfig><transition value=\"4\"/></phaConfig>");
  readConfig(r.path() + "/conf/bad.xml", bad);
  EXPECT_TRUE(contains(bad.format(), "transition=\"4\" must be 1, 2 or 3")) << bad.format();
}

TEST(Loader, ClipFileKindsInOrderR4_4) {
  Root r;
  r.writeClips("c/A.skeleton.xml", {swingClip("a", 1.0f, "l_hip", 10)});
  r.write("c/A.x3d", "<X3D/>");
  r.write("c/B.skeleton", "binary");
  r.write("M.pha", module("<load src=\"c.A\"/>\n<load src=\"c.B\"/>\n<procedure name=\"main\"><call name=\"a\" "
                          "duration=\"1\"/></procedure>"));
  Diagnostics d;
  const Program p = load(r.path() + "/M.pha", d);
  const std::string e = d.format();
  // .skeleton.xml wins over .x3d, and the choice is reported
  EXPECT_TRUE(
      contains(e, "M.pha:3:1: note: clip file 'c.A' is read from 'c/A.skeleton.xml' (also present: 'c/A.x3d') [R4.4]"))
      << e;
  EXPECT_EQ(p.clipFiles[0].source, "c/A.skeleton.xml");
  // a binary .skeleton that OgreXMLConverter cannot read is named, not silently skipped
  EXPECT_TRUE(contains(e, "M.pha:4:1: error: clip file '" + r.path() + "/c/B.skeleton' cannot be used")) << e;
  EXPECT_TRUE(contains(e, "[ogre.convert]")) << e;
}

TEST(Loader, BinaryClipFilesAreReadThroughOgreXmlConverterR4_4) {
  Root r;
  const std::string xml = r.writeClips("c/A.skeleton.xml", {swingClip("a", 1.0f, "l_hip", 10)});
  const auto conv =
      hanim::test::run({"OgreXMLConverter", "-q", "-log", r.path() + "/ogre.log", xml, r.path() + "/c/B.skeleton"});
  ASSERT_EQ(conv.exitCode, 0) << conv.err;
  r.write("M.pha", module("<load src=\"c.B\"/>\n<procedure name=\"main\"><call name=\"a\" "
                          "duration=\"1\"/></procedure>"));
  Diagnostics d;
  const Program p = load(r.path() + "/M.pha", d);
  ASSERT_FALSE(d.hasErrors()) << d.format();
  ASSERT_EQ(p.clipFiles.size(), 1u);
  ASSERT_TRUE(p.clipFiles[0].data);
  const SkeletonFile direct = readSkeletonXmlFile(xml);
  const Clip& a = direct.clips.at(0);
  const Clip& b = p.clipFiles[0].data->clips.at(0);
  EXPECT_EQ(b.name, "a");
  EXPECT_FLOAT_EQ(b.length, a.length);
  ASSERT_EQ(b.tracks.size(), a.tracks.size());
  for (size_t t = 0; t < a.tracks.size(); ++t) {
    ASSERT_EQ(b.tracks[t].keys.size(), a.tracks[t].keys.size());
    for (size_t k = 0; k < a.tracks[t].keys.size(); ++k) {
      const glm::quat qa = a.tracks[t].keys[k].pose.rotation, qb = b.tracks[t].keys[k].pose.rotation;
      EXPECT_NEAR(std::abs(glm::dot(qa, qb)), 1.0f, 1e-6f);  // the same rotation (either sign)
      EXPECT_NEAR(b.tracks[t].keys[k].time, a.tracks[t].keys[k].time, 1e-6f);
    }
  }
}

TEST(Loader, X3dClipFilesGoThroughThePluggableConverterR4_4) {
  Root r;
  r.write("c/K.x3d", "<X3D/>");
  r.write("M.pha",
          module("<load src=\"c.K\"/>\n<procedure name=\"main\"><call name=\"kick\" duration=\"2\"/></procedure>"));
  Diagnostics d;
  load(r.path() + "/M.pha", d);  // no converter given
  EXPECT_TRUE(contains(d.format(), "is X3D, and this build of pha has no X3D converter")) << d.format();
  // a converter (here a stand-in returning one 3 s clip) makes the file usable
  LoadOptions lo;
  std::vector<std::string> asked;
  lo.x3dClips = [&](const std::string& path) {
    asked.push_back(path);
    SkeletonFile f;
    f.skeleton = legSkeleton();
    f.clips.push_back(swingClip("kick", 3.0f, "r_hip", 40));
    return f;
  };
  Diagnostics d2;
  const Program p = load(r.path() + "/M.pha", d2, lo);
  EXPECT_FALSE(d2.hasErrors()) << d2.format();
  EXPECT_EQ(asked, std::vector<std::string>{r.path() + "/c/K.x3d"});
  const auto tl = link(p, {}, d2);
  ASSERT_TRUE(tl) << d2.format();
  EXPECT_EQ(tl->files[0].source, "c/K.x3d");
  EXPECT_NEAR(tl->instances[0].rate, 1.5, 1e-12);  // 3 s in 2 ticks x 1 s
}

TEST(Loader, RealX3dClipFileWithThisBuildsConverter) {
  const std::string joe = hanim::test::corpusFile("x3d/JoeKick.x3d");
  if (joe.empty()) GTEST_SKIP() << "shared corpus not present";
  const X3dClipLoader convert = pha::cli::x3dClipLoader();
  if (!convert) GTEST_SKIP() << "built without the converters library";
  Root r;
  fs::create_directories(r.path() + "/kicks");
  fs::copy_file(joe, r.path() + "/kicks/JoeKick.x3d");
  r.write("M.pha", module("<load src=\"kicks.JoeKick\"/>\n<procedure name=\"lib\"><call name=\"kicks.JoeKick.none\" "
                          "duration=\"1\"/></procedure>"));
  LoadOptions lo;
  lo.x3dClips = convert;
  Diagnostics d;
  const Program p = load(r.path() + "/M.pha", d, lo);
  ASSERT_EQ(p.clipFiles.size(), 1u);
  ASSERT_TRUE(p.clipFiles[0].data) << d.format();
  ASSERT_FALSE(p.clipFiles[0].data->clips.empty());
  const Clip& kick = p.clipFiles[0].data->clips[0];
  r.write("M.pha", module("<load src=\"kicks.JoeKick\"/>\n<procedure name=\"main\"><call name=\"" + kick.name +
                              "\" duration=\"2\"/></procedure>",
                          0.5));
  Diagnostics d2;
  const auto tl = link(load(r.path() + "/M.pha", d2, lo), {}, d2);
  ASSERT_TRUE(tl) << d2.format();
  EXPECT_NEAR(tl->instances[0].rate, kick.length / 1.0, 1e-9);  // its natural length played in 2 x 0.5 s
}

// Every X3D encoding is a clip file kind (after .skeleton.xml, .skeleton and .x3d, in the order
// of clipFileExtensions): each goes to the converter, which tells the encoding by content.
TEST(Loader, X3dClipFilesInEveryEncodingGoThroughTheConverterR4_4) {
  for (const char* ext : {".x3dv", ".wrl", ".x3dz", ".x3dvz", ".wrz", ".x3d.gz", ".x3dv.gz", ".wrl.gz"}) {
    SCOPED_TRACE(ext);
    Root r;
    r.write(std::string("c/K") + ext, "#VRML V2.0 utf8\n");
    r.write("M.pha",
            module("<load src=\"c.K\"/>\n<procedure name=\"main\"><call name=\"kick\" duration=\"2\"/></procedure>"));
    LoadOptions lo;
    std::vector<std::string> asked;
    lo.x3dClips = [&](const std::string& path) {
      asked.push_back(path);
      SkeletonFile f;
      f.skeleton = legSkeleton();
      f.clips.push_back(swingClip("kick", 3.0f, "r_hip", 40));
      return f;
    };
    Diagnostics d;
    const Program p = load(r.path() + "/M.pha", d, lo);
    EXPECT_FALSE(d.hasErrors()) << d.format();
    EXPECT_EQ(asked, std::vector<std::string>{r.path() + "/c/K" + ext});
    ASSERT_EQ(p.clipFiles.size(), 1u);
    EXPECT_EQ(p.clipFiles[0].source, std::string("c/K") + ext);
  }
  // .x3d before .wrl, and the choice is reported
  Root r;
  r.write("c/A.x3d", "<X3D/>");
  r.write("c/A.wrl", "#VRML V2.0 utf8\n");
  r.write("M.pha",
          module("<load src=\"c.A\"/>\n<procedure name=\"lib\"><call name=\"x\" duration=\"1\"/></procedure>"));
  LoadOptions lo;
  lo.x3dClips = [](const std::string&) { return SkeletonFile{}; };
  Diagnostics d;
  const Program p = load(r.path() + "/M.pha", d, lo);
  EXPECT_TRUE(contains(d.format(), "note: clip file 'c.A' is read from 'c/A.x3d' (also present: 'c/A.wrl') [R4.4]"))
      << d.format();
}

// The same clips from a corpus file and from its gzipped ClassicVRML translation by tovrmlx3d
// (view3dscene's converter, an independent writer) under the name .x3dv.gz, through this build's
// converter.
TEST(Loader, GzippedClassicVrmlClipFileGivesTheClipsOfItsXmlR4_4) {
  const std::string joe = hanim::test::corpusFile("x3d/JoeKick.x3d");
  if (joe.empty()) GTEST_SKIP() << "shared corpus not present";
  const X3dClipLoader convert = pha::cli::x3dClipLoader();
  if (!convert) GTEST_SKIP() << "built without the converters library";
  if (hanim::test::run({"sh", "-c", "command -v tovrmlx3d"}).exitCode != 0) GTEST_SKIP() << "tovrmlx3d not installed";
  Root r;
  fs::create_directories(r.path() + "/kicks");
  fs::copy_file(joe, r.path() + "/kicks/Xml.x3d");
  const hanim::test::RunResult t = hanim::test::run(
      {"sh", "-c", "tovrmlx3d \"$0\" --encoding classic | gzip -c > \"$1\"", joe, r.path() + "/kicks/Classic.x3dv.gz"});
  ASSERT_EQ(t.exitCode, 0) << t.err;
  r.write("M.pha", module("<load src=\"kicks.Xml\"/>\n<load src=\"kicks.Classic\"/>\n<procedure name=\"lib\"><call "
                          "name=\"kicks.Xml.none\" duration=\"1\"/></procedure>"));
  LoadOptions lo;
  lo.x3dClips = convert;
  Diagnostics d;
  const Program p = load(r.path() + "/M.pha", d, lo);
  ASSERT_EQ(p.clipFiles.size(), 2u);
  ASSERT_TRUE(p.clipFiles[0].data) << d.format();
  ASSERT_TRUE(p.clipFiles[1].data) << d.format();
  EXPECT_EQ(p.clipFiles[1].source, "kicks/Classic.x3dv.gz");
  const auto& xml = p.clipFiles[0].data->clips;
  const auto& classic = p.clipFiles[1].data->clips;
  ASSERT_FALSE(xml.empty());
  ASSERT_EQ(xml.size(), classic.size());
  for (size_t i = 0; i < xml.size(); ++i) {
    SCOPED_TRACE(xml[i].name);
    EXPECT_EQ(xml[i].name, classic[i].name);
    EXPECT_NEAR(xml[i].length, classic[i].length, 1e-6);
    ASSERT_EQ(xml[i].tracks.size(), classic[i].tracks.size());
    for (size_t k = 0; k < xml[i].tracks.size(); ++k) {
      EXPECT_EQ(xml[i].tracks[k].bone, classic[i].tracks[k].bone);
      const Transform a = sampleTrack(xml[i].tracks[k], 0.5f * xml[i].length);
      const Transform b = sampleTrack(classic[i].tracks[k], 0.5f * classic[i].length);
      EXPECT_NEAR(glm::length(a.translation - b.translation), 0.0f, 1e-5f);
      EXPECT_NEAR(std::abs(glm::dot(a.rotation, b.rotation)), 1.0f, 1e-5f);
    }
  }
}

TEST(Loader, MissingAndBrokenTargetsAreReportedWhereNamedD4_11) {
  Root r;
  r.write("bad/NotPha.pha", "<html/>");
  r.write("bad/Broken.skeleton.xml", "<skeleton><bones>");
  r.write("M.pha",
          module("<include src=\"lib.Nowhere\"/>\n<load src=\"clips.Nowhere\"/>\n<include src=\"bad.NotPha\"/>\n"
                 "<load src=\"bad.Broken\"/>\n<procedure name=\"main\"><call name=\"x\" duration=\"1\"/></procedure>"));
  Diagnostics d;
  load(r.path() + "/M.pha", d);
  const std::string e = d.format();
  // Each says which ROOT was searched, where it came from and how to change it.
  EXPECT_TRUE(contains(e, "M.pha:3:1: error: module 'lib.Nowhere' not found: there is no file '" + r.path() +
                              "/lib/Nowhere.pha'; ROOT is '" + r.path() +
                              "' (the program's folder); give --root DIR or set rootDir in pha.config.xml [R4.5]"))
      << e;
  EXPECT_TRUE(contains(e, "M.pha:4:1: error: clip file 'clips.Nowhere' not found: tried")) << e;
  // every kind of clip file, in the order of clipFileExtensions
  EXPECT_TRUE(contains(e, "tried '" + r.path() + "/clips/Nowhere.skeleton.xml', '" + r.path() +
                              "/clips/Nowhere.skeleton', '" + r.path() + "/clips/Nowhere.x3d', '" + r.path() +
                              "/clips/Nowhere.x3dv', '" + r.path() + "/clips/Nowhere.wrl', "))
      << e;
  EXPECT_TRUE(contains(e, "/clips/Nowhere.wrl.gz' and '" + r.path() + "/clips/Nowhere.bvh'; ROOT is '" + r.path() +
                              "' (the program's folder)"))
      << e;
  EXPECT_TRUE(contains(e, "NotPha.pha:1:1: error: the root element must be 'pha', not 'html' [R4.2]")) << e;
  EXPECT_TRUE(contains(
      e, "M.pha:5:1: note: '" + r.path() + "/bad/NotPha.pha' (included here) is not a valid PHA module [D4.11]"))
      << e;
  EXPECT_TRUE(contains(e, "M.pha:6:1: error: clip file '" + r.path() + "/bad/Broken.skeleton.xml' cannot be used:"))
      << e;
  // the unresolved call x is not reported on top: its load failed
  EXPECT_FALSE(contains(e, "unknown name 'x'")) << e;
}

TEST(Loader, NothingOutsideRootD4_5) {
  Root r, outside;
  outside.write("secret.pha", module("<procedure name=\"p\"><call name=\"x\" duration=\"1\"/></procedure>"));
  outside.writeClips("clips/S.skeleton.xml", {swingClip("x", 1.0f, "l_hip", 10)});
  fs::create_symlink(outside.path() + "/secret.pha", r.path() + "/evil.pha");
  fs::create_symlink(outside.path() + "/clips", r.path() + "/linked");
  // a link that stays inside ROOT is fine
  r.writeClips("real/In.skeleton.xml", {swingClip("y", 1.0f, "l_hip", 10)});
  fs::create_symlink(r.path() + "/real", r.path() + "/alias");
  r.write("M.pha", module("<include src=\"evil\"/>\n<load src=\"linked.S\"/>\n<load src=\"alias.In\"/>\n"
                          "<load src=\"../../etc/passwd\"/>\n<include src=\"/abs\"/>\n"
                          "<procedure name=\"main\"><call name=\"y\" duration=\"1\"/></procedure>"));
  Diagnostics d;
  const Program p = load(r.path() + "/M.pha", d);
  const std::string e = d.format();
  EXPECT_TRUE(contains(e, "M.pha:3:1: error: '" + r.path() + "/evil.pha' resolves to '" +
                              fs::canonical(outside.path()).string() + "/secret.pha', outside ROOT '" + r.path() +
                              "'; links that leave ROOT are refused [D4.5]"))
      << e;
  EXPECT_TRUE(contains(e, "M.pha:4:1: error: '" + r.path() + "/linked/S.skeleton.xml' resolves to")) << e;
  EXPECT_TRUE(contains(e, "M.pha:6:1: error: src=\"../../etc/passwd\": '..' cannot be used")) << e;
  EXPECT_TRUE(contains(e, "M.pha:7:1: error: src=\"/abs\": an absolute path cannot be used")) << e;
  EXPECT_EQ(p.modules.size(), 1u);  // the secret module was never read
  ASSERT_EQ(p.clipFiles.size(), 1u);
  EXPECT_EQ(p.clipFiles[0].source, "alias/In.skeleton.xml");
}

TEST(Loader, EachModuleAndClipFileIsReadOnceR5_1R5_2) {
  Root r;
  r.writeClips("c/S.skeleton.xml", {swingClip("x", 1.0f, "l_hip", 10)});
  r.write("B.pha", module("<load src=\"c.S\"/>\n<include src=\"C\"/>\n<procedure name=\"b\"><call name=\"x\" "
                          "duration=\"1\"/></procedure>"));
  r.write("C.pha", module("<load src=\"c.S\"/>\n<include src=\"B\"/>\n<include src=\"M\"/>\n<procedure "
                          "name=\"c\"><call name=\"x\" duration=\"1\"/></procedure>"));
  r.write("M.pha",
          module("<load src=\"c.S\"/>\n<include src=\"B\"/>\n<include src=\"C\"/>\n<procedure name=\"main\"><call "
                 "name=\"b\" duration=\"1\"/><call name=\"c\" duration=\"1\"/></procedure>"));
  Diagnostics d;
  const Program p = load(r.path() + "/M.pha", d);
  EXPECT_FALSE(d.hasErrors()) << d.format();
  EXPECT_EQ(p.modules.size(), 3u);        // M, B, C — M included back by C is the same module
  EXPECT_EQ(p.clipFiles.size(), 1u);      // loaded by all three, read once
  EXPECT_EQ(p.includeTargets[2][1], 0u);  // C's include of M points at the entry
}

TEST(Loader, TenThousandModuleIncludeChainUsesNoDeepRecursion) {
  Root r;
  r.writeClips("c/S.skeleton.xml", {swingClip("x", 1.0f, "l_hip", 10)});
  const int n = 10000;
  for (int i = 0; i < n; ++i) {
    const std::string next =
        i + 1 < n ? "<include src=\"m.M" + std::to_string(i + 1) + "\"/>\n" : "<load src=\"c.S\"/>\n";
    const std::string callee = i + 1 < n ? "s" + std::to_string(i + 1) : "x";
    r.write("m/M" + std::to_string(i) + ".pha",
            module(next + "<procedure name=\"s" + std::to_string(i) + "\"><call name=\"" + callee +
                   "\" duration=\"1\"/></procedure>"));
  }
  r.write(
      "Main.pha",
      module("<include src=\"m.M0\"/>\n<procedure name=\"main\">\n  <call name=\"s0\" duration=\"4\"/>\n</procedure>"));
  Diagnostics d;
  LoadOptions lo;
  lo.root = r.path();
  const auto t0 = std::chrono::steady_clock::now();
  const Program p = load(r.path() + "/Main.pha", d, lo);
  EXPECT_EQ(p.modules.size(), size_t(n) + 1);
  EXPECT_FALSE(d.hasErrors()) << d.format().substr(0, 2000);
  // The procedure chain is 10,001 deep: over the default nesting limit, reported (not a crash) ...
  EXPECT_FALSE(link(p, {}, d));
  EXPECT_TRUE(contains(d.format(), "this call nests procedures 257 deep")) << d.format().substr(0, 2000);
  // ... and with the limit raised, linked: one clip at the bottom, stretched to 4 ticks through
  // 10,000 factors of 1.
  Diagnostics d2;
  LinkOptions o;
  o.limits.maxDepth = 10001;
  const auto tl = link(p, o, d2);
  ASSERT_TRUE(tl) << d2.format().substr(0, 2000);
  ASSERT_EQ(tl->instances.size(), 1u);
  EXPECT_NEAR(tl->instances[0].ticks, 4.0, 1e-12);
  EXPECT_EQ(tl->pathOf(tl->instances[0]).size(), size_t(n) + 1);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("seconds", std::to_string(s));
}
