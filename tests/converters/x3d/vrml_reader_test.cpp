// The ClassicVRML / VRML97 reader (converters/x3d/vrml_reader.h) through the one scene loader: the
// headers and PROFILE/COMPONENT/UNIT/META, every field type as the XML encoding's text, DEF/USE,
// PROTO with IS, EXTERNPROTO (a local file; none: the interface alone, with a warning), ROUTE,
// IMPORT/EXPORT, Inline of .wrl/.x3dv/.x3d alike, the same scene as the XML encoding of the same
// file, and syntax errors and limits at their line and column.
#include "converters/x3d/vrml_reader.h"
#include "converters/x3d/scene.h"
#include "converters/x3d/scene_input.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <functional>

using namespace hanim;
using namespace hanim::x3d;
using namespace hanim::test;

namespace {

const Node* findDef(const Scene& s, const std::string& def) {
  for (const Node* n : s.allNodes())
    if (n->def == def && !n->use) return n;
  return nullptr;
}

const Diagnostic* findRule(const Diagnostics& d, const std::string& rule) {
  for (const auto& i : d.items)
    if (i.rule == rule) return &i;
  return nullptr;
}

/// The error loading `text` throws (fails the test when it loads).
Diagnostic errorOf(const std::string& text, const LoadOptions& lo = {}) {
  try {
    Scene::loadMemory(text, "bad.wrl", lo);
  } catch (const InputError& e) {
    return e.diagnostic;
  }
  ADD_FAILURE() << "loaded without an error:\n" << text;
  return {};
}

/// The scene as a text: every node (type, DEF or USE, containerField, fields in order), depth first.
std::string shape(const Scene& s) {
  std::string out;
  std::function<void(const Node*, int)> walk = [&](const Node* n, int depth) {
    out += std::string(size_t(depth) * 2, ' ') + n->type;
    if (n->use) out += " USE " + n->use->def;
    if (!n->def.empty()) out += " DEF " + n->def;
    out += " [" + n->containerField + "]";
    for (const Field& f : n->fields) out += " " + f.name + "='" + f.value + "'" + (f.fromDefault ? "(default)" : "");
    out += "\n";
    for (const Node* c : n->children) walk(c, depth + 1);
  };
  walk(s.root, 0);
  for (const Route& r : s.routes)
    out += "ROUTE " + r.fromNode + "." + r.fromField + " TO " + r.toNode + "." + r.toField +
           (r.from && r.to ? "" : " (unresolved)") + "\n";
  return out;
}

}  // namespace

TEST(VrmlReader, X3dHeaderStatementsAndVersion) {
  auto s = Scene::loadMemory(
      "#X3D V4.0 utf8\nPROFILE Immersive\nCOMPONENT HAnim:1\nCOMPONENT Text : 2\nUNIT length centimetre 0.01\n"
      "META \"creator\" \"the tests\"\nGroup { }\n",
      "h.x3dv");
  EXPECT_EQ(s->encoding, Encoding::Classic);
  EXPECT_EQ(s->version, "4.0");
  EXPECT_EQ(s->profile, "Immersive");
  ASSERT_EQ(s->components.size(), 2u);
  EXPECT_EQ(s->components[0], std::make_pair(std::string("HAnim"), 1));
  EXPECT_EQ(s->components[1], std::make_pair(std::string("Text"), 2));
  ASSERT_EQ(s->root->children.size(), 1u);
  EXPECT_EQ(s->root->children[0]->type, "Group");
  // line 7, column 1
  EXPECT_EQ(s->root->children[0]->place.line, 7);
  EXPECT_EQ(s->root->children[0]->place.column, 1);

  auto v = Scene::loadMemory("#VRML V2.0 utf8\nGroup {}\n", "v.wrl");
  EXPECT_EQ(v->encoding, Encoding::Vrml97);
  EXPECT_EQ(v->version, "");  // VRML97 has no X3D version

  const Diagnostic d = errorOf("#X3D V2.0 utf8\nGroup {}\n");
  EXPECT_EQ(d.rule, "vrml");
  EXPECT_EQ(d.line, 1);
  EXPECT_EQ(d.column, 1);
}

