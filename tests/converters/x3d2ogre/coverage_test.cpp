// Coverage (docs/x3d2ogre.md "Coverage"): every HAnimHumanoid, Joint, Segment, Site, Displacer,
// Motion, TimeSensor and interpolator of the input is in the output or named in a diagnostic.
// The number of such elements is counted independently (XPath over the input text) and every
// claim is checked against the output: a bone or clip of that name exists, a diagnostic of that
// rule names the node. Over every corpus file, the samples, and a hand-made file with one of each
// construct whose expected fate is listed by hand.
#include "converters/x3d2ogre/conversion.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/xpath.h>

#include <algorithm>
#include <map>
#include <set>

using namespace hanim;
using namespace hanim::test;

namespace {

/// Elements of interest in X3D text, outside prototype declarations and not USEs.
size_t countNodesOfInterest(const std::string& text) {
  xmlDocPtr doc = xmlReadMemory(text.data(), int(text.size()), "in.x3d", nullptr, XML_PARSE_NONET | XML_PARSE_NOENT);
  EXPECT_NE(doc, nullptr);
  if (!doc) return 0;
  xmlXPathContextPtr ctx = xmlXPathNewContext(doc);
  const char* expr =
      "//*[not(@USE) and not(ancestor::ProtoDeclare) and not(ancestor::ExternProtoDeclare) and ("
      "name()='HAnimHumanoid' or name()='HAnimJoint' or name()='HAnimSegment' or name()='HAnimSite' or "
      "name()='HAnimDisplacer' or name()='HAnimMotion' or name()='TimeSensor' or name()='EaseInEaseOut' or "
      "substring(name(), string-length(name()) - 11) = 'Interpolator' or "
      "(name()='ProtoInstance' and (@name='Humanoid' or @name='Joint' or @name='Segment' or @name='Site' or "
      "@name='Displacer')))]";
  xmlXPathObjectPtr r = xmlXPathEvalExpression(reinterpret_cast<const xmlChar*>(expr), ctx);
  const size_t n = r && r->nodesetval ? size_t(r->nodesetval->nodeNr) : 0;
  xmlXPathFreeObject(r);
  xmlXPathFreeContext(ctx);
  xmlFreeDoc(doc);
  return n;
}

bool hasDiagnostic(const Diagnostics& d, const x3d::CoverageEntry& e) {
  for (const Diagnostic& x : d.items) {
    if (x.rule != e.name) continue;
    const bool here = x.file == e.place.file && x.line == e.place.line && x.column == e.place.column;
    // A humanoid's note on its sites and the warning on a humanoid not converted stand for its nodes.
    if (here || (!e.node.empty() && x.node == e.node) || e.name == "hanim.site" || e.name == "hanim.multiple")
      return true;
  }
  return false;
}

/// Every claim of the coverage holds, the count matches the input, nothing is unaccounted for.
void expectAccountedFor(const x3d::Conversion& c, const Diagnostics& d, const std::string& text) {
  const auto& cov = c.summary.coverage;
  // nodes of Inline'd and ExternProto files are listed with their own file
  const size_t here = size_t(std::count_if(
      cov.begin(), cov.end(), [&](const x3d::CoverageEntry& e) { return e.place.file == c.summary.input; }));
  EXPECT_EQ(here, countNodesOfInterest(text));
  std::vector<std::string> bones, clips;
  for (const Bone& b : c.skeleton.skeleton.bones) bones.push_back(b.name);
  for (const Clip& k : c.skeleton.clips) clips.push_back(k.name);
  const auto has = [](const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  for (const x3d::CoverageEntry& e : cov) {
    const std::string what = e.type + " '" + e.node + "' (line " + std::to_string(e.place.line) + ")";
    EXPECT_FALSE(e.in.empty()) << what;
    EXPECT_NE(e.name, "x3d.unaccounted") << what;
    if (e.in == "bone") {
      EXPECT_TRUE(has(bones, e.name)) << what;
    }
    if (e.in == "clip" || e.in == "track") {
      EXPECT_TRUE(has(clips, e.name)) << what << " " << e.name;
    }
    if (e.in == "skeleton") {
      EXPECT_EQ(e.name, c.baseName);
    }
    if (e.in == "submesh") {
      bool found = false;
      for (const SubMesh& s : c.mesh.submeshes) found = found || s.material == e.name;
      EXPECT_TRUE(found) << what << " material " << e.name;
    }
    if (e.in == "diagnostic") {
      EXPECT_TRUE(hasDiagnostic(d, e)) << what << " [" << e.name << "]";
    }
  }
  for (const Diagnostic& x : d.items) EXPECT_NE(x.rule, "x3d.unaccounted") << x.format();
}

TEST(Coverage, EveryCorpusFile) {
  const std::string dir = corpusFile("x3d");
  if (dir.empty()) GTEST_SKIP() << "corpus not available";
  size_t files = 0;
  for (const std::string& name : listDir(dir)) {
    if (name.size() < 4 || name.substr(name.size() - 4) != ".x3d") continue;
    SCOPED_TRACE(name);
    Diagnostics d;
    try {
      const x3d::Conversion c = x3d::convertX3d(dir + "/" + name, {}, d);
      expectAccountedFor(c, d, readText(dir + "/" + name));
      ++files;
    } catch (const InputError& e) {
      EXPECT_EQ(e.diagnostic.rule, "humanoid.missing") << e.diagnostic.format();  // the animation-only file
    }
  }
  EXPECT_GE(files, 12u);
}

TEST(Coverage, TheSamples) {
  for (const char* name : {"Mira", "Tomas"}) {
    const std::string path = std::string(HANIM_SOURCE_DIR) + "/samples/humanoids/" + name + ".x3d";
    Diagnostics d;
    const x3d::Conversion c = x3d::convertX3d(path, {}, d);
    expectAccountedFor(c, d, readText(path));
  }
}

// One of each construct; the fate of each node is listed by hand below.
const char* kFeatures = R"(<?xml version='1.0' encoding='UTF-8'?>
<X3D profile='Immersive' version='4.0'><Scene>
<HAnimHumanoid DEF='hanim_A' name='A' version='2.0'>
  <HAnimJoint DEF='A_root' containerField='skeleton' name='humanoid_root' center='0 1 0'>
    <HAnimSegment DEF='A_pelvis' name='pelvis'>
      <Shape><Box size='0.3 0.2 0.2'/></Shape>
      <HAnimSite DEF='A_crotch_pt' name='crotch_pt' translation='0 0.9 0'/>
      <HAnimJoint DEF='A_head' name='skullbase' center='0 1.6 0'/>
    </HAnimSegment>
    <HAnimSegment DEF='A_sacrum' name='sacrum'/>
    <HAnimJoint DEF='A_hip' name='l_hip' center='0.1 0.9 0'>
      <HAnimSegment DEF='A_thigh' name='l_thigh'>
        <Shape><IndexedLineSet coordIndex='0 1'><Coordinate point='0.1 0.9 0 0.1 0.5 0'/></IndexedLineSet></Shape>
        <HAnimDisplacer DEF='A_bulge' name='l_thigh_bulge' coordIndex='0' displacements='0 0 0.01'/>
      </HAnimSegment>
    </HAnimJoint>
  </HAnimJoint>
  <HAnimSegment DEF='A_loose' name='l_calf' containerField='segments'><Shape><Box/></Shape></HAnimSegment>
</HAnimHumanoid>
<HAnimJoint DEF='Stray' name='x_stray'/>
<HAnimHumanoid DEF='hanim_B' name='B' version='2.0'>
  <HAnimJoint DEF='B_root' containerField='skeleton' name='humanoid_root'/>
</HAnimHumanoid>
<Transform DEF='Globe'><Shape><Sphere/></Shape></Transform>
<TimeSensor DEF='Walk' cycleInterval='2' loop='true'/>
<ScalarInterpolator DEF='Ease' key='0 1' keyValue='0 1'/>
<OrientationInterpolator DEF='HipTurn' key='0 1' keyValue='1 0 0 0 1 0 0 1'/>
<OrientationInterpolator DEF='HipTurn2' key='0 1' keyValue='1 0 0 0 1 0 0 0.5'/>
<SplinePositionInterpolator DEF='Spline' key='0 1' keyValue='0 0 0 0 0.1 0'/>
<ROUTE fromNode='Walk' fromField='fraction_changed' toNode='Ease' toField='set_fraction'/>
<ROUTE fromNode='Ease' fromField='value_changed' toNode='HipTurn' toField='set_fraction'/>
<ROUTE fromNode='HipTurn' fromField='value_changed' toNode='A_hip' toField='set_rotation'/>
<ROUTE fromNode='Walk' fromField='fraction_changed' toNode='HipTurn2' toField='set_fraction'/>
<ROUTE fromNode='HipTurn2' fromField='value_changed' toNode='A_hip' toField='set_rotation'/>
<ROUTE fromNode='Walk' fromField='fraction_changed' toNode='Spline' toField='set_fraction'/>
<ROUTE fromNode='Spline' fromField='value_changed' toNode='A_root' toField='set_translation'/>
<TimeSensor DEF='Other' loop='true'/>
<OrientationInterpolator DEF='BTurn' key='0 1' keyValue='0 1 0 0 0 1 0 1'/>
<ROUTE fromNode='Other' fromField='fraction_changed' toNode='BTurn' toField='set_fraction'/>
<ROUTE fromNode='BTurn' fromField='value_changed' toNode='B_root' toField='set_rotation'/>
<TimeSensor DEF='Spin' loop='true'/>
<OrientationInterpolator DEF='GlobeTurn' key='0 1' keyValue='0 1 0 0 0 1 0 3'/>
<ROUTE fromNode='Spin' fromField='fraction_changed' toNode='GlobeTurn' toField='set_fraction'/>
<ROUTE fromNode='GlobeTurn' fromField='value_changed' toNode='Globe' toField='set_rotation'/>
<PositionInterpolator DEF='Orphan' key='0 1' keyValue='0 0 0 1 1 1'/>
</Scene></X3D>
)";

std::map<std::string, std::pair<std::string, std::string>> fates(const x3d::Conversion& c) {
  std::map<std::string, std::pair<std::string, std::string>> m;
  for (const x3d::CoverageEntry& e : c.summary.coverage) m[e.node] = {e.in, e.name};
  return m;
}

TEST(Coverage, EachConstructHasItsFate) {
  Diagnostics d;
  const x3d::Conversion c = x3d::convertX3dText(kFeatures, "feat.x3d", {}, d);
  expectAccountedFor(c, d, kFeatures);
  auto f = fates(c);
  using P = std::pair<std::string, std::string>;
  EXPECT_EQ(f["hanim_A"], P("skeleton", "feat"));
  EXPECT_EQ(f["A_root"], P("bone", "humanoid_root"));
  EXPECT_EQ(f["A_head"], P("bone", "skullbase"));  // a joint inside a segment is a bone
  EXPECT_EQ(f["A_hip"], P("bone", "l_hip"));
  EXPECT_EQ(f["A_pelvis"].first, "submesh");
  EXPECT_EQ(f["A_sacrum"], P("empty", ""));                     // no geometry: nothing to convert
  EXPECT_EQ(f["A_thigh"], P("diagnostic", "mesh.ignored"));     // lines are not a surface
  EXPECT_EQ(f["A_loose"], P("diagnostic", "hanim.outside"));    // a segment in no joint
  EXPECT_EQ(f["A_crotch_pt"], P("diagnostic", "hanim.site"));   // OGRE has no feature points
  EXPECT_EQ(f["A_bulge"], P("diagnostic", "hanim.displacer"));  // no pose animation is written
  EXPECT_EQ(f["Stray"], P("diagnostic", "hanim.outside"));      // a joint in no humanoid
  EXPECT_EQ(f["hanim_B"], P("diagnostic", "hanim.multiple"));   // the second humanoid
  EXPECT_EQ(f["B_root"], P("diagnostic", "hanim.multiple"));    // ... its joints
  EXPECT_EQ(f["Other"], P("diagnostic", "hanim.multiple"));     // ... and its clip
  EXPECT_EQ(f["BTurn"], P("diagnostic", "hanim.multiple"));
  EXPECT_EQ(f["Walk"], P("clip", "Walk"));
  EXPECT_EQ(f["Ease"], P("track", "Walk"));             // the time warp shaped the keys
  EXPECT_EQ(f["Spline"], P("diagnostic", "x3d.lost"));  // drives a joint, not followed
  EXPECT_EQ(f["Spin"], P("diagnostic", "x3d.unused"));  // animates a Transform
  EXPECT_EQ(f["GlobeTurn"], P("diagnostic", "x3d.unused"));
  EXPECT_EQ(f["Orphan"], P("diagnostic", "x3d.unused"));  // nothing drives it
  // Two interpolators of Walk on l_hip's rotation: one is the track, the other is named.
  const std::set<P> hips{f["HipTurn"], f["HipTurn2"]};
  EXPECT_EQ(hips, (std::set<P>{P("track", "Walk"), P("diagnostic", "clip.conflict")}));
  EXPECT_EQ(c.summary.coverage.size(), 23u);
}

TEST(Coverage, ClipsOnlySkipsTheSegments) {
  Diagnostics d;
  x3d::ConvertOptions o;
  o.clipsOnly = true;
  const x3d::Conversion c = x3d::convertX3dText(kFeatures, "feat.x3d", o, d);
  expectAccountedFor(c, d, kFeatures);
  auto f = fates(c);
  using P = std::pair<std::string, std::string>;
  EXPECT_EQ(f["A_pelvis"], P("skipped", "--clips-only"));
  EXPECT_EQ(f["A_thigh"], P("skipped", "--clips-only"));
  EXPECT_EQ(f["A_crotch_pt"], P("skipped", "--clips-only"));
  EXPECT_EQ(f["A_bulge"], P("skipped", "--clips-only"));
  for (const Diagnostic& x : d.items) EXPECT_TRUE(x.rule != "hanim.site" && x.rule != "hanim.displacer") << x.format();
  EXPECT_EQ(f["A_loose"], P("diagnostic", "hanim.outside"));
}

TEST(Coverage, TheReportListsEveryNode) {
  TempDir dir;
  writeText(dir.file("feat.x3d"), kFeatures);
  const RunResult r = run({std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre", dir.file("feat.x3d"), "-o",
                           dir.file("out"), "--report", "json"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"coverage\""), std::string::npos);
  EXPECT_NE(r.out.find("\"nodes\": 23"), std::string::npos) << r.out.substr(0, 2000);
  EXPECT_NE(r.out.find("\"rule\": \"hanim.displacer\""), std::string::npos);
  EXPECT_NE(r.err.find("feat.x3d:14:9: warning: HAnimDisplacer 'A_bulge' of segment 'A_thigh' is not converted"),
            std::string::npos)
      << r.err;
}

}  // namespace
