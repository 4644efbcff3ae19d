// PHA language 2 (pha-spec.md §10, R10.1-R10.14, D10.1): params and args, {EXPR} substitution,
// the expression language, let, if/else, repeat, R10.9 rescaling, names resolved at expansion,
// inheritance and dispatch. Every expected number is worked out by hand in the comments.
#include "pha/linker.h"
#include "pha/timeline_format.h"
#include "tests/pha/support/pha_fixture.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::pha::test;

namespace {

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// ROOT/a/Steps: left_step, right_step (1.0 s each); ROOT/a/Arms: swing (2.0 s).
void clips(const Root& r) {
  r.writeClips("a/Steps.skeleton.xml",
               {swingClip("left_step", 1.0f, "l_hip", 20), swingClip("right_step", 1.0f, "r_hip", 20)});
  r.writeClips("a/Arms.skeleton.xml", {swingClip("swing", 2.0f, "l_knee", 30)});
}

Timeline mustLink(const Root& r, const std::string& entry, LinkOptions o = {}) {
  Diagnostics d;
  auto tl = r.link(entry, d, o);
  EXPECT_TRUE(tl) << d.format();
  EXPECT_FALSE(d.hasErrors()) << d.format();
  return tl ? *tl : Timeline{};
}

// "left_step@0+1 right_step@1+1": clip (unqualified), start and length in entry ticks.
std::string sequenceOf(const Timeline& tl) {
  std::string s;
  for (const ClipInstance& in : tl.instances) {
    std::string name = tl.refOf(in).name;
    name = name.substr(name.find_last_of('.') + 1);
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s%s@%g+%g", s.empty() ? "" : " ", name.c_str(),
                  roundForOutput(in.start / tl.tickLength), roundForOutput(in.ticks));
    s += buf;
  }
  return s;
}

std::string steps(const std::string& body) { return module("<load src=\"a.Steps\"/>\n" + body); }

}  // namespace

// R10.1, R10.2, R10.8, R10.9: a walk whose steps come from a param always lasts its duration.
TEST(Language2, WalkOfParamStepsLastsItsDurationR10_9) {
  Root r;
  clips(r);
  r.write("W.pha", steps("<procedure name=\"walk\"><param name=\"steps\" default=\"4\"/>\n"
                         "  <repeat count=\"{steps}\"><call name=\"left_step\" duration=\"1\"/></repeat>\n"
                         "</procedure>\n"
                         "<procedure name=\"main\">\n"
                         "  <call name=\"walk\" duration=\"8\"/>\n"
                         "  <call name=\"walk\" duration=\"8\"><arg name=\"steps\" value=\"2\"/></call>\n"
                         "</procedure>"));
  const Timeline tl = mustLink(r, "W.pha");
  // S = 4 x 1 = 4 for the default: each step 8/4 = 2 ticks; then S = 2: each step 4 ticks.
  EXPECT_EQ(sequenceOf(tl), "left_step@0+2 left_step@2+2 left_step@4+2 left_step@6+2 left_step@8+4 left_step@12+4");
  EXPECT_DOUBLE_EQ(tl.ticks, 16);
  // R10.14: each path node carries the arguments it was expanded with, defaults included.
  EXPECT_EQ(tl.argumentsText(tl.instances[0].path), "steps=4");
  EXPECT_EQ(tl.argumentsText(tl.instances[5].path), "steps=2");
  const nlohmann::json j = nlohmann::json::parse(timelineJson(tl));
  EXPECT_EQ(j["clips"][0]["path"][0], "W.main");
  EXPECT_EQ(j["clips"][0]["path"][1]["procedure"], "W.walk");
  EXPECT_EQ(j["clips"][0]["path"][1]["args"]["steps"], 4);
  EXPECT_EQ(j["clips"][5]["path"][1]["args"]["steps"], 2);
  EXPECT_FALSE(j.contains("arguments"));  // main has no params
}

