// The linker (pha-spec.md §4 R4.7/R4.11/D4.1/D4.2/D4.6/D4.10/D4.11, §5 R5.3, §6 R6.1-R6.5/D6.1-D6.4,
// R9 layout, and the limits). Every expected number is worked out by hand in the comments.
#include "pha/linker.h"
#include "pha/timeline_format.h"
#include "tests/pha/support/pha_fixture.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::pha::test;

namespace {

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// ROOT with two clip files: a/Steps (left_step, right_step: 1.0 s) and b/Cool (left_step 2.0 s, x 1 s).
void twoClipFiles(const Root& r) {
  r.writeClips("a/Steps.skeleton.xml",
               {swingClip("left_step", 1.0f, "l_hip", 20), swingClip("right_step", 1.0f, "r_hip", 20)});
  r.writeClips("b/Cool.skeleton.xml", {swingClip("left_step", 2.0f, "l_hip", 30), swingClip("x", 1.0f, "l_knee", 30)});
}

Timeline mustLink(const Root& r, const std::string& entry, LinkOptions o = {}) {
  Diagnostics d;
  auto tl = r.link(entry, d, o);
  EXPECT_TRUE(tl) << d.format();
  EXPECT_FALSE(d.hasErrors()) << d.format();
  return tl ? *tl : Timeline{};
}

}  // namespace

TEST(Names, AmbiguousClipBetweenTwoLoadedFilesR4_11) {
  Root r;
  twoClipFiles(r);
  r.write("Main.pha", module("<load src=\"a.Steps\"/>\n<load src=\"b.Cool\"/>\n<procedure name=\"main\">\n"
                             "  <call name=\"left_step\" duration=\"1\"/>\n</procedure>"));
  const std::string e = r.errors("Main.pha");
  EXPECT_TRUE(contains(
      e, r.path() + "/Main.pha:6:3: error: 'left_step' is ambiguous in module 'Main': it names "
                    "a.Steps.left_step, b.Cool.left_step; write the qualified name, e.g. 'a.Steps.left_step' [R4.11]"))
      << e;
  // every candidate is listed with where it is defined (D4.6)
  EXPECT_TRUE(contains(e, "a/Steps.skeleton.xml: note: candidate: clip 'a.Steps.left_step'")) << e;
  EXPECT_TRUE(contains(e, "b/Cool.skeleton.xml: note: candidate: clip 'b.Cool.left_step'")) << e;
  EXPECT_FALSE(contains(e, "(linked)"));
  // the qualified name resolves; right_step is unique, so it may stay unqualified
  r.write("Main.pha", module("<load src=\"a.Steps\"/>\n<load src=\"b.Cool\"/>\n<procedure name=\"main\">\n"
                             "  <call name=\"b.Cool.left_step\" duration=\"1\"/><call name=\"right_step\" "
                             "duration=\"1\"/>\n</procedure>"));
  const Timeline tl = mustLink(r, "Main.pha");
  ASSERT_EQ(tl.instances.size(), 2u);
  EXPECT_EQ(tl.refOf(tl.instances[0]).name, "b.Cool.left_step");
  EXPECT_EQ(tl.refOf(tl.instances[1]).name, "a.Steps.right_step");
}

TEST(Names, AmbiguousBetweenProcedureAndClipListsWhereDefinedD4_6) {
  Root r;
  twoClipFiles(r);
  r.write("lib/Moves.pha", module("<procedure name=\"right_step\">\n<call name=\"x\" duration=\"1\"/></procedure>"));
  r.write("Main.pha", module("<load src=\"a.Steps\"/>\n<include src=\"lib.Moves\"/>\n<procedure name=\"main\">\n"
                             "  <call name=\"right_step\" duration=\"1\"/>\n</procedure>"));
  const std::string e = r.errors("Main.pha");
  EXPECT_TRUE(contains(e, "it names lib.Moves.right_step, a.Steps.right_step")) << e;
  EXPECT_TRUE(
      contains(e, r.path() + "/lib/Moves.pha:3:1: note: candidate: procedure 'lib.Moves.right_step' is defined here"))
      << e;
}

