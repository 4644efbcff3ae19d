#include "tests/support/growth.h"

#include <algorithm>
#include <ctime>

namespace hanim::test {

namespace {
double threadCpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
}  // namespace

double fastestCpuSeconds(const std::function<void()>& work) {
  double best = 1e300;
  for (int i = 0; i < 3; ++i) {
    const double t0 = threadCpu();
    work();
    best = std::min(best, threadCpu() - t0);
  }
  return std::max(best, 1e-6);
}

double growthRatio(const std::function<void(int)>& work, int n) {
  const double small = fastestCpuSeconds([&] { work(n); });
  const double large = fastestCpuSeconds([&] { work(8 * n); });
  return large / small;
}

}  // namespace hanim::test