// R10.4: substitution in names and numbers; a value that is exactly one {EXPR} keeps its type;
// {{ }} are literal braces; numbers are written in shortest round-trip form.
TEST(Language2, SubstitutionInNamesAndNumbersR10_4) {
  Root r;
  clips(r);
  r.write("S.pha", steps("<procedure name=\"side\"><param name=\"side\"/><param name=\"d\" default=\"0.5\"/>\n"
                         "  <call name=\"{side}_step\" duration=\"{d * 2}\" transition=\"{d}\"/>\n"
                         "  <call name=\"a.Steps.{side}_step\" duration=\"1{d * 0}\"/>\n"
                         "</procedure>\n"
                         "<procedure name=\"main\">\n"
                         "  <call name=\"side\" duration=\"2\"><arg name=\"side\" value=\"right\"/></call>\n"
                         "  <call name=\"side\" duration=\"4\"><arg name=\"side\" value=\"left\"/>"
                         "<arg name=\"d\" value=\"{1 + 1}\"/></call>\n"
                         "</procedure>"));
  const Timeline tl = mustLink(r, "S.pha");
  // side(right, 0.5): durations 1 and "10" (text "1" + "0") -> S = 11; scaled to 2: 2/11 and 20/11.
  // side(left, 2): durations 4 and 10 -> S = 14; scaled to 4: 16/14 and 40/14, from tick 2.
  ASSERT_EQ(tl.instances.size(), 4u);
  EXPECT_EQ(tl.refOf(tl.instances[0]).name, "a.Steps.right_step");
  EXPECT_EQ(tl.refOf(tl.instances[2]).name, "a.Steps.left_step");
  EXPECT_NEAR(tl.instances[0].ticks, 2.0 / 11, 1e-12);
  EXPECT_NEAR(tl.instances[1].ticks, 20.0 / 11, 1e-12);
  EXPECT_NEAR(tl.instances[2].ticks, 16.0 / 14, 1e-12);
  EXPECT_NEAR(tl.instances[3].ticks, 40.0 / 14, 1e-12);
  // transition {d} is rescaled with the body (R6.2): 0.5 x 2/11, and 2 x 4/14.
  EXPECT_NEAR(tl.instances[0].transition.ticks, 0.5 * 2 / 11, 1e-12);
  EXPECT_NEAR(tl.instances[2].transition.ticks, 2.0 * 4 / 14, 1e-12);
}

// R10.5: precedence, left associativity, functions, strings and comparisons.
TEST(Language2, ExpressionLanguageR10_5) {
  struct Case {
    const char* expr;
    const char* value;
  } cases[] = {
      {"8 - 2 - 1", "5"},     {"2 + 3 * 4", "14"},        {"(2 + 3) * 4", "20"}, {"-2 * -3", "6"},
      {"7 / 2", "3.5"},       {"round(2.5)", "3"},        {"round(-2.5)", "-3"}, {"floor(-0.5)", "-1"},
      {"ceil(1.2)", "2"},     {"min(3, max(1, 2))", "2"}, {"1 / 3 * 3", "1"},    {"0.1 + 0.2", "0.30000000000000004"},
      {"1e3 + .5", "1000.5"}, {"'a''b'", "a'b"},          {"'x{y}'", "x{y}"},
  };
  for (const Case& c : cases) {
    ExpressionError err;
    auto e = parseExpression(c.expr, err);
    ASSERT_TRUE(e) << c.expr << ": " << err.message;
    auto v = evaluate(
        *e, [](const std::string&) -> const Value* { return nullptr; }, err);
    ASSERT_TRUE(v) << c.expr << ": " << err.message;
    EXPECT_EQ(v->toText(), c.value) << c.expr;
  }
  // Booleans: comparisons, and/or/not, looser than comparisons; = and != on two strings.
  const Value three = Value::ofNumber(3), limp = Value::ofString("limp");
  auto lookup = [&](const std::string& n) -> const Value* {
    return n == "n" ? &three : n == "style" ? &limp : nullptr;
  };
  for (const char* t :
       {"n > 2 and n <= 3", "not n = 4", "style = 'limp' or n < 0", "n != 3 or style != 'x'", "not (n < 3)"}) {
    ExpressionError err;
    auto e = parseExpression(t, err);
    ASSERT_TRUE(e) << t << ": " << err.message;
    auto v = evaluate(*e, lookup, err);
    ASSERT_TRUE(v) << t << ": " << err.message;
    EXPECT_EQ(v->kind, Value::Boolean) << t;
    EXPECT_TRUE(v->flag) << t;
  }
  // Errors: syntax with its offset; types (no truthiness); division by zero; non-finite.
  struct Bad {
    const char* expr;
    const char* message;
    uint32_t offset;
  } bad[] = {
      {"2 +", "the expression ends where a value was expected", 3},
      {"sqrt(2)", "unknown function 'sqrt'", 0},
      {"n == 3", "'==' is written '=' in PHA expressions", 2},
      {"\"limp\"", "strings are written in single quotes", 0},
      {"(1 + 2", "')' expected", 0},
      {"min(1)", "min() takes two values", 5},
  };
  for (const Bad& b : bad) {
    ExpressionError err;
    EXPECT_FALSE(parseExpression(b.expr, err)) << b.expr;
    EXPECT_TRUE(contains(err.message, b.message)) << b.expr << ": " << err.message;
    EXPECT_EQ(err.offset, b.offset) << b.expr;
  }
  for (const auto& [t, message] : std::vector<std::pair<const char*, const char*>>{
           {"n and n > 1", "'and' needs a comparison (true or false), not the number 3"},
           {"style < 'm'", "'<' needs a number, not the string 'limp'"},
           {"n = style", "'=' compares two numbers or two strings"},
           {"n / (n - 3)", "division by zero"},
           {"1e308 * 10", "the result is not a finite number"},
           {"steps + 1", "unknown name 'steps'"}}) {
    ExpressionError err;
    auto e = parseExpression(t, err);
    ASSERT_TRUE(e) << t;
    EXPECT_FALSE(evaluate(*e, lookup, err)) << t;
    EXPECT_TRUE(contains(err.message, message)) << t << ": " << err.message;
  }
}