TEST(Names, QualifiedNameOfAModuleNotLoadedD4_1) {
  Root r;
  twoClipFiles(r);
  r.write("Main.pha", module("<load src=\"a.Steps\"/>\n<procedure name=\"main\">\n"
                             "  <call name=\"b.Cool.left_step\" duration=\"1\"/>\n</procedure>"));
  const std::string e = r.errors("Main.pha");
  EXPECT_TRUE(
      contains(e,
               "Main.pha:5:3: error: 'b.Cool.left_step': module 'b.Cool' is not loaded or included by 'Main'; "
               "a qualified name must name a module the caller loads or includes (or the caller itself) [D4.1]"))
      << e;
}

TEST(Names, ProcedureOfAModuleIncludedByAnIncludedModuleIsNotVisibleD4_1) {
  Root r;
  twoClipFiles(r);
  r.write(
      "C.pha",
      module(
          "<load src=\"a.Steps\"/>\n<procedure name=\"deep\">\n<call name=\"left_step\" duration=\"1\"/></procedure>"));
  r.write("B.pha",
          module("<include src=\"C\"/>\n<procedure name=\"mid\">\n<call name=\"deep\" duration=\"1\"/></procedure>"));
  r.write(
      "Main.pha",
      module("<include src=\"B\"/>\n<procedure name=\"main\">\n  <call name=\"deep\" duration=\"1\"/>\n</procedure>"));
  const std::string e = r.errors("Main.pha");
  EXPECT_TRUE(contains(e, "Main.pha:5:3: error: unknown name 'deep' in module 'Main' (searched its own procedures, B)"))
      << e;
  EXPECT_TRUE(contains(e,
                       "C.pha:4:1: note: 'deep' is a procedure of 'C', which 'Main' does not include itself (only "
                       "direct includes are searched) [D4.1]"))
      << e;
  // B may call it: B includes C directly
  EXPECT_FALSE(contains(e, "B.pha:")) << e;
}

TEST(Names, MainIsNotCallableR4_7) {
  Root r;
  twoClipFiles(r);
  r.write(
      "B.pha",
      module(
          "<load src=\"a.Steps\"/>\n<procedure name=\"main\">\n<call name=\"left_step\" duration=\"1\"/></procedure>"));
  r.write("Main.pha",
          module("<include src=\"B\"/>\n<procedure name=\"main\">\n  <call name=\"B.main\" duration=\"1\"/>\n"
                 "  <call name=\"main\" duration=\"1\"/>\n</procedure>"));
  const std::string e = r.errors("Main.pha");
  EXPECT_TRUE(contains(e,
                       "Main.pha:5:3: error: 'B.main' cannot be called: 'main' runs when its module is opened and is "
                       "not visible to calls [R4.7]"))
      << e;
  EXPECT_TRUE(contains(e, "Main.pha:6:3: error: 'main' cannot be called")) << e;
}

TEST(Names, UnknownNameSuggestsTheNearestR4_11) {
  Root r;
  twoClipFiles(r);
  r.write("Main.pha", module("<load src=\"a.Steps\"/>\n<procedure name=\"main\">\n  <call name=\"left_stp\" "
                             "duration=\"1\"/>\n</procedure>"));
  const std::string e = r.errors("Main.pha");
  EXPECT_TRUE(
      contains(e,
               "Main.pha:5:3: error: unknown name 'left_stp' in module 'Main' (searched its own procedures, a.Steps); "
               "did you mean 'left_step'? [R4.11]"))
      << e;
}

