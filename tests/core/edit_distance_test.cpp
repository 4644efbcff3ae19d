// core/edit_distance: the distance behind every "did you mean" of the suite, on hand-worked cases.
#include "core/edit_distance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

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

TEST(EditDistance, ADistanceOverTheBoundIsTheBoundPlusOne) {
  EXPECT_EQ(editDistance("walk", "wlak", 1), 1u);  // within the bound: the distance itself
  EXPECT_EQ(editDistance("walk", "wlak", 0), 1u);
  EXPECT_EQ(editDistance("abcdef", "ghijkl", 3), 4u);  // 6 substitutions
  EXPECT_EQ(editDistance("abcdef", "ghijkl", 6), 6u);
  // lengths 10,000 and 7: at least 9,993 apart, over a bound of 2,500
  EXPECT_EQ(editDistance(std::string(10'000, 'x'), "l_elbow", 2'500), 2'501u);
  EXPECT_EQ(editDistance(std::string(10'000, 'x'), std::string(10'000, 'y'), 3), 4u);
  EXPECT_EQ(editDistance(std::string(1'000, 'x'), std::string(1'000, 'x'), 0), 0u);  // the whole table
}

namespace {

/// The optimal string alignment distance from its definition, with the whole table: the reference
/// for the rolling, bounded computation.
size_t fullTable(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace

TEST(EditDistance, EveryBoundAgreesWithTheWholeTable) {
  std::mt19937 rng(7);
  for (int k = 0; k < 2'000; ++k) {
    // short strings over three letters: many swaps, matches and near misses
    std::string a(rng() % 9, 'a'), b(rng() % 9, 'a');
    for (char& c : a) c = static_cast<char>('a' + rng() % 3);
    for (char& c : b) c = static_cast<char>('a' + rng() % 3);
    const size_t full = fullTable(a, b);
    ASSERT_EQ(editDistance(a, b), full) << a << " / " << b;
    for (size_t bound = 0; bound <= 9; ++bound)
      ASSERT_EQ(editDistance(a, b, bound), std::min(full, bound + 1)) << a << " / " << b << " within " << bound;
  }
}