// R10.6, R10.7, R10.8: let, if/else and repeat with its variable.
TEST(Language2, LetIfElseAndRepeatVariableR10_6_R10_8) {
  Root r;
  clips(r);
  r.write("L.pha", steps("<procedure name=\"main\"><param name=\"n\" default=\"3\"/>\n"
                         "  <let name=\"half\" value=\"{n / 2}\"/>\n"
                         "  <repeat count=\"{n}\" var=\"i\">\n"
                         "    <if test=\"{i &lt;= half}\"><call name=\"left_step\" duration=\"{i}\"/></if>\n"
                         "    <else><call name=\"right_step\" duration=\"1\"/></else>\n"
                         "  </repeat>\n"
                         "  <repeat count=\"0\"><call name=\"left_step\" duration=\"9\"/></repeat>\n"
                         "  <if test=\"{n = 4}\"><call name=\"left_step\" duration=\"9\"/></if>\n"
                         "</procedure>"));
  // n = 3, half = 1.5: i = 1 -> left (1 tick); i = 2, 3 -> right (1 tick each); count 0 and a
  // false if without else contribute nothing.
  Timeline tl = mustLink(r, "L.pha");
  EXPECT_EQ(sequenceOf(tl), "left_step@0+1 right_step@1+1 right_step@2+1");
  // --arg n=4: half = 2: left 1, left 2, right, right, then the if: left 9.
  LinkOptions o;
  o.arguments = {{"n", "4"}};
  tl = mustLink(r, "L.pha", o);
  EXPECT_EQ(sequenceOf(tl), "left_step@0+1 left_step@1+2 right_step@3+1 right_step@4+1 left_step@5+9");
  ASSERT_EQ(tl.entryArguments.size(), 1u);
  EXPECT_EQ(tl.entryArguments[0].second.toText(), "4");
  const nlohmann::json j = nlohmann::json::parse(timelineJson(tl));
  EXPECT_EQ(j["arguments"]["n"], 4);  // R10.14
  EXPECT_EQ(j["clips"][0]["path"][0]["procedure"], "L.main");
}