// Every field type in the XML encoding's text: commas are white space, comments are dropped, hex
// integers become decimal, TRUE/FALSE become true/false, an SFString loses its quotes and escapes,
// MFStrings keep theirs; an MF value with one element may omit its brackets.
TEST(VrmlReader, FieldValuesAreTheXmlEncodingsText) {
  auto s = Scene::loadMemory(R"(#X3D V3.3 utf8
DEF T Transform { translation 1, 2,3 rotation 0 1 0 # the axis, then
  1.5
  scale +2 .5 -.25 }
DEF F IndexedFaceSet { coordIndex [ 0x0 0X1F -0x2 -1 ] solid FALSE ccw TRUE
  coord DEF C Coordinate { point [ 0 0 0, 1 0 0, 0 1 0, ] } }
DEF W WorldInfo { title "say \"hi\" \\o/" info [ "one" "two, three" ] }
DEF I Inline { url "a.wrl" load FALSE }
DEF P PixelTexture { image 2 1 3 0xFF0000 0x00ff00 }
DEF S Switch { whichChoice -1 choice [ ] }
DEF B BooleanSequencer { key [ 0 1 ] keyValue [ TRUE FALSE ] }
)",
                             "f.x3dv");
  const Node* t = findDef(*s, "T");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(parseSFVec3f(*t->field("translation")), glm::dvec3(1, 2, 3));
  EXPECT_EQ(parseSFRotation(*t->field("rotation")), glm::dvec4(0, 1, 0, 1.5));
  EXPECT_EQ(parseSFVec3f(*t->field("scale")), glm::dvec3(2, 0.5, -0.25));
  // A run of numbers is the XML encoding's text: one space between numbers, whatever the
  // commas, line breaks and comments between them; numbers as written.
  EXPECT_EQ(t->field("translation")->value, "1 2 3");
  EXPECT_EQ(t->field("rotation")->value, "0 1 0 1.5");
  EXPECT_EQ(t->field("scale")->value, "+2 .5 -.25");
  const Node* f = findDef(*s, "F");
  EXPECT_EQ(f->field("coordIndex")->value, "0 31 -2 -1");
  EXPECT_EQ(parseMFInt32(*f->field("coordIndex")), (std::vector<int32_t>{0, 31, -2, -1}));
  EXPECT_EQ(f->field("solid")->value, "false");
  EXPECT_FALSE(parseSFBool(*f->field("solid")));
  EXPECT_TRUE(parseSFBool(*f->field("ccw")));
  const Node* c = findDef(*s, "C");
  EXPECT_EQ(c->containerField, "coord");
  EXPECT_EQ(parseMFVec3f(*c->field("point")).size(), 3u);
  EXPECT_EQ(c->field("point")->value, "0 0 0 1 0 0 0 1 0");
  const Node* w = findDef(*s, "W");
  EXPECT_EQ(w->field("title")->value, "say \"hi\" \\o/");
  EXPECT_EQ(parseMFString(*w->field("info")), (std::vector<std::string>{"one", "two, three"}));
  const Node* i = findDef(*s, "I");
  EXPECT_EQ(i->field("url")->value, "\"a.wrl\"");  // an MFString without brackets stays an MFString
  EXPECT_EQ(parseMFString(*i->field("url")), std::vector<std::string>{"a.wrl"});
  EXPECT_EQ(findDef(*s, "P")->field("image")->value, "2 1 3 16711680 65280");
  const Node* sw = findDef(*s, "S");
  EXPECT_EQ(sw->field("whichChoice")->value, "-1");
  EXPECT_EQ(sw->field("choice"), nullptr);  // an empty node list is no field
  EXPECT_TRUE(sw->children.empty());
  EXPECT_EQ(findDef(*s, "B")->field("keyValue")->value, "true false");
  // The field's own place: 'rotation' is on line 2, column 38.
  EXPECT_EQ(t->field("rotation")->place.line, 2);
  EXPECT_EQ(t->field("rotation")->place.column, 38);
}

