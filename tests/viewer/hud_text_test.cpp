// The HUD's text (viewer/hud.h): one line per branch of a parallel with its joints, the call path
// the branches share, every transition in progress; and the wrapping to the panel's width.
#include "viewer/hud.h"

#include <gtest/gtest.h>

namespace hanim::viewer {
namespace {

TEST(HudText, EveryBranchOfAParallelAndEveryTransition) {
  HudInfo info;
  info.program = "Dance.pha";
  info.procedure = "main";
  info.playing.push_back({1, "humanoid_root", "feet.Steps.right_step", {"dance.main", "dance.walk_and_wave"}, false});
  info.playing.push_back({2, "r_shoulder", "arms.Arms.wave", {"dance.main", "dance.walk_and_wave"}, true});
  info.transitions = {"branch 1: left_step -> right_step  50%  (0.20 s, auto)"};
  PlaybackClock clock(17.0);
  const std::string s = formatHud(info, clock, PlaySettings{}, "", "");
  EXPECT_NE(s.find("\nParallel: 2 branches\n  path dance.main > dance.walk_and_wave\n"), std::string::npos) << s;
  EXPECT_NE(s.find("\nBranch 1: right_step  [humanoid_root]\n"), std::string::npos) << s;
  EXPECT_NE(s.find("\nBranch 2: wave (held)  [r_shoulder]\n"), std::string::npos) << s;
  EXPECT_NE(s.find("\nTransition: branch 1: left_step -> right_step  50%  (0.20 s, auto)\n"), std::string::npos) << s;
  EXPECT_EQ(s.find("Clip:"), std::string::npos) << s;
  // the main sequence: its clip, its path, no branch lines
  info.playing = {{0, "", "Body.idle", {"dance.main"}, false}};
  info.transitions.clear();
  const std::string m = formatHud(info, clock, PlaySettings{}, "", "");
  EXPECT_NE(m.find("\nClip: Body.idle\n  path dance.main\n"), std::string::npos) << m;
  EXPECT_NE(m.find("\nTransition: -\n"), std::string::npos) << m;
  EXPECT_EQ(m.find("Branch"), std::string::npos) << m;
}

TEST(HudText, WrapsAtSpacesThenAtNamePartsThenHard) {
  EXPECT_EQ(wrapText("short\nlines stay", 12), "short\nlines stay");
  EXPECT_EQ(wrapText("Blend mode 2 (across the joint)", 16), "Blend mode 2\n    (across the\n    joint)");
  EXPECT_EQ(wrapText("samples/programs/dance/Dance.pha", 20), "samples/programs/\n    dance/Dance.pha");
  EXPECT_EQ(wrapText("Program: samples/programs/Walks.pha", 30), "Program: samples/programs/\n    Walks.pha");
  // joint names with '_' are not cut while a space fits (4 + 31 characters do not fit in 34)
  EXPECT_EQ(wrapText("Branch 2: wave  [r_sternoclavicular r_shoulder]", 34),
            "Branch 2: wave\n    [r_sternoclavicular\n    r_shoulder]");
  EXPECT_EQ(wrapText("r_sternoclavicular", 10), "r_\n    sterno\n    clavic\n    ular");  // no space: '_', then hard
  // a space early in the line and a long name after it: the name is broken, not the space
  EXPECT_EQ(wrapText("Clip: feet_movements1.Steps.right_step", 34), "Clip: feet_movements1.Steps.\n    right_step");
  EXPECT_EQ(wrapText("abcdefghijklmnop", 8), "abcdefgh\n    ijkl\n    mnop");  // 8, then 4 + 4
  for (const std::string& t : {std::string("Program: samples/programs/dance/Dance.pha"),
                               std::string("Branch 2: wave  [r_sternoclavicular r_shoulder]")}) {
    const std::string w = wrapText(t, 20);
    size_t start = 0;
    while (start < w.size()) {
      const size_t end = std::min(w.find('\n', start), w.size());
      EXPECT_LE(end - start, 20u) << w;
      start = end + 1;
    }
  }
}

}  // namespace
}  // namespace hanim::viewer