// R10.8/D6.3: boundaries between repetitions of a repeat block are ordinary boundaries: each
// call decides its own (automatic without transition); the call's repeat attribute keeps R6.5.
TEST(Language2, RepeatBoundariesAreOrdinaryR10_8) {
  Root r;
  clips(r);
  r.write("B.pha", steps("<procedure name=\"main\">\n"
                         "  <repeat count=\"2\"><call name=\"left_step\" duration=\"1\" transition=\"0.25\"/>"
                         "<call name=\"right_step\" duration=\"1\"/></repeat>\n"
                         "  <call name=\"left_step\" duration=\"1\" repeat=\"2\" transition=\"0\"/>\n"
                         "  <call name=\"right_step\" duration=\"1\"/>\n"
                         "</procedure>"));
  const Timeline tl = mustLink(r, "B.pha");
  ASSERT_EQ(tl.instances.size(), 7u);
  EXPECT_EQ(tl.instances[0].transition.origin, TransitionOrigin::Given);
  EXPECT_EQ(tl.instances[1].transition.origin, TransitionOrigin::Auto);
  EXPECT_EQ(tl.instances[2].transition.origin, TransitionOrigin::Given);
  EXPECT_EQ(tl.instances[3].transition.origin, TransitionOrigin::Auto);
  EXPECT_EQ(tl.instances[4].transition.origin, TransitionOrigin::Auto);  // D6.1 inner boundary
  EXPECT_EQ(tl.instances[5].transition.origin, TransitionOrigin::None);  // the call's own
}

// R10.12, R10.13: the teacher's variation: the derived module overrides the virtual Half_Break,
// and the inherited Shim_Sham (through main) dances it; super. runs the base's.
TEST(Language2, InheritanceAndDispatchR10_12_R10_13) {
  Root r;
  clips(r);
  r.write("dances/Swing.pha", steps("<procedure name=\"Half_Break\" virtual=\"true\">"
                                    "<call name=\"left_step\" duration=\"1\"/></procedure>\n"
                                    "<procedure name=\"Shim_Sham\"><call name=\"Half_Break\" duration=\"2\"/>"
                                    "<call name=\"right_step\" duration=\"1\"/></procedure>\n"
                                    "<procedure name=\"main\"><call name=\"Shim_Sham\" duration=\"3\"/></procedure>"));
  r.write("dances/Mine.pha",
          "<?xml version=\"1.0\"?><pha tickLength=\"1\" extends=\"dances.Swing\"><load src=\"a.Steps\"/>\n"
          "<procedure name=\"Half_Break\" override=\"true\"><call name=\"super.Half_Break\" duration=\"1\"/>"
          "<call name=\"right_step\" duration=\"1\"/></procedure>\n</pha>");
  // Opening the base: Half_Break is its own: left (2), right (1).
  Timeline base = mustLink(r, "dances/Swing.pha");
  EXPECT_EQ(sequenceOf(base), "left_step@0+2 right_step@2+1");
  // Opening the derived module runs the inherited main; its virtual call reaches the override,
  // which runs super (left) then right, in the 2 ticks of the call: 1 + 1.
  Timeline mine = mustLink(r, "dances/Mine.pha");
  EXPECT_EQ(sequenceOf(mine), "left_step@0+1 right_step@1+1 right_step@2+1");
  // R10.14: paths name the implementations that ran.
  const auto path = mine.pathOf(mine.instances[0]);
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path[0], "dances.Swing.main");
  EXPECT_EQ(path[1], "dances.Swing.Shim_Sham");
  EXPECT_EQ(path[2], "dances.Mine.Half_Break");
  EXPECT_EQ(path[3], "dances.Swing.Half_Break");
  // A module that includes the derived module sees its inherited procedures, and calling through
  // it takes it as the receiver: Shim_Sham dances the variation there too.
  r.write("Class.pha", module("<include src=\"dances.Mine\"/>\n<procedure name=\"main\">"
                              "<call name=\"Shim_Sham\" duration=\"6\"/></procedure>"));
  Timeline cls = mustLink(r, "Class.pha");
  EXPECT_EQ(sequenceOf(cls), "left_step@0+2 right_step@2+2 right_step@4+2");
  // Including base and derived makes their shared names ambiguous unqualified (R10.12).
  r.write("Both.pha", module("<include src=\"dances.Mine\"/><include src=\"dances.Swing\"/>\n"
                             "<procedure name=\"main\"><call name=\"Shim_Sham\" duration=\"6\"/></procedure>"));
  EXPECT_TRUE(contains(r.errors("Both.pha"), "'Shim_Sham' is ambiguous")) << r.errors("Both.pha");
}