TEST(Names, CalleeBodyIsResolvedInItsOwnModuleD4_2) {
  Root r;
  r.writeClips("a/Clips.skeleton.xml", {swingClip("x", 1.0f, "l_hip", 10)});
  r.writeClips("b/Clips.skeleton.xml", {swingClip("x", 2.0f, "l_hip", 10)});
  r.write("B.pha",
          module("<load src=\"b.Clips\"/>\n<procedure name=\"p\"><call name=\"x\" duration=\"1\"/></procedure>"));
  r.write("Main.pha", module("<load src=\"a.Clips\"/>\n<include src=\"B\"/>\n<procedure name=\"main\">"
                             "<call name=\"p\" duration=\"1\"/><call name=\"x\" duration=\"1\"/></procedure>"));
  const Timeline tl = mustLink(r, "Main.pha");
  ASSERT_EQ(tl.instances.size(), 2u);
  EXPECT_EQ(tl.refOf(tl.instances[0]).name, "b.Clips.x");  // p's x is B's, called from Main
  EXPECT_EQ(tl.refOf(tl.instances[1]).name, "a.Clips.x");  // Main does not see B's loads
  EXPECT_NEAR(tl.instances[0].rate, 2.0, 1e-12);           // R6.3: 2 s played in 1 tick x 1 s
}

TEST(Names, ClipFileAndModuleShareADottedNameD4_10) {
  Root r;
  r.writeClips("lib/Steps.skeleton.xml",
               {swingClip("left_step", 1.0f, "l_hip", 10), swingClip("a.b", 1.0f, "l_hip", 5)});
  r.write("lib/Steps.pha", module("<load src=\"lib.Steps\"/>\n<procedure name=\"left_step\"><call "
                                  "name=\"lib.Steps.a.b\" duration=\"1\"/></procedure>"));
  r.write("Main.pha", module("<load src=\"lib.Steps\"/>\n<include src=\"lib.Steps\"/>\n<procedure name=\"main\">\n"
                             "  <call name=\"lib.Steps.left_step\" duration=\"1\"/>\n</procedure>"));
  const std::string e = r.errors("Main.pha");
  EXPECT_TRUE(contains(e,
                       "Main.pha:6:3: error: 'lib.Steps.left_step' is ambiguous in module 'Main': it names "
                       "lib.Steps.left_step, lib.Steps.left_step"))
      << e;
  // a clip whose name has a dot is reached qualified, the module part matched longest first
  r.write("Main.pha", module("<load src=\"lib.Steps\"/>\n<procedure name=\"main\"><call name=\"lib.Steps.a.b\" "
                             "duration=\"1\"/></procedure>"));
  const Timeline tl = mustLink(r, "Main.pha");
  EXPECT_EQ(tl.refOf(tl.instances[0]).name, "lib.Steps.a.b");
}

TEST(Names, EveryProcedureOfEveryModuleIsCheckedD4_11) {
  Root r;
  twoClipFiles(r);
  r.write(
      "Lib.pha",
      module(
          "<load src=\"a.Steps\"/>\n<procedure name=\"unused\">\n<call name=\"nothere\" duration=\"1\"/></procedure>"));
  r.write("Main.pha", module("<load src=\"a.Steps\"/>\n<include src=\"Lib\"/>\n<procedure name=\"main\">"
                             "<call name=\"left_step\" duration=\"1\"/></procedure>"));
  const std::string e = r.errors("Main.pha");
  EXPECT_TRUE(contains(e, "Lib.pha:5:1: error: unknown name 'nothere' in module 'Lib'")) << e;
}

TEST(Loading, IncludeCycleIsFineR5_1) {
  Root r;
  twoClipFiles(r);
  r.write("A.pha", module("<include src=\"B\"/>\n<load src=\"a.Steps\"/>\n<procedure name=\"main\"><call name=\"b1\" "
                          "duration=\"2\"/></procedure>\n"
                          "<procedure name=\"a1\"><call name=\"left_step\" duration=\"1\"/></procedure>"));
  r.write("B.pha",
          module("<include src=\"A\"/>\n<procedure name=\"b1\"><call name=\"a1\" duration=\"1\"/></procedure>"));
  Diagnostics d;
  LoadOptions lo;
  lo.root = r.path();
  const Program p = loadProgram(r.path() + "/A.pha", lo, d);
  EXPECT_EQ(p.modules.size(), 2u);  // each read once
  const auto tl = link(p, {}, d);
  ASSERT_TRUE(tl) << d.format();
  // b1 called for 2 ticks, S(b1) = 1: factor 2; a1 inside gets 2 ticks, S(a1) = 1: its clip 2 ticks
  ASSERT_EQ(tl->instances.size(), 1u);
  EXPECT_NEAR(tl->instances[0].ticks, 2.0, 1e-12);
  EXPECT_EQ(tl->pathOf(tl->instances[0]), (std::vector<std::string>{"A.main", "B.b1", "A.a1"}));
}

