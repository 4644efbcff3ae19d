// The PHA parser (pha-spec.md §4): structure R4.2/R4.3/R4.6/R4.8, strictness D4.3, numbers
// D4.4/D4.8, dotted names D4.5, empty bodies D4.7, and the R9 parallel syntax.
#include "pha/parser.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hanim;
using namespace hanim::pha;

namespace {

struct Parsed {
  Module module;
  Diagnostics diags;
};

Parsed parse(const std::string& text) {
  Parsed p;
  p.module = parseModule(XmlDocument::parseMemory(text, "m.pha"), "m", p.diags);
  return p;
}

// A one-procedure module around `body` (the call is on line 3).
std::string withCall(const std::string& call, const std::string& tick = "1") {
  return "<?xml version=\"1.0\"?>\n<pha tickLength=\"" + tick + "\"><procedure name=\"p\">\n  " + call +
         "\n</procedure></pha>\n";
}

std::string firstError(const Parsed& p) {
  return p.diags.items.empty() ? std::string() : p.diags.items.front().format();
}

}  // namespace

TEST(Parser, ReadsEveryElementWithItsPlaceR4_8) {
  const Parsed p = parse(
      "<?xml version=\"1.0\"?>\n"
      "<pha tickLength=\"0.8\">\n"
      "  <load src=\"feet.Steps\"/>\n"
      "  <include src=\"basic.Turns\"/>\n"
      "  <procedure name=\"walk\">\n"
      "    <call name=\"left_step\" duration=\"1.5\" transition=\"0.25\" repeat=\"3\"/>\n"
      "  </procedure>\n"
      "</pha>\n");
  ASSERT_FALSE(p.diags.hasErrors()) << p.diags.format();
  EXPECT_DOUBLE_EQ(p.module.tickLength, 0.8);
  ASSERT_EQ(p.module.loads.size(), 1u);
  EXPECT_EQ(p.module.loads[0].src, "feet.Steps");
  EXPECT_EQ(p.module.loads[0].where.line, 3);
  EXPECT_EQ(p.module.loads[0].where.column, 3);
  EXPECT_EQ(p.module.loads[0].where.fileName(), "m.pha");
  EXPECT_EQ(p.module.includes[0].src, "basic.Turns");
  ASSERT_EQ(p.module.procedures.size(), 1u);
  const Call& c = std::get<Call>(p.module.procedures[0].steps[0].item);
  EXPECT_EQ(c.name, "left_step");
  EXPECT_DOUBLE_EQ(c.duration, 1.5);
  ASSERT_TRUE(c.transition);
  EXPECT_DOUBLE_EQ(*c.transition, 0.25);
  EXPECT_EQ(c.repeat, 3u);
  EXPECT_EQ(c.where.line, 6);
  EXPECT_EQ(c.where.column, 5);
}

TEST(Parser, DefaultsR4_8) {
  const Parsed p = parse(withCall("<call name=\"a\" duration=\"2\"/>"));
  ASSERT_FALSE(p.diags.hasErrors()) << p.diags.format();
  const Call& c = std::get<Call>(p.module.procedures[0].steps[0].item);
  EXPECT_EQ(c.repeat, 1u);     // repeat default 1
  EXPECT_FALSE(c.transition);  // omitted = automatic (R4.10)
}

TEST(Parser, UnknownAttributeSuggestsTheNearestD4_3) {
  const Parsed p = parse(withCall("<call name=\"a\" duraton=\"2\"/>"));
  ASSERT_EQ(p.diags.count(Severity::Error), 2u) << p.diags.format();  // the typo, and duration missing
  EXPECT_EQ(firstError(p), "m.pha:3:3: error: unknown attribute 'duraton' on 'call'; did you mean 'duration'? [D4.3]");
  EXPECT_EQ(p.diags.items[0].suggestion, "duration");
  EXPECT_NE(p.diags.items[1].format().find("must have a duration attribute (in ticks) [R4.8]"), std::string::npos);
}

TEST(Parser, UnknownElementsD4_3AndR4_3) {
  const Parsed a =
      parse("<pha tickLength=\"1\"><procedur name=\"p\"><call name=\"a\" duration=\"1\"/></procedur></pha>");
  EXPECT_EQ(firstError(a), "m.pha:1:21: error: 'procedur' is not allowed in 'pha'; did you mean 'procedure'? [R4.3]");
  const Parsed b = parse(withCall("<cal name=\"a\" duration=\"1\"/>"));
  EXPECT_NE(firstError(b).find("'cal' is not allowed in 'procedure'; did you mean 'call'?"), std::string::npos);
  const Parsed c = parse("<pha tickLength=\"1\"><call name=\"a\" duration=\"1\"/></pha>");
  EXPECT_NE(firstError(c).find("'call' is not allowed in 'pha'"), std::string::npos);
  const Parsed d = parse(withCall("<call name=\"a\" duration=\"1\"><x/></call>"));
  EXPECT_NE(firstError(d).find("'x' is not allowed in 'call'; its children are arg [D4.3]"), std::string::npos);
  const Parsed e = parse(withCall("walk <call name=\"a\" duration=\"1\"/>"));
  EXPECT_NE(firstError(e).find("unexpected text 'walk'"), std::string::npos);
  const Parsed f = parse("<phaa tickLength=\"1\"/>");
  EXPECT_NE(firstError(f).find("the root element must be 'pha', not 'phaa'; did you mean 'pha'? [R4.2]"),
            std::string::npos);
}

