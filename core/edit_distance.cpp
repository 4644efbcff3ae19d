#include "core/edit_distance.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace hanim {

size_t editDistance(std::string_view a, std::string_view b, size_t atMost) {
  // Optimal string alignment distance; three rolling rows.
  const size_t n = a.size(), m = b.size();
  const size_t over = atMost + 1;
  if ((n > m ? n - m : m - n) > atMost) return over;  // each unmatched character costs 1
  std::vector<size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
  std::iota(prev.begin(), prev.end(), size_t{0});
  size_t prevMin = 0;
  for (size_t i = 1; i <= n; ++i) {
    cur[0] = i;
    size_t curMin = i;
    for (size_t j = 1; j <= m; ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) cur[j] = std::min(cur[j], prev2[j - 2] + 1);
      curMin = std::min(curMin, cur[j]);
    }
    // Every later cell is one more than a cell of the last two rows (or of its own row, which starts
    // at i + 1 > atMost), so none can come back within the bound.
    if (prevMin > atMost && curMin > atMost) return over;
    prevMin = curMin;
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return std::min(prev[m], over);
}

}  // namespace hanim