TEST(Recursion, ThroughTwoModulesShowsTheChainR5_3) {
  Root r;
  twoClipFiles(r);
  r.write("A.pha", module("<include src=\"B\"/>\n"
                          "<procedure name=\"main\">\n  <call name=\"dance\" duration=\"1\"/>\n</procedure>\n"
                          "<procedure name=\"dance\">\n  <call name=\"turn\" duration=\"1\"/>\n</procedure>"));
  r.write("B.pha", module("<include src=\"A\"/>\n<load src=\"a.Steps\"/>\n"
                          "<procedure name=\"turn\">\n  <call name=\"left_step\" duration=\"1\"/>\n  <call "
                          "name=\"A.dance\" duration=\"1\"/>\n</procedure>"));
  const std::string e = r.errors("A.pha");
  EXPECT_TRUE(
      contains(e,
               "B.pha:7:3: error: recursion: A.main -> A.dance -> B.turn -> A.dance; a procedure cannot be called "
               "from inside its own expansion [R5.3]"))
      << e;
  EXPECT_TRUE(contains(e, "A.pha:5:3: note: A.main calls A.dance here [R5.3]")) << e;
  EXPECT_TRUE(contains(e, "A.pha:8:3: note: A.dance calls B.turn here [R5.3]")) << e;
  EXPECT_TRUE(contains(e, "B.pha:7:3: note: B.turn calls A.dance here, which is already being expanded [R5.3]")) << e;
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 4) << "one error for the one cycle: " << e;
}

TEST(Recursion, DirectSelfCallR5_3) {
  Root r;
  r.write("A.pha", module("<procedure name=\"main\"><call name=\"p\" duration=\"1\"/></procedure>\n"
                          "<procedure name=\"p\">\n  <call name=\"p\" duration=\"1\"/>\n</procedure>"));
  EXPECT_TRUE(contains(r.errors("A.pha"), "A.pha:5:3: error: recursion: A.main -> A.p -> A.p;")) << r.errors("A.pha");
}

TEST(Recursion, SameProcedureFromManyPlacesIsFineR5_3) {
  Root r;
  twoClipFiles(r);
  r.write(
      "A.pha",
      module("<load src=\"a.Steps\"/>\n"
             "<procedure name=\"main\"><call name=\"p\" duration=\"1\"/><call name=\"q\" duration=\"1\"/><call "
             "name=\"p\" duration=\"1\"/></procedure>\n"
             "<procedure name=\"q\"><call name=\"p\" duration=\"1\"/><call name=\"p\" duration=\"1\"/></procedure>\n"
             "<procedure name=\"p\"><call name=\"left_step\" duration=\"1\"/></procedure>"));
  const Timeline tl = mustLink(r, "A.pha");
  // p, q(p p) and p: four left_steps of 1, 0.5, 0.5 and 1 ticks (q squeezes two 1-tick calls into 1)
  ASSERT_EQ(tl.instances.size(), 4u);
  EXPECT_NEAR(tl.instances[1].ticks, 0.5, 1e-12);
  EXPECT_NEAR(tl.instances[3].start, 2.0, 1e-12);
}