// R10.12: override/virtual rules, missing and cyclic bases; R10.13: super outside an override.
TEST(Language2, InheritanceErrorsR10_12) {
  Root r;
  clips(r);
  r.write("B.pha",
          steps("<procedure name=\"p\"><call name=\"left_step\" duration=\"1\"/></procedure>\n"
                "<procedure name=\"v\" virtual=\"true\"><call name=\"left_step\" duration=\"1\"/></procedure>"));
  auto derived = [&](const std::string& body) {
    r.write("D.pha", "<?xml version=\"1.0\"?>\n<pha tickLength=\"1\" extends=\"B\"><load src=\"a.Steps\"/>\n" + body +
                         "\n<procedure name=\"main\"><call name=\"v\" duration=\"1\"/></procedure></pha>");
    return r.errors("D.pha");
  };
  std::string e = derived("<procedure name=\"p\"><call name=\"left_step\" duration=\"1\"/></procedure>");
  EXPECT_TRUE(contains(e,
                       "D.pha:3:1: error: procedure 'p' has the name of 'B.p', which this module inherits; write "
                       "override=\"true\" to replace it [R10.12]"))
      << e;
  e = derived("<procedure name=\"p\" override=\"true\"><call name=\"left_step\" duration=\"1\"/></procedure>");
  EXPECT_TRUE(contains(e, "procedure 'p' overrides 'B.p', which is not virtual=\"true\" [R10.12]")) << e;
  e = derived("<procedure name=\"q\" override=\"true\"><call name=\"left_step\" duration=\"1\"/></procedure>");
  EXPECT_TRUE(contains(e, "says override=\"true\" but no base module has a procedure 'q' [R10.12]")) << e;
  e = derived("<procedure name=\"q\"><call name=\"super.v\" duration=\"1\"/></procedure>");
  EXPECT_TRUE(contains(e, "'super.v': super. can only be called inside an override=\"true\" procedure [R10.13]")) << e;
  r.write("X.pha",
          "<?xml version=\"1.0\"?>\n<pha tickLength=\"1\" extends=\"Y\"><procedure name=\"main\">"
          "<call name=\"main2\" duration=\"1\"/></procedure></pha>");
  r.write("Y.pha",
          "<?xml version=\"1.0\"?>\n<pha tickLength=\"1\" extends=\"X\"><procedure name=\"main2\">"
          "<call name=\"x\" duration=\"1\"/></procedure></pha>");
  e = r.errors("X.pha");
  EXPECT_TRUE(contains(e, "X.pha:2:1: error: extends cycle: X -> Y -> X [R10.12]")) << e;
  r.write("Z.pha",
          "<?xml version=\"1.0\"?>\n<pha tickLength=\"1\" extends=\"Nowhere\"><procedure name=\"main\">"
          "<call name=\"x\" duration=\"1\"/></procedure></pha>");
  e = r.errors("Z.pha");
  EXPECT_TRUE(contains(e, "Z.pha:2:1: error: module 'Nowhere' not found")) << e;
  EXPECT_TRUE(contains(e, "[R10.12]")) << e;
}

