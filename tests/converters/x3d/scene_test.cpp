// The X3D scene loader (converters/x3d_scene.h): DEF/USE, ProtoInstance expansion with fieldValue
// and IS/connect, ExternProtoDeclare to a local file, Inline, ROUTE resolution, typed fields and
// the places diagnostics point at.
#include "converters/x3d/scene.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::x3d;
using namespace hanim::test;

namespace {

std::string wrap(const std::string& body) {
  return "<?xml version='1.0' encoding='UTF-8'?>\n<X3D profile='Immersive' version='4.0'>\n<head><component "
         "name='HAnim' level='1'/></head>\n<Scene>\n" +
         body + "\n</Scene>\n</X3D>\n";
}

const Node* findDef(const Scene& s, const std::string& def) {
  for (const Node* n : s.allNodes())
    if (n->def == def) return n;
  return nullptr;
}

bool hasRule(const Diagnostics& d, const std::string& rule) {
  for (const auto& i : d.items)
    if (i.rule == rule) return true;
  return false;
}

}  // namespace

TEST(X3dScene, HeaderFieldsAndPlaces) {
  auto s = Scene::loadMemory(wrap("<Transform DEF='T' translation='1 2 3'>\n  <Shape/>\n</Transform>"), "mem.x3d");
  EXPECT_EQ(s->version, "4.0");
  EXPECT_EQ(s->profile, "Immersive");
  ASSERT_EQ(s->components.size(), 1u);
  EXPECT_EQ(s->components[0], std::make_pair(std::string("HAnim"), 1));
  const Node* t = findDef(*s, "T");
  ASSERT_NE(t, nullptr);
  // Line 5: the XML declaration, <X3D>, <head>, <Scene> come first. Column 1: the tag starts the line.
  EXPECT_EQ(t->place.line, 5);
  EXPECT_EQ(t->place.column, 1);
  EXPECT_EQ(t->place.file, "mem.x3d");
  ASSERT_EQ(t->children.size(), 1u);
  EXPECT_EQ(t->children[0]->place.line, 6);
  EXPECT_EQ(t->children[0]->place.column, 3);
  EXPECT_EQ(t->children[0]->containerField, "children");
  EXPECT_EQ(t->field("translation")->value, "1 2 3");
}

TEST(X3dScene, DefaultContainerFieldsAndUse) {
  auto s =
      Scene::loadMemory(wrap("<Shape DEF='S'><Appearance><Material/></Appearance><IndexedFaceSet coordIndex='0 1 2'>"
                             "<Coordinate DEF='C' point='0 0 0 1 0 0 0 1 0'/></IndexedFaceSet></Shape>"
                             "<Shape><IndexedFaceSet><Coordinate USE='C'/></IndexedFaceSet></Shape>"),
                        "mem.x3d");
  const Node* shape = findDef(*s, "S");
  ASSERT_NE(shape, nullptr);
  EXPECT_EQ(shape->childrenIn("appearance").size(), 1u);
  ASSERT_EQ(shape->childrenIn("geometry").size(), 1u);
  const Node* coord = shape->childrenIn("geometry")[0]->childrenIn("coord")[0];
  EXPECT_EQ(coord->type, "Coordinate");
  // The second shape's Coordinate is a USE of the same node.
  const Node* second = s->root->children[1];
  const Node* ifs = second->childrenIn("geometry")[0];
  ASSERT_EQ(ifs->children.size(), 1u);
  EXPECT_EQ(ifs->children[0]->use, coord);
  EXPECT_EQ(ifs->childrenIn("coord")[0], coord);
  EXPECT_EQ(parseMFVec3f(*coord->field("point")).size(), 3u);
}

TEST(X3dScene, UnknownUseIsAWarningWithItsPlace) {
  auto s = Scene::loadMemory(wrap("<Group>\n<Shape USE='Nope'/></Group>"), "mem.x3d");
  ASSERT_TRUE(hasRule(s->diagnostics, "x3d.use"));
  EXPECT_EQ(s->diagnostics.items[0].line, 6);
  EXPECT_TRUE(s->root->children[0]->children.empty());
}