TEST(Time, NestedRescalingThreeLevelsDeepR6_2) {
  Root r;
  r.writeClips("c/X.skeleton.xml", {swingClip("x", 1.0f, "l_hip", 10)});
  r.write(
      "M.pha",
      module("<load src=\"c.X\"/>\n"
             "<procedure name=\"main\"><call name=\"L1\" duration=\"6\"/></procedure>\n"
             "<procedure name=\"L1\"><call name=\"L2\" duration=\"1\"/><call name=\"L2\" duration=\"2\"/></procedure>\n"
             "<procedure name=\"L2\"><call name=\"L3\" duration=\"3\"/><call name=\"x\" duration=\"1\"/></procedure>\n"
             "<procedure name=\"L3\"><call name=\"x\" duration=\"1\" transition=\"2\"/><call name=\"x\" "
             "duration=\"3\"/></procedure>",
             0.5));
  const Timeline tl = mustLink(r, "M.pha");
  // L1: S = 1 + 2 = 3, called for 6: factor 2.
  //  first L2 (1 tick -> 2): S(L2) = 3 + 1 = 4, factor 2 x 1/4 = 0.5
  //    L3 (3 -> 1.5): S(L3) = 1 + 3 = 4, factor 0.5 x 3/4 = 0.375: x 0.375 (transition 2 -> 0.75), x 1.125
  //    x 1 -> 0.5
  //  second L2 (2 -> 4): factor 2 x 2/4 = 1; L3 (3 -> 3): factor 0.75: x 0.75 (transition 1.5), x 2.25; x 1
  const double ticks[] = {0.375, 1.125, 0.5, 0.75, 2.25, 1.0};
  const double starts[] = {0, 0.375, 1.5, 2.0, 2.75, 5.0};
  ASSERT_EQ(tl.instances.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(tl.instances[i].ticks, ticks[i], 1e-12) << i;
    EXPECT_NEAR(tl.instances[i].start, starts[i] * 0.5, 1e-12) << i;  // R6.1: 0.5 s per tick
    EXPECT_NEAR(tl.instances[i].rate, 1.0 / (ticks[i] * 0.5), 1e-9) << i;
  }
  EXPECT_NEAR(tl.ticks, 6.0, 1e-12);
  EXPECT_NEAR(tl.instances[0].transition.ticks, 0.75, 1e-12);
  EXPECT_NEAR(tl.instances[0].transition.seconds, 0.375, 1e-12);
  EXPECT_NEAR(tl.instances[3].transition.ticks, 1.5, 1e-12);
  EXPECT_EQ(tl.pathOf(tl.instances[0]), (std::vector<std::string>{"M.main", "M.L1", "M.L2", "M.L3"}));
  EXPECT_EQ(tl.pathOf(tl.instances[2]), (std::vector<std::string>{"M.main", "M.L1", "M.L2"}));
}

TEST(Time, RepeatedClipCallD6_1) {
  Root r;
  twoClipFiles(r);
  r.write("M.pha", module("<load src=\"a.Steps\"/>\n<procedure name=\"main\">"
                          "<call name=\"left_step\" duration=\"1\" repeat=\"3\" transition=\"0.5\"/>"
                          "<call name=\"right_step\" duration=\"2\"/></procedure>",
                          0.8));
  const Timeline tl = mustLink(r, "M.pha");
  ASSERT_EQ(tl.instances.size(), 4u);
  // inner boundaries automatic, the last of the repeats takes the call's 0.5 ticks = 0.4 s
  EXPECT_EQ(tl.instances[0].transition.origin, TransitionOrigin::Auto);
  EXPECT_EQ(tl.instances[1].transition.origin, TransitionOrigin::Auto);
  EXPECT_EQ(tl.instances[2].transition.origin, TransitionOrigin::Given);
  EXPECT_NEAR(tl.instances[2].transition.seconds, 0.4, 1e-12);
  EXPECT_FALSE(tl.instances[3].hasTransition);  // D6.2
  EXPECT_NEAR(tl.instances[3].start, 3 * 0.8, 1e-12);
  EXPECT_NEAR(tl.seconds, 5 * 0.8, 1e-12);  // 1 x 3 + 2 ticks
}

