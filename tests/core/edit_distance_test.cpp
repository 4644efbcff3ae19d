// core/edit_distance: the distance behind every "did you mean" of the suite, on hand-worked cases.
#include "core/edit_distance.h"

#include <gtest/gtest.h>

using hanim::editDistance;

TEST(EditDistance, CountsASwapOfNeighboursOnce) {
  EXPECT_EQ(editDistance("walk", "walk"), 0u);
  EXPECT_EQ(editDistance("walk", "wlak"), 1u);   // a swap
  EXPECT_EQ(editDistance("walk", "walks"), 1u);  // an insertion
  EXPECT_EQ(editDistance("walk", "talk"), 1u);   // a substitution
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("ca", "abc"), 3u);  // optimal string alignment: no edit of a swapped pair
  EXPECT_EQ(editDistance("--wieght", "--weight"), 1u);
}
