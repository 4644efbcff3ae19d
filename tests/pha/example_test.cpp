// The original's example (pha-spec.md §12) linked from the committed sample programs, on clip files
// of known lengths (Steps 0.9 s, turn halves 1.0 s), so every number below is hand arithmetic.
#include "pha/cli/program.h"
#include "pha/timeline_format.h"
#include "tests/pha/support/pha_fixture.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::pha::test;

namespace {

struct Expected {
  const char* clip;
  double startTicks, ticks;
  const char* inner;       // innermost procedure of the path
  const char* origin;      // transition origin, "" = no transition (D6.2)
  double transitionTicks;  // for given/none
};

// Hand-worked from §12 (ticks; 1 tick = 0.8 s):
//  1. normal_walk d=1.8: S = 1+1 = 2, factor 0.9 -> left 0.9 @0, right 0.9 @0.9          (R6.2)
//  2. normal_walk d=2.3: factor 1.15 -> left 1.15 @1.8, right 1.15 @2.95
//  3. normal_walk d=2 x5: factor 1 -> 10 clips of 1 tick @4.1 .. @13.1
//  4. turn_left d=4 t=0.5: Turns.turn_left is turn_left_half d=1 x2, S = 2, factor 2
//     -> 2 ticks @14.1 (inner repeat boundary: auto, D6.1) and @16.1 (given 0.5, R6.5)
//  5. limp_walk d=2 t=0.5 x5: S = 1.3+0.7 = 2, factor 1 -> left 1.3 @18.1+2k, right 0.7 @19.4+2k;
//     the boundaries between repetitions keep limp_walk's own (auto); the 5th right_step @27.4 gets
//     the call's 0.5 (R6.5)
//  6. turn_right d=4: S = 2, factor 2 -> 2 ticks @28.1 with its own transition 0.25 x 2 = 0.5
//     (transitions rescale too, R6.2) and 2 ticks @30.1, the program's last clip (D6.2)
//  Total 1.8 + 2.3 + 2x5 + 4 + 2x5 + 4 = 32.1 ticks = 25.68 s.
std::vector<Expected> expected() {
  std::vector<Expected> e;
  const char* L = "feet_movements1.Steps.left_step";
  const char* R = "feet_movements1.Steps.right_step";
  e.push_back({L, 0.0, 0.9, "Walks.normal_walk", "auto", 0});
  e.push_back({R, 0.9, 0.9, "Walks.normal_walk", "auto", 0});
  e.push_back({L, 1.8, 1.15, "Walks.normal_walk", "auto", 0});
  e.push_back({R, 2.95, 1.15, "Walks.normal_walk", "auto", 0});
  for (int k = 0; k < 5; ++k) {
    e.push_back({L, 4.1 + 2 * k, 1.0, "Walks.normal_walk", "auto", 0});
    e.push_back({R, 5.1 + 2 * k, 1.0, "Walks.normal_walk", "auto", 0});
  }
  e.push_back({"basic_movements.turn_clips.turn_left_half", 14.1, 2.0, "basic_movements.Turns.turn_left", "auto", 0});
  e.push_back(
      {"basic_movements.turn_clips.turn_left_half", 16.1, 2.0, "basic_movements.Turns.turn_left", "given", 0.5});
  for (int k = 0; k < 5; ++k) {
    e.push_back({L, 18.1 + 2 * k, 1.3, "Walks.limp_walk", "auto", 0});
    e.push_back({R, 19.4 + 2 * k, 0.7, "Walks.limp_walk", k == 4 ? "given" : "auto", k == 4 ? 0.5 : 0});
  }
  e.push_back(
      {"basic_movements.turn_clips.turn_right_half", 28.1, 2.0, "basic_movements.More_Turns.turn_right", "given", 0.5});
  e.push_back(
      {"basic_movements.turn_clips.turn_right_half", 30.1, 2.0, "basic_movements.More_Turns.turn_right", "", 0});
  return e;
}

}  // namespace