// R10.2, D10.1: args checked when the module is read where the callee is known; unknown names in
// expressions found when the module is read, with did-you-mean, at their column.
TEST(Language2, StaticErrorsAreFoundWhenTheModuleIsReadD10_1) {
  Root r;
  clips(r);
  r.write("E.pha", steps("<procedure name=\"walk\"><param name=\"steps\"/>\n"
                         "  <repeat count=\"{step}\"><call name=\"left_step\" duration=\"1\"/></repeat>\n"
                         "</procedure>\n"
                         "<procedure name=\"main\">\n"
                         "  <call name=\"walk\" duration=\"1\"><arg name=\"stpes\" value=\"2\"/></call>\n"
                         "  <call name=\"walk\" duration=\"1\"/>\n"
                         "  <call name=\"left_step\" duration=\"1\"><arg name=\"x\" value=\"1\"/></call>\n"
                         "</procedure>"));
  const std::string e = r.errors("E.pha");
  // the column of 'step' inside count="{step}": the value starts at column 18, '{' + 1
  EXPECT_TRUE(contains(e, "E.pha:5:19: error: count=\"{step}\": unknown name 'step'; did you mean 'steps'? [R10.5]"))
      << e;
  EXPECT_TRUE(contains(e, "E.pha:8:34: error: procedure 'E.walk' has no param 'stpes'; did you mean 'steps'? [R10.2]"))
      << e;
  EXPECT_TRUE(contains(e,
                       "E.pha:9:3: error: procedure 'E.walk' needs param 'steps' (it has no default): pass <arg "
                       "name=\"steps\" value=\"...\"/> [R10.1]"))
      << e;
  EXPECT_TRUE(contains(e, "E.pha:10:39: error: 'left_step' is a clip; only procedures take args [R10.2]")) << e;
  // Shadowing and misplaced else and param (R10.6, R10.7, R10.1).
  r.write("F.pha", steps("<procedure name=\"main\"><param name=\"n\" default=\"1\"/>\n"
                         "  <let name=\"n\" value=\"2\"/>\n"
                         "  <else><call name=\"left_step\" duration=\"1\"/></else>\n"
                         "  <call name=\"left_step\" duration=\"1\"/><param name=\"m\"/>\n"
                         "  <repeat count=\"2\" var=\"n\"><call name=\"left_step\" duration=\"1\"/></repeat>\n"
                         "</procedure>"));
  const std::string f = r.errors("F.pha");
  EXPECT_TRUE(contains(f, "F.pha:5:3: error: let 'n' is already visible here as a param")) << f;
  EXPECT_TRUE(contains(f, "F.pha:6:3: error: 'else' must follow an 'if' directly")) << f;
  EXPECT_TRUE(contains(f, "error: 'param' must come first in a procedure, before any call [R10.1]")) << f;
  EXPECT_TRUE(contains(f, "F.pha:8:3: error: loop variable 'n' is already visible here as a param")) << f;
}