// Runs of numbers longer than sixteen bytes (the lexer copies plain stretches at once): the same text
// whatever the separators between them and wherever in the run a comma without a space, a spaced
// comma, two spaces, a tab, a hex number, a comment, a line break or a word comes.
TEST(VrmlReader, LongRunsOfNumbersAreTheXmlEncodingsText) {
  const std::string text =
      "#X3D V3.3 utf8\n"
      "DEF A Coordinate { point [ 0.25 -1.5 3, 4 5 6, 7e-1 +8 .9, 10 11 12 ] }\n"
      "DEF B Coordinate { point [ 1 2 3,4 5 6 , 7 8 9  10 11 12\t13 14 15 ] }\n"
      "DEF C IndexedFaceSet { coordIndex [ 0 1 2 -1 3 4 0x10 -1 5 6 7 -1 # eight\n"
      " 8 9 10 -1 ] }\n"
      "DEF D ScalarInterpolator { key [ 0 0.125 0.25 0.375 0.5 0.625 0.75 0.875 1 ]\n"
      " keyValue [ 1 2 3 4 5 6 7 TRUE 8 ] }\n"
      "DEF E Transform { translation 123456.789012 -0.000001 1e+10 }\n"
      "DEF T TimeSensor { cycleInterval 12345678901234567890.5 }\n";
  auto s = Scene::loadMemory(text, "runs.x3dv");
  EXPECT_EQ(findDef(*s, "A")->field("point")->value, "0.25 -1.5 3 4 5 6 7e-1 +8 .9 10 11 12");
  EXPECT_EQ(findDef(*s, "B")->field("point")->value, "1 2 3 4 5 6 7 8 9 10 11 12 13 14 15");
  EXPECT_EQ(findDef(*s, "C")->field("coordIndex")->value, "0 1 2 -1 3 4 16 -1 5 6 7 -1 8 9 10 -1");
  EXPECT_EQ(findDef(*s, "D")->field("key")->value, "0 0.125 0.25 0.375 0.5 0.625 0.75 0.875 1");
  EXPECT_EQ(findDef(*s, "D")->field("keyValue")->value, "1 2 3 4 5 6 7 true 8");
  EXPECT_EQ(findDef(*s, "E")->field("translation")->value, "123456.789012 -0.000001 1e+10");
  // A value of one number keeps its exact span in the text (hanim-validate --fix edits it there);
  // its place is the field's, line 9, column 20.
  const XmlDocument d = readVrml(text, "runs.x3dv");
  const xmlNode* scene = child(d.root(), "Scene");
  ASSERT_NE(scene, nullptr);
  const xmlNode* sensor = child(scene, "TimeSensor");
  ASSERT_NE(sensor, nullptr);
  const xmlAttr* a = xmlHasProp(sensor, reinterpret_cast<const xmlChar*>("cycleInterval"));
  ASSERT_NE(a, nullptr);
  const SourceMark* m = d.mark(a);
  ASSERT_NE(m, nullptr);
  EXPECT_TRUE(m->exact);
  EXPECT_EQ(text.substr(m->offset, m->length), "12345678901234567890.5");
  EXPECT_EQ(m->line, 9);
  EXPECT_EQ(m->column, 20);
}

TEST(VrmlReader, BadNumberIsReportedAtTheFieldInTheVrmlText) {
  auto s = Scene::loadMemory("#VRML V2.0 utf8\nTransform {\n  translation 0 1\n  center 0 nan 0\n}\n", "n.wrl");
  const Node* t = s->root->children[0];
  try {
    parseSFVec3f(*t->field("center"));
    ADD_FAILURE() << "nan accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.rule, "x3d.number");
    EXPECT_EQ(e.diagnostic.line, 4);
    EXPECT_EQ(e.diagnostic.column, 3);
  }
  EXPECT_THROW(parseSFVec3f(*t->field("translation")), InputError);  // two numbers for an SFVec3f
}

TEST(VrmlReader, DefUseAndTheXmlReadersRuleForAnUnknownUse) {
  auto s = Scene::loadMemory(
      "#X3D V4.0 utf8\nDEF A Appearance { material Material { } }\nShape { appearance USE A }\n"
      "Shape {\n  appearance USE Nope\n}\n",
      "u.x3dv");
  const Node* a = findDef(*s, "A");
  ASSERT_NE(a, nullptr);
  const Node* shape = s->root->children[1];
  ASSERT_EQ(shape->children.size(), 1u);
  EXPECT_EQ(shape->children[0]->use, a);
  EXPECT_EQ(shape->children[0]->containerField, "appearance");
  EXPECT_EQ(shape->childrenIn("appearance").front(), a);
  // The same rule and message as in the XML encoding, at the USE in the VRML text.
  const Diagnostic* d = findRule(s->diagnostics, "x3d.use");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->line, 5);
  EXPECT_EQ(d->column, 14);
  EXPECT_TRUE(s->root->children[2]->children.empty());
}