TEST(Parser, CommentsAndWhitespaceAreFine) {
  const Parsed p = parse(
      "<pha tickLength=\"1\">\n<!-- a comment -->\n<procedure name=\"p\"> <call name=\"a\" duration=\" 2 \"/> "
      "</procedure></pha>");
  EXPECT_FALSE(p.diags.hasErrors()) << p.diags.format();
}

TEST(Parser, TickLengthMustBeFinitePositiveR4_2D4_4) {
  EXPECT_EQ(firstError(parse("<pha/>")),
            "m.pha:1:1: error: 'pha' must have a tickLength attribute (the length of one tick in seconds) [R4.2]");
  EXPECT_EQ(firstError(parse(withCall("<call name=\"a\" duration=\"1\"/>", "0"))),
            "m.pha:2:1: error: tickLength=\"0\" must be > 0 [D4.4]");
  EXPECT_EQ(firstError(parse(withCall("<call name=\"a\" duration=\"1\"/>", "-1"))),
            "m.pha:2:1: error: tickLength=\"-1\" must be > 0 [D4.4]");
  for (const char* bad : {"nan", "NaN", "INF", "-INF", "inf", "1e999", "0x10", "1,5", "", "1.5s"}) {
    const std::string e = firstError(parse(withCall("<call name=\"a\" duration=\"1\"/>", bad)));
    EXPECT_NE(e.find("is not a finite number"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("[D4.8]"), std::string::npos) << e;
  }
}

TEST(Parser, NumberFormsD4_8) {
  // XML Schema double forms (D4.8) and their values
  EXPECT_EQ(parseDouble("2"), 2.0);
  EXPECT_EQ(parseDouble("1.5"), 1.5);
  EXPECT_EQ(parseDouble(".5"), 0.5);
  EXPECT_EQ(parseDouble("+1"), 1.0);
  EXPECT_EQ(parseDouble("1e0"), 1.0);
  EXPECT_EQ(parseDouble("2."), 2.0);
  EXPECT_EQ(parseDouble("-2.5E-1"), -0.25);
  EXPECT_EQ(parseDouble(" 3 "), 3.0);  // XML whitespace collapses around a double
  for (const char* bad : {"INF", "-INF", "NaN", ".", "e1", "1e", "1e+", "--1", "1 2", "0x1p3", "infinity"})
    EXPECT_FALSE(parseDouble(bad)) << bad;
  // repeat: digits only
  EXPECT_EQ(parseCount("3"), 3u);
  EXPECT_EQ(parseCount("+3"), 3u);
  EXPECT_EQ(parseCount("99999999999999999999999"), UINT64_MAX);  // saturates; the linker's limit stops it
  for (const char* bad : {"2.0", "1e3", "-3", "", "+", "3x"}) EXPECT_FALSE(parseCount(bad)) << bad;
}

TEST(Parser, CallNumbersD4_4) {
  EXPECT_EQ(firstError(parse(withCall("<call name=\"a\" duration=\"0\"/>"))),
            "m.pha:3:3: error: duration=\"0\" must be > 0 [D4.4]");
  EXPECT_EQ(firstError(parse(withCall("<call name=\"a\" duration=\"1\" transition=\"-0.1\"/>"))),
            "m.pha:3:3: error: transition=\"-0.1\" must be >= 0 [D4.4]");
  EXPECT_FALSE(parse(withCall("<call name=\"a\" duration=\"1\" transition=\"0\"/>")).diags.hasErrors());
  EXPECT_EQ(firstError(parse(withCall("<call name=\"a\" duration=\"1\" repeat=\"0\"/>"))),
            "m.pha:3:3: error: repeat=\"0\" must be >= 1 [D4.4]");
  EXPECT_NE(firstError(parse(withCall("<call name=\"a\" duration=\"1\" repeat=\"2.0\"/>"))).find("digits only"),
            std::string::npos);
  EXPECT_NE(firstError(parse(withCall("<call name=\"a\" duration=\"1\" repeat=\"1e3\"/>"))).find("[D4.8]"),
            std::string::npos);
  EXPECT_NE(firstError(parse(withCall("<call duration=\"1\"/>")))
                .find("must have a name attribute (a clip or a procedure) [R4.8]"),
            std::string::npos);
}

TEST(Parser, ProceduresR4_6D4_7) {
  const Parsed dup = parse(
      "<pha tickLength=\"1\">\n<procedure name=\"p\"><call name=\"a\" duration=\"1\"/></procedure>\n"
      "<procedure name=\"p\"><call name=\"b\" duration=\"1\"/></procedure></pha>");
  EXPECT_EQ(firstError(dup),
            "m.pha:3:1: error: procedure 'p' is defined twice in this module (first at line 2); names are unique in a "
            "module [R4.6]");
  EXPECT_EQ(firstError(parse("<pha tickLength=\"1\"><procedure name=\"p\"/></pha>")),
            "m.pha:1:21: error: procedure 'p' holds no call; a procedure has one or more [D4.7]");
  EXPECT_NE(
      firstError(
          parse("<pha tickLength=\"1\"><procedure name=\"a.b\"><call name=\"x\" duration=\"1\"/></procedure></pha>"))
          .find("[R4.6]"),
      std::string::npos);
  // D4.7: any order of children
  const Parsed any = parse(
      "<pha tickLength=\"1\"><procedure name=\"p\"><call name=\"x\" duration=\"1\"/></procedure>"
      "<load src=\"a.B\"/><include src=\"c.D\"/></pha>");
  EXPECT_FALSE(any.diags.hasErrors()) << any.diags.format();
}

TEST(Parser, DottedNamesD4_5) {
  auto src = [](const std::string& s) {
    return firstError(parse("<pha tickLength=\"1\"><load src=\"" + s + "\"/></pha>"));
  };
  EXPECT_EQ(src("../../etc/passwd"),
            "m.pha:1:21: error: src=\"../../etc/passwd\": '..' cannot be used: a name never leaves ROOT [D4.5]");
  EXPECT_EQ(
      src("/abs"),
      "m.pha:1:21: error: src=\"/abs\": an absolute path cannot be used; write a dotted name relative to ROOT [D4.5]");
  EXPECT_NE(src("a/b").find("path separator"), std::string::npos);
  EXPECT_NE(src("a..b").find("'..'"), std::string::npos);
  EXPECT_NE(src("a.9b").find("component '9b'"), std::string::npos);
  EXPECT_NE(src("a.").find("empty"), std::string::npos);
  EXPECT_EQ(src("dir_1.sub-dir.File"), "");
  EXPECT_NE(firstError(parse("<pha tickLength=\"1\"><include/></pha>")).find("[R4.5]"), std::string::npos);
}

TEST(Parser, ParallelSyntaxR9) {
  const Parsed p =
      parse(withCall("<parallel duration=\"2\">"
                     "<sequence joints=\"l_hip r_hip\" weight=\"0.5\"><call name=\"a\" duration=\"1\"/><call "
                     "name=\"b\" duration=\"1\"/></sequence>"
                     "<call name=\"arms\" duration=\"3\" joints=\" l_shoulder  r_shoulder \" weight=\"cubic\"/>"
                     "</parallel>"));
  ASSERT_FALSE(p.diags.hasErrors()) << p.diags.format();
  const ParallelStep& par = std::get<ParallelStep>(p.module.procedures[0].steps[0].item);
  ASSERT_TRUE(par.duration);
  EXPECT_DOUBLE_EQ(*par.duration, 2.0);
  ASSERT_EQ(par.branches.size(), 2u);
  EXPECT_EQ(par.branches[0].joints, (std::vector<std::string>{"l_hip", "r_hip"}));
  EXPECT_DOUBLE_EQ(*par.branches[0].weight, 0.5);
  EXPECT_EQ(par.branches[0].steps.size(), 2u);
  EXPECT_EQ(par.branches[1].joints, (std::vector<std::string>{"l_shoulder", "r_shoulder"}));
  const Call& arms = std::get<Call>(par.branches[1].steps[0].item);
  EXPECT_EQ(arms.weightFunction, 3);  // cubic, the R7.6 per-call extension
  EXPECT_FALSE(par.branches[1].weight);
  // joints only on a branch
  EXPECT_NE(firstError(parse(withCall("<call name=\"a\" duration=\"1\" joints=\"l_hip\"/>")))
                .find("unknown attribute 'joints'"),
            std::string::npos);
  EXPECT_NE(firstError(parse(withCall("<parallel/>"))).find("holds no branch"), std::string::npos);
  EXPECT_NE(
      firstError(parse(withCall("<call name=\"a\" duration=\"1\" weight=\"cubc\"/>"))).find("did you mean 'cubic'?"),
      std::string::npos);
}

TEST(Parser, NotXmlIsAnErrorWithItsLine) {
  Diagnostics d;
  EXPECT_FALSE(parseModuleFile("/nonexistent/x.pha", "x", d));
  ASSERT_TRUE(d.hasErrors());
  EXPECT_EQ(d.items[0].rule, "io");
}
