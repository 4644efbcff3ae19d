// Property test of language 2 (pha-spec §10): random programs — procedures with params, calls
// with args, `repeat count`, `if`/`else` on params, over clips of known length — are linked, and
// the clip sequence and every clip's ticks are compared with a small evaluator written here, which
// reads the generated program's own tree (not the XML) and applies R6.2/R10.9 as the spec says.
#include "pha/linker.h"
#include "tests/pha/support/pha_fixture.h"

#include <gtest/gtest.h>

#include <random>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::pha::test;

namespace {

// An expression over one param: `{pI + k}` (k may be 0 or negative).
struct Term {
  int param = -1;  // -1 = a literal
  int offset = 0;
  std::string text(const std::vector<std::string>& params) const {
    if (param < 0) return std::to_string(offset);
    return "{" + params[size_t(param)] +
           (offset > 0   ? " + " + std::to_string(offset)
            : offset < 0 ? " - " + std::to_string(-offset)
                         : "") +
           "}";
  }
  int value(const std::vector<int>& env) const { return (param < 0 ? 0 : env[size_t(param)]) + offset; }
};

struct Step {
  enum Kind { ClipCall, ProcCall, Repeat, If } kind = ClipCall;
  int clip = 0, proc = 0;
  int duration = 1;               // ticks (whole numbers keep the rescaling exact enough)
  int repeat = 1;                 // a call's repeat attribute
  std::vector<Term> args;         // ProcCall: one per param of the callee
  Term count;                     // Repeat
  Term test;                      // If: test is value(param) > test.offset
  std::vector<Step> body, other;  // Repeat/If bodies; If's else
  bool hasElse = false;
};

struct Proc {
  std::vector<std::string> params;
  std::vector<int> defaults;
  std::vector<Step> body;
};

const char* const kClips[] = {"left_step", "right_step", "swing"};

class Generator {
 public:
  explicit Generator(uint32_t seed) : rng_(seed) {}

  std::vector<Proc> program() {
    std::vector<Proc> procs(size_t(pick(1, 4)));
    for (size_t i = 0; i < procs.size(); ++i) {
      Proc& p = procs[i];
      const int n = pick(0, 2);
      for (int k = 0; k < n; ++k)
        p.params.push_back("p" + std::to_string(i) + "_" + std::to_string(k)), p.defaults.push_back(pick(0, 3));
      // one call that is always played, so no evaluated body is empty (R10.9)
      p.body.push_back(clipCall());
      p.body.push_back(randomStep(procs, int(i), int(p.params.size()), 2));
      if (pick(0, 1)) p.body.push_back(randomStep(procs, int(i), int(p.params.size()), 2));
    }
    return procs;
  }

 private:
  int pick(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }

  Term term(int params, int lo, int hi) {
    Term t;
    t.param = params > 0 && pick(0, 2) ? pick(0, params - 1) : -1;
    t.offset = t.param < 0 ? pick(std::max(lo, 0), hi) : pick(0, 1);
    return t;
  }

  Step clipCall() {
    Step s;
    s.clip = pick(0, 2);
    s.duration = pick(1, 3);
    s.repeat = pick(1, 2);
    return s;
  }

  Step randomStep(const std::vector<Proc>& procs, int self, int params, int depth) {
    const int kind = depth == 0 ? 0 : pick(0, 3);
    if (kind == 0 || (kind == 1 && self == 0)) return clipCall();
    Step s;
    if (kind == 1) {  // a call of an earlier procedure (no recursion, R10.10)
      s.kind = Step::ProcCall;
      s.proc = pick(0, self - 1);
      s.duration = pick(1, 4);
      s.repeat = pick(1, 2);
      for (size_t k = 0; k < procs[size_t(s.proc)].params.size(); ++k) s.args.push_back(term(params, 0, 3));
      return s;
    }
    if (kind == 2) {
      s.kind = Step::Repeat;
      s.count = term(params, 0, 3);
      s.body.push_back(randomStep(procs, self, params, depth - 1));
      return s;
    }
    s.kind = Step::If;
    s.test = Term{params > 0 ? pick(0, params - 1) : -1, pick(0, 2)};
    s.body.push_back(randomStep(procs, self, params, depth - 1));
    s.hasElse = pick(0, 1);
    if (s.hasElse) s.other.push_back(randomStep(procs, self, params, depth - 1));
    return s;
  }