TEST(Time, RepeatedProcedureTransitionOwnershipR6_5D6_3) {
  Root r;
  twoClipFiles(r);
  r.write("M.pha", module("<load src=\"a.Steps\"/>\n"
                          "<procedure name=\"p\"><call name=\"left_step\" duration=\"1\" transition=\"0.2\"/>"
                          "<call name=\"right_step\" duration=\"1\" transition=\"0.3\"/></procedure>\n"
                          "<procedure name=\"main\"><call name=\"p\" duration=\"2\" repeat=\"2\" transition=\"0.4\"/>"
                          "<call name=\"p\" duration=\"2\"/><call name=\"p\" duration=\"2\" transition=\"0\"/>"
                          "<call name=\"left_step\" duration=\"1\"/></procedure>"));
  const Timeline tl = mustLink(r, "M.pha");
  // p x2 (4 clips), p (2), p (2), left_step: 9 clips
  ASSERT_EQ(tl.instances.size(), 9u);
  auto tr = [&](int i) { return tl.instances[size_t(i)].transition; };
  EXPECT_NEAR(tr(0).ticks, 0.2, 1e-12);  // p's own, inside the repetition
  EXPECT_NEAR(tr(1).ticks, 0.3, 1e-12);  // between repetitions: p's own last (R6.5)
  EXPECT_NEAR(tr(3).ticks, 0.4, 1e-12);  // the call's, on the last repetition's last clip
  EXPECT_EQ(tr(3).origin, TransitionOrigin::Given);
  EXPECT_EQ(tr(5).origin, TransitionOrigin::Auto);  // D6.3: p's 0.3 does not leak out of the call
  EXPECT_FALSE(tr(5).known);
  EXPECT_EQ(tl.calls[tr(5).call].callee, "M.p");  // decided by main's second call
  // transition="0": origin none, a known length of 0 (D6.4)
  EXPECT_EQ(tr(7).origin, TransitionOrigin::None);
  EXPECT_TRUE(tr(7).known);
  EXPECT_EQ(tr(7).ticks, 0.0);
  EXPECT_FALSE(tl.instances[8].hasTransition);
  const auto j = nlohmann::json::parse(timelineJson(tl));
  EXPECT_EQ(j["clips"][7]["transition"]["origin"], "none");
  EXPECT_EQ(j["clips"][7]["transition"]["seconds"], 0.0);
  EXPECT_EQ(j["clips"][3]["transition"]["origin"], "given");
}

TEST(Time, EntryModulesTickLengthR6_1) {
  Root r;
  r.installSamples();
  // Opened on its own, Turns uses its own 0.5 s tick: turn_left is 2 x 1 tick = 1 s
  LinkOptions o;
  o.procedure = "turn_left";
  const Timeline tl = mustLink(r, "basic_movements/Turns.pha", o);
  EXPECT_EQ(tl.module, "basic_movements.Turns");  // D4.9: its path from ROOT
  EXPECT_DOUBLE_EQ(tl.tickLength, 0.5);
  ASSERT_EQ(tl.instances.size(), 2u);
  EXPECT_NEAR(tl.instances[1].start, 0.5, 1e-12);
  EXPECT_NEAR(tl.instances[1].rate, 2.0, 1e-6);  // 1.0 s clip in 0.5 s (R6.3)
  EXPECT_NEAR(tl.seconds, 1.0, 1e-12);
}

TEST(Time, ProcedureOptionChoosesTheEntry) {
  Root r;
  r.installSamples();
  LinkOptions o;
  o.procedure = "cool_walk";
  const Timeline tl = mustLink(r, "Walks.pha", o);
  EXPECT_EQ(tl.procedure, "cool_walk");
  EXPECT_NEAR(tl.ticks, 3.0, 1e-12);                   // 1.5 + 1.5
  EXPECT_NEAR(tl.instances[0].rate, 1.2 / 1.2, 1e-6);  // Cool_Steps are 1.2 s, played in 1.5 x 0.8 s
  o.procedure = "cool_wlak";
  EXPECT_TRUE(contains(r.errors("Walks.pha", o),
                       "module 'Walks' has no procedure 'cool_wlak'; did you mean 'cool_walk'? [R4.7]"));
}