TEST(VrmlReader, ProtoWithIsExpandsLikeAProtoInstance) {
  auto s = Scene::loadMemory(R"(#VRML V2.0 utf8
PROTO Joint [
  exposedField SFVec3f center 0 0 0
  exposedField MFNode children [ ]
  exposedField SFString name ""
  exposedField MFFloat stiffness [ 0 0 0 ]
]
{ Transform { center IS center children IS children } }
DEF J Joint { name "l_knee" center 0.1 0.5 0 children [ Shape { } ] }
)",
                             "p.wrl");
  const Node* j = findDef(*s, "J");
  ASSERT_NE(j, nullptr);
  EXPECT_EQ(j->type, "Joint");
  EXPECT_TRUE(j->fromProto);
  EXPECT_EQ(j->protoName, "Joint");
  EXPECT_EQ(j->field("name")->value, "l_knee");
  EXPECT_FALSE(j->field("name")->fromDefault);
  EXPECT_EQ(j->field("stiffness")->value, "0 0 0");
  EXPECT_TRUE(j->field("stiffness")->fromDefault);
  ASSERT_EQ(j->childrenIn("children").size(), 1u);
  EXPECT_EQ(j->childrenIn("children")[0]->type, "Shape");
  // The body: a Transform whose center came in through IS.
  const auto body = j->childrenIn(kProtoBodyField);
  ASSERT_EQ(body.size(), 1u);
  EXPECT_EQ(body[0]->type, "Transform");
  ASSERT_NE(body[0]->field("center"), nullptr);
  EXPECT_EQ(body[0]->field("center")->value, "0.1 0.5 0");
  ASSERT_EQ(body[0]->connects.size(), 2u);
  EXPECT_EQ(body[0]->connects[1].nodeField, "children");
}

TEST(VrmlReader, ExternProtoFromALocalVrmlFileAndTheInterfaceAloneOtherwise) {
  TempDir dir;
  writeText(dir.file("lib.wrl"),
            "#VRML V2.0 utf8\nPROTO Joint [ exposedField SFString name \"\" exposedField SFVec3f center 0 0 0 ]\n"
            "{ Transform { center IS center } }\n");
  writeText(dir.file("main.wrl"), R"(#VRML V2.0 utf8
EXTERNPROTO Joint [ exposedField SFString name exposedField SFVec3f center ] [ "urn:web3d:none" "lib.wrl#Joint" ]
EXTERNPROTO Site [ exposedField SFString name ]
  "urn:web3d:media:humanoid:Site"
DEF J Joint { name "l_hip" }
DEF S Site { name "crotch_pt" }
)");
  auto s = Scene::load(dir.file("main.wrl"));
  const Node* j = findDef(*s, "J");
  ASSERT_NE(j, nullptr);
  EXPECT_EQ(j->field("center")->value, "0 0 0");  // the library's default
  ASSERT_EQ(j->childrenIn(kProtoBodyField).size(), 1u);
  EXPECT_EQ(j->childrenIn(kProtoBodyField)[0]->place.file, dir.file("lib.wrl"));
  // No url resolves: the instance keeps its fields (the interface alone), with a warning at the
  // EXTERNPROTO (line 3).
  const Node* site = findDef(*s, "S");
  ASSERT_NE(site, nullptr);
  EXPECT_EQ(site->type, "Site");
  EXPECT_EQ(site->field("name")->value, "crotch_pt");
  EXPECT_TRUE(site->childrenIn(kProtoBodyField).empty());
  const Diagnostic* d = findRule(s->diagnostics, "x3d.externproto");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->line, 3);
  EXPECT_EQ(d->column, 1);
}

TEST(VrmlReader, RoutesImportExportAndStatementsInsideNodes) {
  auto s = Scene::loadMemory(R"(#X3D V4.0 utf8
DEF T TimeSensor { cycleInterval 2 }
DEF G Group { children [ DEF O OrientationInterpolator { } ]
  ROUTE T.fraction_changed TO O.set_fraction }
ROUTE O.value_changed TO Nope.set_rotation
DEF I Inline { url "x.x3dv" load FALSE }
IMPORT I.hanim_root AS root
EXPORT T AS clock
)",
                             "r.x3dv");
  ASSERT_EQ(s->routes.size(), 2u);
  EXPECT_EQ(s->routes[0].from, findDef(*s, "T"));
  EXPECT_EQ(s->routes[0].to, findDef(*s, "O"));
  EXPECT_EQ(s->routes[0].fromField, "fraction_changed");
  EXPECT_EQ(s->routes[1].to, nullptr);
  const Diagnostic* d = findRule(s->diagnostics, "x3d.route");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->line, 5);
  EXPECT_EQ(d->column, 1);
  EXPECT_EQ(s->root->children.size(), 3u);  // IMPORT and EXPORT are no nodes
}