  std::mt19937 rng_;
};

std::string xmlOf(const std::vector<Step>& steps, const Proc& p, const std::vector<Proc>& procs) {
  std::string s;
  for (const Step& st : steps) {
    switch (st.kind) {
      case Step::ClipCall:
        s += std::string("<call name=\"") + kClips[st.clip] + "\" duration=\"" + std::to_string(st.duration) +
             "\" repeat=\"" + std::to_string(st.repeat) + "\"/>";
        break;
      case Step::ProcCall: {
        const Proc& q = procs[size_t(st.proc)];
        s += "<call name=\"q" + std::to_string(st.proc) + "\" duration=\"" + std::to_string(st.duration) +
             "\" repeat=\"" + std::to_string(st.repeat) + "\">";
        for (size_t k = 0; k < st.args.size(); ++k)
          s += "<arg name=\"" + q.params[k] + "\" value=\"" + st.args[k].text(p.params) + "\"/>";
        s += "</call>";
        break;
      }
      case Step::Repeat:
        s += "<repeat count=\"" + st.count.text(p.params) + "\">" + xmlOf(st.body, p, procs) + "</repeat>";
        break;
      case Step::If: {
        const std::string lhs = st.test.param < 0 ? "1" : p.params[size_t(st.test.param)];
        s += "<if test=\"{" + lhs + " &gt; " + std::to_string(st.test.offset) + "}\">" + xmlOf(st.body, p, procs) +
             "</if>";
        if (st.hasElse) s += "<else>" + xmlOf(st.other, p, procs) + "</else>";
        break;
      }
    }
  }
  return s;
}

std::string moduleOf(const std::vector<Proc>& procs) {
  std::string s = "<load src=\"a.Steps\"/>\n";
  for (size_t i = 0; i < procs.size(); ++i) {
    s += "<procedure name=\"q" + std::to_string(i) + "\">";
    for (size_t k = 0; k < procs[i].params.size(); ++k)
      s += "<param name=\"" + procs[i].params[k] + "\" default=\"" + std::to_string(procs[i].defaults[k]) + "\"/>";
    s += xmlOf(procs[i].body, procs[i], procs) + "</procedure>\n";
  }
  s +=
      "<procedure name=\"main\"><call name=\"q" + std::to_string(procs.size() - 1) + "\" duration=\"10\"/></procedure>";
  return s;
}

// ---- the evaluator of this test: (clip, ticks) in the caller's ticks ----

struct Played {
  int clip;
  double ticks;
};

void evalSteps(const std::vector<Proc>& procs, const std::vector<Step>& steps, const std::vector<int>& env,
               std::vector<Played>& out, double& own);

// One expansion of procedure q with `env`, rescaled so that it lasts `duration` ticks (R6.2 on
// the body as evaluated, R10.9).
void expand(const std::vector<Proc>& procs, int q, const std::vector<int>& env, double duration,
            std::vector<Played>& out) {
  std::vector<Played> inner;
  double own = 0;
  evalSteps(procs, procs[size_t(q)].body, env, inner, own);
  for (Played& p : inner) out.push_back(Played{p.clip, p.ticks * duration / own});
}

void evalSteps(const std::vector<Proc>& procs, const std::vector<Step>& steps, const std::vector<int>& env,
               std::vector<Played>& out, double& own) {
  for (const Step& st : steps) {
    switch (st.kind) {
      case Step::ClipCall:
        for (int r = 0; r < st.repeat; ++r) out.push_back(Played{st.clip, double(st.duration)});
        own += st.duration * st.repeat;
        break;
      case Step::ProcCall: {
        std::vector<int> args;
        for (const Term& t : st.args) args.push_back(t.value(env));
        for (int r = 0; r < st.repeat; ++r) expand(procs, st.proc, args, st.duration, out);
        own += st.duration * st.repeat;
        break;
      }
      case Step::Repeat:
        for (int k = 0; k < st.count.value(env); ++k) evalSteps(procs, st.body, env, out, own);
        break;
      case Step::If:
        evalSteps(procs, (st.test.param < 0 ? 1 : env[size_t(st.test.param)]) > st.test.offset ? st.body : st.other,
                  env, out, own);
        break;
    }
  }
}

}  // namespace

TEST(Language2Property, RandomProgramsAgreeWithAnIndependentEvaluatorR10_9) {
  Root r;
  r.writeClips("a/Steps.skeleton.xml",
               {swingClip("left_step", 1.0f, "l_hip", 20), swingClip("right_step", 1.5f, "r_hip", 20),
                swingClip("swing", 2.0f, "l_knee", 30)});
  int linked = 0;
  for (uint32_t seed = 1; seed <= 300; ++seed) {
    const std::vector<Proc> procs = Generator(seed).program();
    r.write("P.pha", module(moduleOf(procs)));
    std::vector<Played> want;
    expand(procs, int(procs.size() - 1), procs.back().defaults, 10.0, want);
    Diagnostics d;
    const auto tl = r.link("P.pha", d);
    ASSERT_TRUE(tl) << "seed " << seed << "\n" << d.format() << moduleOf(procs);
    ++linked;
    ASSERT_EQ(tl->instances.size(), want.size()) << "seed " << seed << "\n" << moduleOf(procs);
    double total = 0;
    for (size_t i = 0; i < want.size(); ++i) {
      const ClipInstance& in = tl->instances[i];
      const std::string name = tl->refOf(in).name;
      EXPECT_EQ(name.substr(name.rfind('.') + 1), kClips[want[i].clip]) << "seed " << seed << " clip " << i;
      EXPECT_NEAR(in.ticks, want[i].ticks, 1e-9 * want[i].ticks) << "seed " << seed << " clip " << i;
      EXPECT_NEAR(in.start / tl->tickLength, total, 1e-9 * (1 + total)) << "seed " << seed << " clip " << i;
      total += want[i].ticks;
    }
    EXPECT_NEAR(tl->ticks, 10.0, 1e-9) << "seed " << seed;
    EXPECT_NEAR(total, 10.0, 1e-9) << "seed " << seed;
  }
  EXPECT_EQ(linked, 300);
}
