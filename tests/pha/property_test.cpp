// Property: for random well-formed programs, the clips a procedure call expands to last
// exactly duration x repeat x (all R6.2 factors above it) x tickLength, and clips abut (R6.4).
// The expected values come from the test's own model of the program it wrote, not from the linker.
#include "tests/pha/support/pha_fixture.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::pha::test;

namespace {

struct ModelCall {
  bool clip = false;
  int target = 0;  // clip index or procedure index
  double duration = 0;
  int repeat = 1;
};

struct Model {
  double tickLength = 1;
  std::vector<std::vector<ModelCall>> procedures;  // the last one is main
  std::map<int, std::pair<int, int>> callAtLine;   // line -> (procedure, call)
  double ticks(int p) const {
    double s = 0;
    for (const ModelCall& c : procedures[size_t(p)]) s += c.duration * c.repeat;
    return s;
  }
};

std::string number(std::mt19937& rng, double lo, double hi, double* value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", std::uniform_real_distribution<double>(lo, hi)(rng));
  *value = std::strtod(buf, nullptr);
  return buf;
}

std::string generate(std::mt19937& rng, Model& m) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  std::string text = "<?xml version=\"1.0\"?>\n";  // line 1
  std::string tick = number(rng, 0.1, 2.0, &m.tickLength);
  text += "<pha tickLength=\"" + tick + "\">\n<load src=\"c.Clips\"/>\n";  // lines 2, 3
  int line = 4;
  const int n = pick(1, 7);
  for (int p = 0; p <= n; ++p) {
    const bool isMain = p == n;
    text += "<procedure name=\"" + (isMain ? std::string("main") : "P" + std::to_string(p)) + "\">\n";
    ++line;
    std::vector<ModelCall> calls;
    const int k = pick(1, 4);
    for (int i = 0; i < k; ++i) {
      ModelCall c;
      c.clip = p == 0 || pick(0, 2) == 0;
      c.target = c.clip ? pick(0, 3) : pick(0, p - 1);
      std::string d = number(rng, 0.05, 5.0, &c.duration);
      c.repeat = pick(1, 3);
      text += "  <call name=\"" + (c.clip ? "c" + std::to_string(c.target) : "P" + std::to_string(c.target)) +
              "\" duration=\"" + d + "\" repeat=\"" + std::to_string(c.repeat) + "\"" +
              (pick(0, 1) ? " transition=\"0.1\"" : "") + "/>\n";
      m.callAtLine[line] = {p, i};
      ++line;
      calls.push_back(c);
    }
    text += "</procedure>\n";
    ++line;
    m.procedures.push_back(calls);
  }
  return text + "</pha>\n";
}

}  // namespace

TEST(Property, CallClipLengthsSumToDurationTimesRepeatR6_2) {
  Root r;
  r.writeClips("c/Clips.skeleton.xml", {swingClip("c0", 0.5f, "l_hip", 10), swingClip("c1", 1.0f, "r_hip", 10),
                                        swingClip("c2", 1.7f, "l_knee", 10), swingClip("c3", 3.0f, "r_knee", 10)});
  std::mt19937 rng(20261213);
  size_t checkedCalls = 0;
  for (int program = 0; program < 150; ++program) {
    SCOPED_TRACE("program " + std::to_string(program));
    Model m;
    const std::string text = generate(rng, m);
    r.write("M.pha", text);
    Diagnostics d;
    const auto tl = r.link("M.pha", d);
    ASSERT_TRUE(tl) << d.format() << text;
    const int mainIndex = int(m.procedures.size()) - 1;

    // Sum the seconds under every procedure expansion (a path node).
    std::vector<double> sum(tl->paths.size(), 0.0);
    for (const ClipInstance& in : tl->instances)
      for (uint32_t n = in.path; n != kNone; n = tl->paths[n].parent) sum[n] += in.seconds;

    // Expected: d x repeat x product of (d_i / S_i) of the calls above x tickLength.
    for (uint32_t n = 1; n < tl->paths.size(); ++n) {
      std::vector<std::pair<int, int>> chain;  // calls from main down to this node
      for (uint32_t k = n; k != 0; k = tl->paths[k].parent)
        chain.push_back(m.callAtLine.at(tl->calls[tl->paths[k].call].line));
      double scale = 1.0;
      for (size_t i = chain.size(); i-- > 1;) {
        const ModelCall& c = m.procedures[size_t(chain[i].first)][size_t(chain[i].second)];
        scale *= c.duration / m.ticks(c.target);
      }
      const ModelCall& c = m.procedures[size_t(chain[0].first)][size_t(chain[0].second)];
      EXPECT_NEAR(sum[n], c.duration * c.repeat * scale * m.tickLength, 1e-9) << text;
      ++checkedCalls;
    }
    // The whole program: its ticks (R6.4), and clips abut.
    EXPECT_NEAR(sum[0], m.ticks(mainIndex) * m.tickLength, 1e-9);
    EXPECT_NEAR(tl->seconds, m.ticks(mainIndex) * m.tickLength, 1e-9);
    for (size_t i = 1; i < tl->instances.size(); ++i)
      EXPECT_NEAR(tl->instances[i].start, tl->instances[i - 1].start + tl->instances[i - 1].seconds, 1e-9);
  }
  EXPECT_GT(checkedCalls, 300u) << "the generator should exercise many procedure calls";
}