TEST(VrmlReader, InlineOfVrmlClassicXmlAndGzipAlike) {
  TempDir dir;
  writeText(dir.file("a.wrl"), "#VRML V2.0 utf8\nDEF A Shape {}\n");
  writeText(dir.file("b.x3d"), "<X3D version='3.3'><Scene><Shape DEF='B'/></Scene></X3D>");
  writeText(dir.file("c.x3dv.gz"), gzip("#X3D V3.3 utf8\nDEF C Shape {}\n"));
  writeText(dir.file("main.x3dv"), R"(#X3D V4.0 utf8
Inline { url "a.wrl" }
Inline { url [ "missing.x3d" "b.x3d" ] }
Inline { url "c.x3dv.gz" }
)");
  auto s = Scene::load(dir.file("main.x3dv"));
  ASSERT_EQ(s->root->children.size(), 3u);
  const char* defs[] = {"A", "B", "C"};
  for (size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(s->root->children[i]->children.size(), 1u) << i;
    EXPECT_EQ(s->root->children[i]->children[0]->def, defs[i]);
    EXPECT_NE(s->root->children[i]->children[0]->scope, 0);
  }
  EXPECT_EQ(s->root->children[0]->children[0]->place.line, 2);
  EXPECT_EQ(findRule(s->diagnostics, "x3d.inline"), nullptr);
}

// The same scene written in both encodings gives the same nodes, fields and routes (the XML
// written by hand as the X3D 19776-3 ↔ 19776-1 correspondence says).
TEST(VrmlReader, GivesTheSceneOfTheXmlEncoding) {
  const std::string vrml = R"(#X3D V3.3 utf8
PROFILE Immersive
PROTO Joint [ inputOutput SFString name "" inputOutput SFVec3f center 0 0 0 inputOutput MFNode children [] ]
{ Transform { center IS center children IS children } }
DEF H HAnimHumanoid { name "h" version "2.0"
  skeleton DEF R Joint { name "humanoid_root" center 0 1 0
    children [ DEF K Joint { name "l_knee" center 0.1 0.5 0 } ] }
  skin DEF S Shape { geometry IndexedFaceSet { coordIndex [ 0 1 2 -1 ]
    coord DEF C Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] } } }
  skinCoord USE C }
DEF T TimeSensor { cycleInterval 2 loop TRUE }
ROUTE T.fraction_changed TO K.set_center
)";
  const std::string xml = R"(<X3D profile='Immersive' version='3.3'><Scene>
<ProtoDeclare name='Joint'><ProtoInterface>
  <field name='name' type='SFString' accessType='inputOutput' value=''/>
  <field name='center' type='SFVec3f' accessType='inputOutput' value='0 0 0'/>
  <field name='children' type='MFNode' accessType='inputOutput'/></ProtoInterface>
<ProtoBody><Transform><IS><connect nodeField='center' protoField='center'/>
  <connect nodeField='children' protoField='children'/></IS></Transform></ProtoBody></ProtoDeclare>
<HAnimHumanoid DEF='H' name='h' version='2.0'>
  <ProtoInstance DEF='R' name='Joint' containerField='skeleton'><fieldValue name='name' value='humanoid_root'/>
    <fieldValue name='center' value='0 1 0'/>
    <fieldValue name='children'><ProtoInstance DEF='K' name='Joint'><fieldValue name='name' value='l_knee'/>
      <fieldValue name='center' value='0.1 0.5 0'/></ProtoInstance></fieldValue></ProtoInstance>
  <Shape DEF='S' containerField='skin'><IndexedFaceSet coordIndex='0 1 2 -1'>
    <Coordinate DEF='C' point='0 0 0 1 0 0 0 1 0'/></IndexedFaceSet></Shape>
  <Coordinate USE='C' containerField='skinCoord'/>