TEST(Limits, RepeatBombFailsFastWithoutExpanding) {
  Root r;
  twoClipFiles(r);
  r.write("M.pha", module("<load src=\"a.Steps\"/>\n<procedure name=\"main\">\n"
                          "  <call name=\"left_step\" duration=\"1\" repeat=\"1000000000\"/>\n</procedure>"));
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = r.errors("M.pha");
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(contains(e,
                       "M.pha:5:3: error: expanding this call would make 1000000000 clip instances (1000000000 x 1), "
                       "over the limit of 1000000 for the whole program (--max-clips); nothing was expanded [limit]"))
      << e;
  EXPECT_LT(ms, 1000.0) << "expanding 1e9 clips would take far longer (and ~100 GB)";
}

TEST(Limits, NestedBombNamesTheCallThatCrosses) {
  Root r;
  twoClipFiles(r);
  // p = 1000 clips; 1000 calls of p = 1,000,000 is allowed (not over), the 1001st crosses at main's call
  r.write("M.pha",
          module("<load src=\"a.Steps\"/>\n<procedure name=\"p\"><call name=\"left_step\" duration=\"1\" "
                 "repeat=\"1000\"/></procedure>\n"
                 "<procedure name=\"main\">\n  <call name=\"p\" duration=\"1\" repeat=\"1001\"/>\n</procedure>"));
  EXPECT_TRUE(contains(r.errors("M.pha"),
                       "M.pha:6:3: error: expanding this call would make 1001000 clip instances (1001 x 1000)"));
  // an inner repeat that alone crosses is named at its own line, even behind a repeat of 1
  r.write("M.pha", module("<load src=\"a.Steps\"/>\n<procedure name=\"p\">\n  <call name=\"left_step\" duration=\"1\" "
                          "repeat=\"99999999999999999999\"/>\n</procedure>\n"
                          "<procedure name=\"main\"><call name=\"right_step\" duration=\"1\"/><call name=\"p\" "
                          "duration=\"1\"/></procedure>"));
  EXPECT_TRUE(
      contains(r.errors("M.pha"),
               "M.pha:5:3: error: expanding this call would make more than 18446744073709551614 clip instances"))
      << r.errors("M.pha");
  // the limit is configurable: 5 clips is fine up to --max-clips 5
  r.write("M.pha", module("<load src=\"a.Steps\"/>\n<procedure name=\"main\"><call name=\"left_step\" duration=\"1\" "
                          "repeat=\"5\"/></procedure>"));
  LinkOptions o;
  o.limits.maxClipInstances = 5;
  EXPECT_TRUE(contains(r.errors("M.pha", o), "(linked)"));
  o.limits.maxClipInstances = 4;
  EXPECT_TRUE(contains(r.errors("M.pha", o), "over the limit of 4"));
}

TEST(Limits, NestingDepthNamesTheCallThatCrossesIt) {
  Root r;
  twoClipFiles(r);
  // main (level 1) -> P0 (2) -> ... -> P299: P_k is at level k + 2, so P254's call of P255 enters level 257
  std::string body =
      "<load src=\"a.Steps\"/>\n<procedure name=\"main\"><call name=\"P0\" duration=\"1\"/></procedure>\n";
  for (int k = 0; k < 300; ++k) {
    body += "<procedure name=\"P" + std::to_string(k) + "\"><call name=\"" +
            (k == 299 ? std::string("left_step") : "P" + std::to_string(k + 1)) + "\" duration=\"1\"/></procedure>\n";
  }
  r.write("M.pha", module(body));
  // P_k is on line 5 + k (line 1 <?xml, 2 <pha, 3 load, 4 main)
  const std::string e = r.errors("M.pha");
  EXPECT_TRUE(contains(e, "M.pha:" + std::to_string(5 + 254) + ":")) << e;
  EXPECT_TRUE(contains(e, "this call nests procedures 257 deep, over the limit of 256 (--max-depth)")) << e;
  LinkOptions o;
  o.limits.maxDepth = 1000;
  EXPECT_TRUE(contains(r.errors("M.pha", o), "(linked)"));
}