// D10.1, R10.3-R10.5, R10.9, R10.11: what depends on values is found where evaluation reaches,
// with the expansion chain; a body not played is not evaluated.
TEST(Language2, ValueErrorsCarryTheExpansionChainD10_1) {
  Root r;
  clips(r);
  r.write("V.pha",
          steps("<procedure name=\"walk\"><param name=\"steps\"/><param name=\"side\" default=\"left\"/>\n"
                "  <repeat count=\"{steps}\"><call name=\"{side}_step\" duration=\"{4 / (steps - 2)}\"/>"
                "</repeat>\n"
                "</procedure>\n"
                "<procedure name=\"main\"><param name=\"n\" default=\"3\"/>\n"
                "  <if test=\"{n = 2}\"><call name=\"walk\" duration=\"1\"><arg name=\"steps\" value=\"{1 / 0}\"/>"
                "</call></if>\n"
                "  <call name=\"walk\" duration=\"1\"><arg name=\"steps\" value=\"{n - 1}\"/></call>\n"
                "</procedure>"));
  // n = 3: the false if is not evaluated (its 1 / 0 never runs); walk(steps=2) divides by zero.
  std::string e = r.errors("V.pha");
  EXPECT_TRUE(contains(e, "V.pha:5:65: error: duration=\"{4 / (steps - 2)}\": division by zero [R10.5]")) << e;
  EXPECT_TRUE(contains(e,
                       "V.pha:9:3: note: in the expansion of V.walk(steps=2, side='left'), called here by "
                       "V.main(n=3) [R10.11]"))
      << e;
  EXPECT_FALSE(contains(e, "1 / 0")) << e;
  // --arg n=2 takes the if: the arg's 1 / 0 is reported there.
  LinkOptions o;
  o.arguments = {{"n", "2"}};
  e = r.errors("V.pha", o);
  EXPECT_TRUE(contains(e, "value=\"{1 / 0}\": division by zero [R10.5]")) << e;
  // a name made by {} that names nothing (R10.11), with the chain
  o.arguments = {{"n", "4"}};
  r.write("N.pha", steps("<procedure name=\"main\"><param name=\"side\" default=\"lft\"/>\n"
                         "  <call name=\"{side}_step\" duration=\"1\"/>\n</procedure>"));
  e = r.errors("N.pha");
  EXPECT_TRUE(contains(e, "N.pha:5:15: error: unknown name 'lft_step' in module 'N'")) << e;
  EXPECT_TRUE(contains(e, "did you mean 'left_step'")) << e;
  // R10.3: no truthiness; R10.9: no calls for these arguments
  r.write("T.pha",
          steps("<procedure name=\"p\"><param name=\"k\"/>"
                "<repeat count=\"{k}\"><call name=\"left_step\" duration=\"1\"/></repeat></procedure>\n"
                "<procedure name=\"main\"><if test=\"{1}\"><call name=\"left_step\" duration=\"1\"/></if>"
                "</procedure>\n"
                "<procedure name=\"empty\"><call name=\"p\" duration=\"1\"><arg name=\"k\" value=\"0\"/></call>"
                "</procedure>"));
  e = r.errors("T.pha");
  EXPECT_TRUE(contains(e, "test=\"{1}\" gives the number 1; a test needs a comparison")) << e;
  EXPECT_TRUE(contains(e, "[R10.3]")) << e;
  o = LinkOptions{};
  o.procedure = "empty";
  e = r.errors("T.pha", o);
  EXPECT_TRUE(contains(e, "T.pha:6:25: error: no calls for these arguments: T.p(k=0) evaluates to an empty body")) << e;
  // D4.x after substitution, at the attribute: a repeat that is not a whole number
  r.write("R.pha", steps("<procedure name=\"main\"><param name=\"k\" default=\"2.5\"/>"
                         "<call name=\"left_step\" duration=\"1\" repeat=\"{k}\"/></procedure>"));
  e = r.errors("R.pha");
  EXPECT_TRUE(contains(e, "repeat=\"{k}\" gives 2.5; it must be a whole number >= 1")) << e;
}

// R10.2: entry params from --arg; a required one not given, an unknown one.
TEST(Language2, EntryArgumentsR10_2) {
  Root r;
  clips(r);
  r.write("A.pha", steps("<procedure name=\"main\"><param name=\"reps\"/><param name=\"tempo\" default=\"1\"/>\n"
                         "  <call name=\"left_step\" duration=\"{tempo}\" repeat=\"{reps}\"/>\n</procedure>"));
  std::string e = r.errors("A.pha");
  EXPECT_TRUE(contains(e,
                       "A.pha:4:24: error: param 'reps' of the entry procedure 'A.main' has no default; give it "
                       "with --arg reps=VALUE [R10.2]"))
      << e;
  LinkOptions o;
  o.arguments = {{"reps", "3"}, {"tmepo", "2"}};
  e = r.errors("A.pha", o);
  EXPECT_TRUE(contains(e, "--arg tmepo=2: procedure 'A.main' has no param 'tmepo'; did you mean 'tempo'? [R10.2]"))
      << e;
  o.arguments = {{"reps", "3"}, {"tempo", "2"}};
  const Timeline tl = mustLink(r, "A.pha", o);
  EXPECT_EQ(sequenceOf(tl), "left_step@0+2 left_step@2+2 left_step@4+2");
}

