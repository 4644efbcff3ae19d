// Complexity guards for generated worst cases: "time stays bounded" checked as a growth
// ratio, not as a timer. The work is run at size n and 8n and the thread CPU times compared: linear
// work gives a ratio near 8, quadratic near 64. Each size is timed three times and the fastest
// kept, so a busy machine does not make the test flaky; sizes are chosen so the small run takes
// milliseconds, well above the clock's resolution.
#pragma once

#include <functional>

namespace hanim::test {

/// CPU seconds of the fastest of three calls of `work`, on this thread.
double fastestCpuSeconds(const std::function<void()>& work);

/// fastestCpuSeconds(work(8n)) / fastestCpuSeconds(work(n)).
double growthRatio(const std::function<void(int)>& work, int n);

/// The bound the tests use: well above linear (8) and n log n (~9-10), well below quadratic (64).
constexpr double kLinearGrowthBound = 24.0;

}  // namespace hanim::test