TEST(X3dScene, ProtoInstanceExpandsWithFieldValuesDefaultsAndIs) {
  const std::string body = R"(<ProtoDeclare name='Joint'>
 <ProtoInterface>
  <field name='name' type='SFString' accessType='inputOutput' value=''/>
  <field name='center' type='SFVec3f' accessType='inputOutput' value='0 0 0'/>
  <field name='rotation' type='SFRotation' accessType='inputOutput' value='0 0 1 0'/>
  <field name='children' type='MFNode' accessType='inputOutput'/>
 </ProtoInterface>
 <ProtoBody>
  <Transform DEF='Inner'><IS><connect nodeField='center' protoField='center'/><connect nodeField='rotation' protoField='rotation'/><connect nodeField='children' protoField='children'/></IS></Transform>
 </ProtoBody>
</ProtoDeclare>
<ProtoInstance name='Joint' DEF='hanim_l_hip'>
 <fieldValue name='name' value='l_hip'/>
 <fieldValue name='center' value='0.1 0.9 0'/>
 <fieldValue name='children'><ProtoInstance name='Joint' DEF='hanim_l_knee'><fieldValue name='name' value='l_knee'/></ProtoInstance></fieldValue>
</ProtoInstance>
<ROUTE fromNode='hanim_l_hip' fromField='rotation_changed' toNode='hanim_l_knee' toField='set_rotation'/>)";
  auto s = Scene::loadMemory(wrap(body), "mem.x3d");
  EXPECT_FALSE(s->diagnostics.hasErrors()) << s->diagnostics.format();
  const Node* hip = s->defs.at("hanim_l_hip");
  EXPECT_EQ(hip->type, "Joint");
  EXPECT_TRUE(hip->fromProto);
  EXPECT_EQ(hip->field("name")->value, "l_hip");
  EXPECT_FALSE(hip->field("name")->fromDefault);
  EXPECT_EQ(hip->field("rotation")->value, "0 0 1 0");
  EXPECT_TRUE(hip->field("rotation")->fromDefault);
  ASSERT_EQ(hip->childrenIn("children").size(), 1u);
  const Node* knee = hip->childrenIn("children")[0];
  EXPECT_EQ(knee->field("name")->value, "l_knee");
  EXPECT_EQ(knee->field("center")->value, "0 0 0");  // the interface default
  // The body is kept under the instance; IS copied the instance's centre into it.
  ASSERT_EQ(hip->childrenIn(kProtoBodyField).size(), 1u);
  const Node* inner = hip->childrenIn(kProtoBodyField)[0];
  EXPECT_EQ(inner->type, "Transform");
  EXPECT_EQ(inner->field("center")->value, "0.1 0.9 0");
  ASSERT_EQ(inner->connects.size(), 3u);
  EXPECT_EQ(inner->connects[0].instance, hip);
  EXPECT_NE(inner->scope, 0);
  // Body DEFs are in their own scope, not the main file's.
  EXPECT_EQ(s->defs.count("Inner"), 0u);
  ASSERT_EQ(s->routes.size(), 1u);
  EXPECT_EQ(s->routes[0].from, hip);
  EXPECT_EQ(s->routes[0].to, knee);
}

TEST(X3dScene, ExternProtoFromALocalFileAndRoutesInsideTheBody) {
  TempDir dir;
  writeText(dir.file("anim.x3d"), wrap(R"(<ProtoDeclare name='Walk'><ProtoInterface>
<field name='cycleInterval' type='SFTime' accessType='inputOutput' value='2'/>
<field name='hip_changed' type='SFRotation' accessType='outputOnly'/></ProtoInterface>
<ProtoBody><Group><TimeSensor DEF='Clock'><IS><connect nodeField='cycleInterval' protoField='cycleInterval'/></IS></TimeSensor>
<OrientationInterpolator DEF='Hip' key='0 1' keyValue='1 0 0 0 1 0 0 1'><IS><connect nodeField='value_changed' protoField='hip_changed'/></IS></OrientationInterpolator></Group>
<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='Hip' toField='set_fraction'/></ProtoBody></ProtoDeclare>)"));
  writeText(
      dir.file("main.x3d"),
      wrap(
          R"(<ExternProtoDeclare name='Walk' url='"missing.x3d#Walk" "https://example.com/anim.x3d#Walk" "anim.x3d#Walk"'>
<field name='cycleInterval' type='SFTime' accessType='inputOutput'/><field name='hip_changed' type='SFRotation' accessType='outputOnly'/></ExternProtoDeclare>
<ProtoInstance DEF='ANIM' name='Walk'/>)"));
  auto s = Scene::load(dir.file("main.x3d"));
  const Node* anim = s->defs.at("ANIM");
  ASSERT_NE(anim->field("cycleInterval"), nullptr);
  EXPECT_EQ(anim->field("cycleInterval")->value, "2");
  const Node* clock = nullptr;
  for (const Node* n : s->allNodes())
    if (n->type == "TimeSensor") clock = n;
  ASSERT_NE(clock, nullptr);
  EXPECT_EQ(clock->field("cycleInterval")->value, "2");
  EXPECT_EQ(clock->place.file, dir.file("anim.x3d"));
  ASSERT_EQ(s->routes.size(), 1u);
  EXPECT_EQ(s->routes[0].from, clock);
  EXPECT_NE(s->routes[0].scope, 0);
}

TEST(X3dScene, UnresolvableExternProtoWarns) {
  auto s =
      Scene::loadMemory(wrap("<ExternProtoDeclare name='W' url='\"nothere.x3d#W\"'/><ProtoInstance DEF='A' name='W'/>"),
                        "/tmp/none/mem.x3d");
  EXPECT_TRUE(hasRule(s->diagnostics, "x3d.externproto"));
  EXPECT_EQ(s->defs.at("A")->type, "W");
}

TEST(X3dScene, InlineOfLocalFilesAndMissingOnes) {
  TempDir dir;
  writeText(dir.file("part.x3d"), wrap("<Shape DEF='InPart'><Box/></Shape>"));
  writeText(dir.file("main.x3d"),
            wrap("<Inline DEF='I' url='\"part.x3d\"'/>\n<Inline url='\"gone.x3d\" \"http://x.org/gone.x3d\"'/>"));
  auto s = Scene::load(dir.file("main.x3d"));
  const Node* in = s->defs.at("I");
  ASSERT_EQ(in->children.size(), 1u);
  EXPECT_EQ(in->children[0]->type, "Shape");
  EXPECT_EQ(in->children[0]->place.file, dir.file("part.x3d"));
  EXPECT_EQ(s->defs.count("InPart"), 0u);  // Inline scope is separate
  ASSERT_TRUE(hasRule(s->diagnostics, "x3d.inline"));
  EXPECT_EQ(s->diagnostics.items.back().line, 6);
  EXPECT_EQ(s->diagnostics.items.back().severity, Severity::Warning);
}

TEST(X3dScene, RouteToAMissingNodeWarnsAndIsUnresolved) {
  auto s = Scene::loadMemory(wrap("<TimeSensor DEF='T'/>\n<ROUTE fromNode='T' fromField='fraction_changed' "
                                  "toNode='Ghost' toField='set_fraction'/>"),
                             "m.x3d");
  ASSERT_EQ(s->routes.size(), 1u);
  EXPECT_EQ(s->routes[0].to, nullptr);
  ASSERT_TRUE(hasRule(s->diagnostics, "x3d.route"));
  EXPECT_EQ(s->diagnostics.items[0].line, 6);
}

TEST(X3dScene, NotX3dAndNotXml) {
  try {
    Scene::loadMemory("<html><body/></html>", "page.html");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.rule, "x3d");
  }
  try {
    Scene::loadMemory("<X3D><Scene>", "cut.x3d");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.rule, "xml");
    EXPECT_GT(e.diagnostic.line, 0);
  }
  try {
    Scene::loadMemory("<X3D/>", "noscene.x3d");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.rule, "x3d");
  }
}

