// pha/name_syntax: dotted names (D4.5) and the "did you mean" candidates (D4.3/D4.6), on
// hand-worked cases.
#include "pha/name_syntax.h"

#include <gtest/gtest.h>

using namespace hanim::pha;

TEST(NameSyntax, ComponentsAndDottedNames) {
  EXPECT_TRUE(isNameComponent("left_step"));
  EXPECT_TRUE(isNameComponent("_x-2"));
  EXPECT_FALSE(isNameComponent("2x"));
  EXPECT_FALSE(isNameComponent(""));
  EXPECT_FALSE(isNameComponent("a.b"));
  EXPECT_EQ(splitDotted("a..b"), (std::vector<std::string>{"a", "", "b"}));
  EXPECT_EQ(splitDotted("feet_movements1.Steps"), (std::vector<std::string>{"feet_movements1", "Steps"}));
  EXPECT_EQ(dottedNameProblem("feet_movements1.Steps"), "");
  EXPECT_NE(dottedNameProblem("../x"), "");
  EXPECT_NE(dottedNameProblem("a/b"), "");
  EXPECT_NE(dottedNameProblem("/abs"), "");
  EXPECT_NE(dottedNameProblem("a."), "");
  EXPECT_NE(dottedNameProblem("a.9b"), "");
}

TEST(NameSyntax, NearestNamesWithinTypoDistance) {
  const std::vector<std::string> names{"left_step", "right_step", "left_stop", "turn", "left_step"};
  // |name| = 9, so the limit is max(2, 9 / 3) = 3: left_step is 1 away (a swap), left_stop 2 (two
  // substitutions), right_step 5 ("left" -> "right" 4, plus the swap), turn further
  EXPECT_EQ(nearestNames("left_stpe", names), (std::vector<std::string>{"left_step", "left_stop"}));
  EXPECT_EQ(nearestNames("left_step", names, 3), (std::vector<std::string>{"left_stop"}));  // exact left out
  EXPECT_TRUE(nearestNames("jump", names).empty());
  EXPECT_EQ(quotedList({"a"}), "'a'");
  EXPECT_EQ(quotedList({"a", "b", "c"}), "'a', 'b' or 'c'");
}