</HAnimHumanoid>
<TimeSensor DEF='T' cycleInterval='2' loop='true'/>
<ROUTE fromNode='T' fromField='fraction_changed' toNode='K' toField='set_center'/>
</Scene></X3D>)";
  auto v = Scene::loadMemory(vrml, "same.x3dv");
  auto x = Scene::loadMemory(xml, "same.x3d");
  // The commas between VRML's points are white space: the values are the XML's text.
  EXPECT_EQ(shape(*v), shape(*x));
  EXPECT_EQ(v->profile, x->profile);
  EXPECT_EQ(v->version, x->version);
}

TEST(VrmlReader, ScriptFieldsAndStringsOverSeveralLines) {
  auto s = Scene::loadMemory(R"(#VRML V2.0 utf8
DEF S Script {
  field SFFloat speed 0.5
  eventIn SFTime tick
  eventOut SFRotation turned
  url "javascript:
    function tick(t) { turned = new SFRotation(0, 1, 0, t); }"
}
DEF G Group { }
)",
                             "s.wrl");
  const Node* script = findDef(*s, "S");
  ASSERT_NE(script, nullptr);
  EXPECT_EQ(parseMFString(*script->field("url")).front().rfind("javascript:", 0), 0u);
  EXPECT_EQ(script->field("speed"), nullptr);  // interface fields are <field> declarations, as in XML
  EXPECT_EQ(findDef(*s, "G")->place.line, 9);  // lines counted through the string
}

struct SyntaxCase {
  const char* name;
  const char* text;
  int line, column;
  const char* words;  ///< expected in the message
};

TEST(VrmlReader, SyntaxErrorsAtTheirLineAndColumn) {
  const SyntaxCase cases[] = {
      {"bracket", "#VRML V2.0 utf8\nTransform {\n  children [ Shape { ]\n}\n", 3, 22, "']'"},
      {"unclosed", "#VRML V2.0 utf8\nGroup {\n  children [ ]\n", 4, 1, "the end of the file"},
      {"string", "#VRML V2.0 utf8\nWorldInfo {\n  title \"no end\n}\n", 3, 9, "unterminated string"},
      {"route", "#VRML V2.0 utf8\nDEF A Group {}\nROUTE A.children A.children\n", 3, 18, "TO"},
      {"value", "#VRML V2.0 utf8\nViewpoint { description ]\n", 2, 25, "description"},
      {"twice", "#VRML V2.0 utf8\nTransform { scale 1 1 1\n scale 2 2 2 }\n", 3, 2, "twice"},
      {"header", "#VRML V1.0 ascii\nSeparator {}\n", 1, 1, "VRML 1.0"},
      {"control", "#X3D V4.0 utf8\nGroup { \x01 }\n", 2, 9, "control character"},
      {"utf8", "#X3D V4.0 utf8\nWorldInfo { title \"caf\xc3\x28\" }\n", 2, 23, "UTF-8"},
      // after a run of numbers over lines, with a comment and a hex integer in it
      {"run", "#VRML V2.0 utf8\nCoordinate { point [ 0 0 0,\n  1 0 0 # one\n  0x1 2 }\n", 4, 9, "']'"},
  };
  for (const SyntaxCase& c : cases) {
    SCOPED_TRACE(c.name);
    const Diagnostic d = errorOf(c.text);
    EXPECT_EQ(d.rule, std::string(c.name) == "header" ? "format" : "vrml") << d.format();
    EXPECT_EQ(d.file, "bad.wrl");
    EXPECT_EQ(d.line, c.line) << d.format();
    EXPECT_EQ(d.column, c.column) << d.format();
    EXPECT_NE(d.message.find(c.words), std::string::npos) << d.format();
  }
}

TEST(VrmlReader, NestingAndNodeCountLimits) {
  std::string deep = "#VRML V2.0 utf8\n";
  for (int i = 0; i < 300; ++i) deep += "Group { children [\n";
  const Diagnostic d = errorOf(deep);
  EXPECT_EQ(d.rule, "limit");
  EXPECT_GT(d.line, 200);  // where the nesting crossed the limit, not at the end
  LoadOptions small;
  small.limits.maxElements = 50;
  std::string many = "#VRML V2.0 utf8\n";
  for (int i = 0; i < 100; ++i) many += "Group {}\n";
  const Diagnostic e = errorOf(many, small);
  EXPECT_EQ(e.rule, "limit");
  EXPECT_NE(e.message.find("50"), std::string::npos);
}