TEST(X3dScene, TypedParsers) {
  Place p{"f.x3d", 3, 7};
  EXPECT_EQ(parseSFVec3f(Field{"c", " 1, 2.5,-3 ", p}), glm::dvec3(1, 2.5, -3));
  EXPECT_EQ(parseSFRotation(Field{"r", "0 1 0 +1.5", p}), glm::dvec4(0, 1, 0, 1.5));
  EXPECT_EQ(parseMFInt32(Field{"i", "0 1 2 -1, 3", p}), (std::vector<int32_t>{0, 1, 2, -1, 3}));
  EXPECT_EQ(parseMFColor(Field{"c", "1 0 0 0 1 0", p}, 3)[1], glm::dvec4(0, 1, 0, 1));
  EXPECT_EQ(parseMFString(Field{"u", "\"a b\" \"c\\\"d\"", p}), (std::vector<std::string>{"a b", "c\"d"}));
  EXPECT_EQ(parseMFString(Field{"u", "bare.x3d", p}), (std::vector<std::string>{"bare.x3d"}));
  EXPECT_TRUE(parseSFBool(Field{"b", "TRUE", p}));
  for (const char* bad : {"1 2", "1 2 nan", "1 inf 2", "1 2 x", "1e999 0 0"}) {
    try {
      parseSFVec3f(Field{"center", bad, p});
      FAIL() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.diagnostic.rule, "x3d.number");
      EXPECT_EQ(e.diagnostic.line, 3);
      EXPECT_EQ(e.diagnostic.column, 7);
    }
  }
  EXPECT_THROW(parseMFInt32(Field{"i", "1.5", p}), InputError);
  EXPECT_THROW(parseMFVec3f(Field{"p", "1 2 3 4", p}), InputError);
}

TEST(X3dScene, LoadsEveryXmlCorpusFile) {
  for (const char* f :
       {"x3d/BoxMan.x3d", "x3d/JinLOA4.x3d", "x3d/JoeHAnimKick1a.x3d", "x3d/HAnim1SpecificationLOA3Animation.x3d"}) {
    const std::string path = corpusFile(f);
    if (path.empty()) GTEST_SKIP() << "corpus not available";
    auto s = Scene::load(path);
    EXPECT_GT(s->allNodes().size(), 50u) << f;
    for (const Route& r : s->routes) EXPECT_TRUE(r.from && r.to) << f << ": " << r.fromNode << " -> " << r.toNode;
  }
}