TEST(Example12, TotalsAndEveryClip) {
  Root root;
  root.installSamples();
  Diagnostics d;
  const auto tl = root.link("Walks.pha", d);
  ASSERT_TRUE(tl) << d.format();
  EXPECT_EQ(d.count(Severity::Error), 0u) << d.format();
  EXPECT_EQ(tl->module, "Walks");         // D4.9
  EXPECT_DOUBLE_EQ(tl->tickLength, 0.8);  // R6.1: the entry's, not Turns' 0.5
  EXPECT_NEAR(tl->ticks, 32.1, 1e-12);
  EXPECT_NEAR(tl->seconds, 25.68, 1e-12);

  const auto e = expected();
  ASSERT_EQ(tl->instances.size(), e.size());  // 2 + 2 + 10 + 2 + 10 + 2 = 28
  for (size_t i = 0; i < e.size(); ++i) {
    SCOPED_TRACE("clip #" + std::to_string(i + 1));
    const ClipInstance& in = tl->instances[i];
    EXPECT_EQ(tl->refOf(in).name, e[i].clip);
    EXPECT_NEAR(in.start, e[i].startTicks * 0.8, 1e-9);
    EXPECT_NEAR(in.ticks, e[i].ticks, 1e-12);
    EXPECT_NEAR(in.seconds, e[i].ticks * 0.8, 1e-12);
    const double natural = tl->refOf(in).name.find("turn") != std::string::npos ? 1.0 : 0.9;
    EXPECT_NEAR(in.rate, natural / (e[i].ticks * 0.8), 1e-6);  // R6.3 (clip lengths are float32)
    const auto path = tl->pathOf(in);
    ASSERT_EQ(path.size(), 2u);
    EXPECT_EQ(path[0], "Walks.main");
    EXPECT_EQ(path[1], e[i].inner);
    if (std::string(e[i].origin).empty()) {
      EXPECT_FALSE(in.hasTransition);  // D6.2
    } else {
      ASSERT_TRUE(in.hasTransition);
      EXPECT_EQ(originName(in.transition.origin), std::string(e[i].origin));
      if (in.transition.origin == TransitionOrigin::Given) {
        EXPECT_TRUE(in.transition.known);
        EXPECT_NEAR(in.transition.ticks, e[i].transitionTicks, 1e-12);
        EXPECT_NEAR(in.transition.seconds, e[i].transitionTicks * 0.8, 1e-12);
      } else {
        EXPECT_FALSE(in.transition.known);
      }
      EXPECT_EQ(in.next, i + 1);
    }
  }
}

TEST(Example12, FirstNormalWalkGivesTwoClipsOf072Seconds) {
  Root root;
  root.installSamples();
  Diagnostics d;
  const auto tl = root.link("Walks.pha", d);
  ASSERT_TRUE(tl) << d.format();
  // 1.8 / 2 = 0.9 ticks each, x 0.8 s = 0.72 s; rate 0.9 s / 0.72 s = 1.25 (architecture.md §5)
  EXPECT_NEAR(tl->instances[0].seconds, 0.72, 1e-12);
  EXPECT_NEAR(tl->instances[1].seconds, 0.72, 1e-12);
  EXPECT_NEAR(tl->instances[0].rate, 1.25, 1e-6);
  EXPECT_NEAR(tl->instances[1].start, 0.72, 1e-12);
}

TEST(Example12, TransitionAfterLimpWalkSitsOnItsFifthRightStep) {
  Root root;
  root.installSamples();
  Diagnostics d;
  const auto tl = root.link("Walks.pha", d);
  ASSERT_TRUE(tl) << d.format();
  // Clips 17..26 (1-based) are limp_walk's; its fifth right_step is clip 26, index 25.
  const ClipInstance& fifth = tl->instances[25];
  EXPECT_EQ(tl->refOf(fifth).name, "feet_movements1.Steps.right_step");
  EXPECT_NEAR(fifth.start, 27.4 * 0.8, 1e-9);  // 18.1 + 4 x 2 + 1.3
  EXPECT_EQ(fifth.transition.origin, TransitionOrigin::Given);
  EXPECT_NEAR(fifth.transition.seconds, 0.4, 1e-12);  // 0.5 ticks x 0.8 s
  // and the one call site that decided it is main's limp_walk call (line 24 of Walks.pha)
  EXPECT_EQ(tl->calls[fifth.transition.call].line, 24);
  EXPECT_EQ(tl->calls[fifth.transition.call].callee, "Walks.limp_walk");
  // the four right_steps before it keep limp_walk's own automatic boundary (R6.5)
  for (int k = 0; k < 4; ++k) EXPECT_EQ(tl->instances[17 + 2 * k].transition.origin, TransitionOrigin::Auto);
}