// R10.10: no recursion whatever the arguments, also through names made with {} and inside ifs
// that evaluation reaches; a self-call inside an if that is never taken is not evaluated.
TEST(Language2, NoRecursionWhateverTheArgumentsR10_10) {
  Root r;
  clips(r);
  r.write("C.pha",
          steps("<procedure name=\"count\"><param name=\"n\"/>\n"
                "  <call name=\"left_step\" duration=\"1\"/>\n"
                "  <if test=\"{n > 1}\"><call name=\"count\" duration=\"1\"><arg name=\"n\" value=\"{n - 1}\"/>"
                "</call></if>\n"
                "</procedure>\n"
                "<procedure name=\"main\"><param name=\"k\" default=\"3\"/>"
                "<call name=\"count\" duration=\"2\"><arg name=\"n\" value=\"{k}\"/></call></procedure>"));
  std::string e = r.errors("C.pha");
  EXPECT_TRUE(contains(e,
                       "C.pha:6:22: error: recursion: C.main -> C.count -> C.count; a procedure cannot be called "
                       "from inside its own expansion [R5.3]"))
      << e;
  LinkOptions o;
  o.arguments = {{"k", "1"}};  // the if is false: count is not called inside itself
  const Timeline tl = mustLink(r, "C.pha", o);
  EXPECT_EQ(sequenceOf(tl), "left_step@0+2");
  // through a name made with {}: p calls {q} = 'p'
  r.write("D.pha", steps("<procedure name=\"p\"><param name=\"q\"/><call name=\"{q}\" duration=\"1\">"
                         "<arg name=\"q\" value=\"{q}\"/></call></procedure>\n"
                         "<procedure name=\"main\"><call name=\"p\" duration=\"1\"><arg name=\"q\" value=\"p\"/></call>"
                         "</procedure>"));
  e = r.errors("D.pha");
  EXPECT_TRUE(contains(e, "recursion: D.main -> D.p -> D.p")) << e;
}

// R10.10, limits: the limits apply to evaluated programs, and a huge count fails fast.
TEST(Language2, LimitsApplyToEvaluatedProgramsR10_10) {
  Root r;
  clips(r);
  r.write("H.pha",
          steps("<procedure name=\"main\">"
                "<repeat count=\"1000000000\"><call name=\"left_step\" duration=\"1\"/></repeat></procedure>"));
  LinkOptions o;
  o.limits.maxClipInstances = 1000;
  const std::string e = r.errors("H.pha", o);
  EXPECT_TRUE(contains(e, "this repeat (count 1000000000) makes more than 1000 calls (--max-clips)")) << e;
  // each evaluated call of a repeat counts its own repeat and the callee's clips
  r.write("G.pha", steps("<procedure name=\"two\"><call name=\"left_step\" duration=\"1\" repeat=\"2\"/></procedure>"
                         "<procedure name=\"main\"><repeat count=\"400\"><call name=\"two\" duration=\"1\" "
                         "repeat=\"2\"/></repeat></procedure>"));
  const std::string g = r.errors("G.pha", o);  // 400 x 2 x 2 = 1600 > 1000
  EXPECT_TRUE(contains(g, "expanding this call would make")) << g;
  o.limits.maxClipInstances = 1600;
  EXPECT_EQ(mustLink(r, "G.pha", o).instances.size(), 1600u);
}

// R10.4, R9: parallel and sequence durations and a branch's joints from expressions.
TEST(Language2, ParallelAttributesFromExpressionsR10_4) {
  Root r;
  clips(r);
  r.write("P.pha", module("<load src=\"a.Steps\"/><load src=\"a.Arms\"/>\n"
                          "<procedure name=\"main\"><param name=\"arm\" default=\"l_shoulder\"/>"
                          "<param name=\"n\" default=\"2\"/>\n"
                          "  <parallel><sequence duration=\"{n * 2}\"><repeat count=\"{n}\">"
                          "<call name=\"left_step\" duration=\"1\"/></repeat></sequence>\n"
                          "  <call name=\"swing\" duration=\"1\" joints=\"{arm} r_shoulder\"/></parallel>\n"
                          "</procedure>"));
  const Timeline tl = mustLink(r, "P.pha");
  // branch 0: two 1-tick steps stretched to 4 ticks: 2 each; branch 1: swing 1 tick; the
  // parallel lasts its longest branch: 4.
  EXPECT_DOUBLE_EQ(tl.ticks, 4);
  ASSERT_EQ(tl.instances.size(), 3u);
  EXPECT_DOUBLE_EQ(tl.instances[0].ticks, 2);
  EXPECT_DOUBLE_EQ(tl.instances[1].start, 2);
  EXPECT_DOUBLE_EQ(tl.instances[2].ticks, 1);
  EXPECT_EQ(tl.lanes[tl.instances[2].lane].joints, (std::vector<std::string>{"l_shoulder", "r_shoulder"}));
}