TEST(LinkParallel, BranchesLanesAndRescalingR9) {
  Root r;
  twoClipFiles(r);
  r.write("M.pha", module("<load src=\"b.Cool\"/>\n<procedure name=\"main\"><call name=\"x\" duration=\"1\"/>"
                          "<parallel duration=\"4\">"
                          "<sequence joints=\"l_hip\"><call name=\"x\" duration=\"1\"/><call name=\"left_step\" "
                          "duration=\"1\"/></sequence>"
                          "<call name=\"x\" duration=\"1\" joints=\"r_hip r_knee\" weight=\"0.5\"/>"
                          "</parallel><call name=\"left_step\" duration=\"1\"/></procedure>"));
  const Timeline tl = mustLink(r, "M.pha");
  // x @0 (1); parallel @1 for 4 ticks: branch 0 S = 2 -> factor 2: x @1 (2), left_step @3 (2);
  // branch 1 S = 1 -> factor 4: x @1 (4); then left_step @5 (1). Total 6 ticks.
  ASSERT_EQ(tl.instances.size(), 5u);
  const double starts[] = {0, 1, 3, 1, 5}, ticks[] = {1, 2, 2, 4, 1};
  const uint32_t lanes[] = {0, 1, 1, 2, 0};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(tl.instances[i].start, starts[i], 1e-12) << i;
    EXPECT_NEAR(tl.instances[i].ticks, ticks[i], 1e-12) << i;
    EXPECT_EQ(tl.instances[i].lane, lanes[i]) << i;
  }
  EXPECT_NEAR(tl.ticks, 6.0, 1e-12);
  // joins: before the parallel -> first branch; each branch's end -> the clip after it
  EXPECT_EQ(tl.instances[0].next, 1u);
  EXPECT_EQ(tl.instances[1].next, 2u);
  EXPECT_EQ(tl.instances[2].next, 4u);
  EXPECT_EQ(tl.instances[3].next, 4u);
  EXPECT_FALSE(tl.instances[4].hasTransition);
  ASSERT_EQ(tl.parallels.size(), 1u);
  EXPECT_NEAR(tl.parallels[0].start, 1.0, 1e-12);
  EXPECT_NEAR(tl.parallels[0].ticks, 4.0, 1e-12);
  EXPECT_TRUE(tl.parallels[0].equalised);
  EXPECT_EQ(tl.lanes[2].joints, (std::vector<std::string>{"r_hip", "r_knee"}));
  EXPECT_DOUBLE_EQ(tl.lanes[2].weight, 0.5);
  const auto j = nlohmann::json::parse(timelineJson(tl));
  EXPECT_EQ(j["clips"][3]["branch"], 1);
  EXPECT_EQ(j["clips"][3]["joints"], nlohmann::json::array({"r_hip", "r_knee"}));
  EXPECT_FALSE(j["clips"][4].contains("branch"));
}

TEST(LinkParallel, WithoutDurationLastsAsLongAsTheLongestBranchR9) {
  Root r;
  twoClipFiles(r);
  r.write(
      "M.pha",
      module(
          "<load src=\"b.Cool\"/>\n<procedure name=\"p\"><parallel>"
          "<sequence><call name=\"x\" duration=\"1\"/><call name=\"x\" duration=\"2\"/></sequence>"
          "<call name=\"left_step\" duration=\"1\"/></parallel></procedure>\n"
          "<procedure name=\"main\"><call name=\"p\" duration=\"6\"/><call name=\"x\" duration=\"1\"/></procedure>"));
  const Timeline tl = mustLink(r, "M.pha");
  // p: parallel of branches 3 and 1 ticks lasts 3 (S(p) = 3); called for 6: factor 2.
  // branch 0: x 2 @0, x 4 @2; branch 1: left_step 2 @0 (then holds); x after p @6
  ASSERT_EQ(tl.instances.size(), 4u);
  EXPECT_NEAR(tl.instances[1].ticks, 4.0, 1e-12);
  EXPECT_NEAR(tl.instances[2].ticks, 2.0, 1e-12);
  EXPECT_NEAR(tl.instances[3].start, 6.0, 1e-12);
  EXPECT_FALSE(tl.parallels[0].equalised);
  EXPECT_NEAR(tl.parallels[0].ticks, 6.0, 1e-12);
}