TEST(Example12, JsonFollowsTheContract) {
  Root root;
  root.installSamples();
  Diagnostics d;
  auto tl = root.link("Walks.pha", d);
  ASSERT_TRUE(tl) << d.format();
  tl->program = "Walks.pha";
  const auto j = nlohmann::json::parse(timelineJson(*tl));
  EXPECT_EQ(j["program"], "Walks.pha");
  EXPECT_EQ(j["procedure"], "main");
  EXPECT_EQ(j["tickLength"], 0.8);
  EXPECT_EQ(j["ticks"], 32.1);  // exactly, after the 12-digit rounding
  EXPECT_EQ(j["seconds"], 25.68);
  EXPECT_EQ(j["mode"], 2);
  const auto& c0 = j["clips"][0];
  EXPECT_EQ(c0["clip"], "feet_movements1.Steps.left_step");
  EXPECT_EQ(c0["source"], "feet_movements1/Steps.skeleton.xml");
  EXPECT_EQ(c0["path"], nlohmann::json::array({"Walks.main", "Walks.normal_walk"}));
  EXPECT_EQ(c0["start"], 0.0);
  EXPECT_EQ(c0["seconds"], 0.72);
  EXPECT_EQ(c0["ticks"], 0.9);
  EXPECT_NEAR(c0["rate"].get<double>(), 1.25, 1e-6);   // 0.9 s is stored as float32
  EXPECT_TRUE(c0["transition"]["seconds"].is_null());  // auto, not computed by the linker
  EXPECT_TRUE(c0["transition"]["ticks"].is_null());
  EXPECT_EQ(c0["transition"]["origin"], "auto");
  EXPECT_EQ(j["clips"][25]["transition"]["seconds"], 0.4);
  EXPECT_EQ(j["clips"][25]["transition"]["origin"], "given");
  EXPECT_FALSE(j["clips"][27].contains("transition"));  // D6.2
  EXPECT_FALSE(c0.contains("branch"));
  // key order as in architecture.md §5
  const std::string text = timelineJson(*tl);
  EXPECT_LT(text.find("\"program\""), text.find("\"procedure\""));
  EXPECT_LT(text.find("\"mode\""), text.find("\"clips\""));
  EXPECT_LT(text.find("\"clip\""), text.find("\"source\""));
  EXPECT_LT(text.find("\"rate\""), text.find("\"transition\""));
}

TEST(Example12, CommittedSamplesLinkWithTheSameTotals) {
  // The committed samples (whatever clip files they ship) give the same structure: 32.1 ticks.
  LoadOptions lo;
  lo.x3dClips = pha::cli::x3dClipLoader();  // the samples ship X3D clips, converted on the fly (R4.4)
  if (!lo.x3dClips) GTEST_SKIP() << "built without the X3D converter";
  Diagnostics d;
  Program p = loadProgram(sampleProgramsDir() + "/Walks.pha", lo, d);
  const auto tl = link(p, {}, d);
  ASSERT_TRUE(tl) << d.format();
  EXPECT_NEAR(tl->seconds, 25.68, 1e-12);
  EXPECT_EQ(tl->instances.size(), 28u);
  // R5.2: Turns and More_Turns both load basic_movements.turn_clips, which is read once
  EXPECT_EQ(p.clipFiles.size(), 3u);
  EXPECT_EQ(p.modules.size(), 3u);
}
