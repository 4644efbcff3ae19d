#include "pha/linker.h"

#include "pha/evaluation.h"
#include "pha/link_graph.h"
#include "pha/name_resolution.h"
#include "pha/name_syntax.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

namespace hanim::pha {

namespace {

constexpr uint32_t kMissing = UINT32_MAX;

uint64_t saturatingMul(uint64_t a, uint64_t b) {
  if (a == 0 || b == 0) return 0;
  return a > UINT64_MAX / b ? UINT64_MAX : a * b;
}
uint64_t saturatingAdd(uint64_t a, uint64_t b) { return a > UINT64_MAX - b ? UINT64_MAX : a + b; }

/// Calls every call of a body, nested parallels, sequences, ifs, elses and repeats included;
/// `conditional` says whether the call sits inside an if, else or repeat (D10.1: evaluated only
/// when the value says so).
template <class F>
void forEachCall(const std::vector<Step>& steps, F&& f, bool conditional = false) {
  for (const Step& s : steps) {
    if (const Call* c = std::get_if<Call>(&s.item)) {
      f(*c, conditional);
    } else if (const ParallelStep* p = std::get_if<ParallelStep>(&s.item)) {
      for (const Sequence& b : p->branches) forEachCall(b.steps, f, conditional);
    } else if (const IfStep* i = std::get_if<IfStep>(&s.item)) {
      forEachCall(i->then, f, true);
      forEachCall(i->otherwise, f, true);
    } else if (const RepeatStep* r = std::get_if<RepeatStep>(&s.item)) {
      forEachCall(r->body, f, true);
    }
  }
}

class Linker {
 public:
  Linker(const Program& p, const LinkOptions& o, Diagnostics& d) : p_(p), o_(o), d_(d), g_(p) {
    const size_t n = g_.procOf.size();
    state_.assign(n, 0);
    poisoned_.assign(n, 0);
    count_.assign(n, 0);
    depth_.assign(n, 0);
  }

  std::optional<Timeline> run() {
    // D4.11, R10.11: every name without {} of every procedure of every module read.
    for (uint32_t m = 0; m < p_.modules.size(); ++m)
      for (const Procedure& proc : p_.modules[m].procedures)
        forEachCall(proc.steps, [&](const Call& c, bool) { resolveStatic(m, proc, c); });
    checkInheritance();
    checkStaticArgs();
    markDynamic();
    // The procedures as written that the flattening can expand (the others are evaluated).
    for (uint32_t id = 0; id < g_.procOf.size(); ++id)
      if (!g_.dynamic[id]) g_.bodies[id].steps = g_.linkAsWritten(g_.proc(id).steps);

    const Module& entryModule = p_.modules[p_.entry];
    const Callee entryCallee = findProcedure(p_, p_.entry, o_.procedure);  // its own or inherited (R10.13)
    uint32_t entryId = kMissing;
    if (entryCallee.kind == Callee::Procedure) {
      entryId = g_.procId(entryCallee);
    } else if (o_.requireEntry) {
      std::vector<std::string> names;
      for (uint32_t b : baseChain(p_, p_.entry))
        for (const Procedure& pr : p_.modules[b].procedures) names.push_back(pr.name);
      const auto near = nearestNames(o_.procedure, names, 3);
      d_.error(entryModule.path, entryModule.where.line, entryModule.where.column,
               "module '" + entryModule.dottedName + "' has no procedure '" + o_.procedure + "'" +
                   (near.empty() ? std::string() : "; did you mean " + quotedList(near) + "?") +
                   (o_.procedure == "main" && !names.empty()
                        ? " (to check or play one procedure of a library module, name it with --procedure)"
                        : ""),
               "R4.7");
    }
    // R5.3 everywhere (the entry first, so its chains start at the entry), with counts and depths.
    if (entryId != kMissing) walk(entryId);
    for (uint32_t id = 0; id < g_.procOf.size(); ++id) walk(id);

    if (entryId == kMissing) return std::nullopt;
    uint32_t entryBody = entryId;
    if (g_.dynamic[entryId] || !o_.arguments.empty()) {
      // Language 2: the entry and what it calls are evaluated for their values (pha/evaluation.h).
      if (d_.hasErrors()) return std::nullopt;
      auto b = evaluateEntry(g_, entryId, p_.entry, o_.arguments, o_.limits, d_, entryArguments_);
      if (!b) return std::nullopt;
      entryBody = *b;
      if (!measureEvaluated(entryBody)) return std::nullopt;
    } else if (poisoned_[entryId]) {
      return std::nullopt;
    }
    // The limits are judged whatever else is wrong, so one run reports them with the rest.
    const bool within = withinLimits(entryBody);
    if (!within || d_.hasErrors()) return std::nullopt;
    return build(entryBody);
  }

 private:
  void error(const Location& at, const std::string& message, const std::string& rule) {
    d_.error(at.fileName(), at.line, at.column, message, rule);
  }
  void note(const Location& at, const std::string& message, const std::string& rule = {}) {
    d_.note(at.fileName(), at.line, at.column, message, rule);
  }

  // ---- names, inheritance and args, checked when the modules are read (D10.1) ----

  void resolveStatic(uint32_t m, const Procedure& proc, const Call& c) {
    if (c.name.empty()) return;  // written with {} (resolved when expanded, R10.11) or reported
    if (c.name.compare(0, 6, "super.") != 0) {
      g_.resolved[&c] = resolveCall(p_, m, c, d_);
      return;
    }
    // R10.13: super.v inside an override runs the next implementation up the chain.
    const std::string name = c.name.substr(6);
    if (!proc.isOverride) {
      error(c.where, "'" + c.name + "': super. can only be called inside an override=\"true\" procedure", "R10.13");
      return;
    }
    const uint32_t base = p_.bases[m];
    const Callee up = base == kMissing ? Callee{} : findProcedure(p_, base, name);
    if (up.kind != Callee::Procedure) {
      error(c.where,
            "'" + c.name + "': no base module of '" + p_.modules[m].dottedName + "' has a procedure '" + name + "'",
            "R10.13");
      return;
    }
    Callee ce = up;
    ce.via = m;
    g_.resolved[&c] = ce;
    g_.superCalls.insert(&c);
  }

  // R10.12: extends cycles; override and virtual.
  void checkInheritance() {
    for (uint32_t m = 0; m < p_.modules.size(); ++m) {
      const Module& mod = p_.modules[m];
      if (p_.bases[m] != kMissing) {
        std::vector<uint32_t> seen{m};
        for (uint32_t b = p_.bases[m]; b != kMissing; b = p_.bases[b]) {
          if (b == m) {
            std::string text;
            for (uint32_t s : seen) text += p_.modules[s].dottedName + " -> ";
            error(mod.extendsWhere, "extends cycle: " + text + mod.dottedName, "R10.12");
            break;
          }
          if (std::find(seen.begin(), seen.end(), b) != seen.end()) break;  // a cycle further up
          seen.push_back(b);
        }
      }
      for (const Procedure& pr : mod.procedures) {
        const uint32_t base = p_.bases[m];
        const Callee up = base == kMissing ? Callee{} : findProcedure(p_, base, pr.name);
        if (up.kind == Callee::Procedure) {
          const Procedure& bp = p_.modules[up.a].procedures[up.b];
          const std::string bn = qualifiedProcedureName(p_, up.a, up.b);
          if (!pr.isOverride)
            error(pr.where,
                  "procedure '" + pr.name + "' has the name of '" + bn +
                      "', which this module inherits; write override=\"true\" to replace it",
                  "R10.12");
          else if (!bp.isVirtual && !bp.isOverride)
            error(pr.where, "procedure '" + pr.name + "' overrides '" + bn + "', which is not virtual=\"true\"",
                  "R10.12");
        } else if (pr.isOverride) {
          error(pr.where,
                "procedure '" + pr.name + "' says override=\"true\" but " +
                    (base == kMissing && mod.extends.empty() ? "module '" + mod.dottedName + "' extends no module"
                                                             : "no base module has a procedure '" + pr.name + "'"),
                "R10.12");
        }
      }
    }
  }

  // R10.2 where the callee is known when the module is read: arg names, required params, args
  // to clips.
  void checkStaticArgs() {
    for (uint32_t m = 0; m < p_.modules.size(); ++m)
      for (const Procedure& proc : p_.modules[m].procedures)
        forEachCall(proc.steps, [&](const Call& c, bool) {
          auto it = g_.resolved.find(&c);
          if (it == g_.resolved.end() || it->second.kind == Callee::Unresolved) return;
          if (it->second.kind == Callee::Clip) {
            if (!c.args.empty())
              error(c.args.front().where, "'" + c.name + "' is a clip; only procedures take args", "R10.2");
            return;
          }
          const uint32_t id = g_.procId(it->second);
          const Procedure& pr = g_.proc(id);
          std::vector<std::string> names;
          for (const Param& p : pr.params) names.push_back(p.name);
          for (const Arg& a : c.args) {
            if (pr.findParam(a.name)) continue;
            const auto near = nearestNames(a.name, names, 1);
            error(a.where,
                  "procedure '" + g_.qualifiedName(id) + "' has no param '" + a.name + "'" +
                      (near.empty() ? (names.empty() ? std::string("; it takes no params")
                                                     : "; its params are " + quotedList(names))
                                    : "; did you mean '" + near.front() + "'?"),
                  "R10.2");
            if (!near.empty()) d_.items.back().suggestion = near.front();
          }
          for (const Param& p : pr.params) {
            if (p.defaultValue) continue;
            bool given = false;
            for (const Arg& a : c.args) given = given || a.name == p.name;
            if (!given)
              error(c.where,
                    "procedure '" + g_.qualifiedName(id) + "' needs param '" + p.name +
                        "' (it has no default): pass <arg name=\"" + p.name + "\" value=\"...\"/>",
                    "R10.1");
          }
        });
  }

  // A procedure is evaluated per call when it uses language 2 or calls (through any chain) one
  // that does or a virtual procedure (whose implementation depends on the receiver, R10.13).
  void markDynamic() {
    const size_t n = g_.procOf.size();
    g_.dynamic.assign(n, 0);
    std::vector<std::vector<uint32_t>> callers(n);
    std::vector<uint32_t> work;
    for (uint32_t id = 0; id < n; ++id) {
      const Procedure& pr = g_.proc(id);
      bool dyn = pr.language2;
      forEachCall(pr.steps, [&](const Call& c, bool) {
        if (!c.templates.empty() || !c.args.empty()) dyn = true;
        auto it = g_.resolved.find(&c);
        if (it == g_.resolved.end() || it->second.kind != Callee::Procedure) return;
        const uint32_t q = g_.procId(it->second);
        const Procedure& callee = g_.proc(q);
        if (callee.isVirtual || callee.isOverride) dyn = true;
        callers[q].push_back(id);
      });
      if (dyn) g_.dynamic[id] = 1, work.push_back(id);
    }
    while (!work.empty()) {
      const uint32_t q = work.back();
      work.pop_back();
      for (uint32_t c : callers[q])
        if (!g_.dynamic[c]) g_.dynamic[c] = 1, work.push_back(c);
    }
  }

  // ---- recursion, counts and depths of the procedures as written (R5.3, limits) ----

  struct Frame {
    uint32_t proc;
    const Call* via;  // the call that entered it (nullptr for a walk's start)
    std::vector<std::pair<const Call*, uint32_t>> edges;
    size_t next = 0;
  };

  // The calls evaluated whenever the procedure is (D10.1: not those inside if, else or repeat).
  Frame frame(uint32_t id, const Call* via) const {
    Frame f{id, via, {}, 0};
    forEachCall(g_.proc(id).steps, [&](const Call& c, bool conditional) {
      if (conditional || g_.superCalls.count(&c)) return;
      auto it = g_.resolved.find(&c);
      if (it != g_.resolved.end() && it->second.kind == Callee::Procedure)
        f.edges.emplace_back(&c, g_.procId(it->second));
    });
    return f;
  }

  // Iterative depth-first walk: a chain of 10,000 procedures needs no deep C++ stack.
  void walk(uint32_t start) {
    if (state_[start] != 0) return;
    std::vector<Frame> stack;
    state_[start] = 1;
    stack.push_back(frame(start, nullptr));
    while (!stack.empty()) {
      Frame& f = stack.back();
      if (f.next < f.edges.size()) {
        const auto [call, q] = f.edges[f.next++];
        if (state_[q] == 1) {
          reportRecursion(stack, *call, q);
        } else if (state_[q] == 0) {
          state_[q] = 1;
          stack.push_back(frame(q, call));  // f is not used after this
        }
        continue;
      }
      finish(f.proc);
      stack.pop_back();
    }
  }

  void reportRecursion(const std::vector<Frame>& stack, const Call& call, uint32_t q) {
    std::string chain;
    for (const Frame& f : stack) chain += g_.qualifiedName(f.proc) + " -> ";
    chain += g_.qualifiedName(q);
    error(call.where, "recursion: " + chain + "; a procedure cannot be called from inside its own expansion", "R5.3");
    for (size_t i = 1; i < stack.size(); ++i)
      note(stack[i].via->where,
           g_.qualifiedName(stack[i - 1].proc) + " calls " + g_.qualifiedName(stack[i].proc) + " here", "R5.3");
    note(call.where,
         g_.qualifiedName(stack.back().proc) + " calls " + g_.qualifiedName(q) +
             " here, which is already being expanded",
         "R5.3");
  }

  // Clip instances of one expansion of body `id` (saturating) and the deepest procedure level
  // below it; `bad` when a callee could not be measured.
  void measure(uint32_t id, uint64_t& count, uint32_t& depth, bool& bad) const {
    for (const LinkedCall* c : g_.callsOf(id)) {
      if (c->body != kNone) {
        const uint32_t q = c->body;
        if (q < g_.procOf.size() && (state_[q] != 2 || poisoned_[q])) bad = true;
        count = saturatingAdd(count, saturatingMul(c->repeat, count_[q]));
        depth = std::max(depth, depth_[q]);
      } else if (c->callee.kind == Callee::Clip) {
        count = saturatingAdd(count, c->repeat);
      } else {
        bad = true;
      }
    }
  }

  void finish(uint32_t id) {
    uint64_t count = 0;
    uint32_t depth = 0;
    bool bad = g_.dynamic[id] != 0;  // measured per evaluated body instead
    if (!bad) measure(id, count, depth, bad);
    count_[id] = count;
    depth_[id] = depth == UINT32_MAX ? depth : depth + 1;
    poisoned_[id] = bad;
    state_[id] = 2;
  }

  // The evaluated bodies: R5.3 over every chain (a body reached again through another chain
  // must not hold a procedure of this chain), then counts and depths bottom-up.
  bool measureEvaluated(uint32_t entry) {
    const size_t n = g_.bodies.size(), first = g_.procOf.size();
    count_.resize(n, 0);
    depth_.resize(n, 0);
    std::vector<uint8_t> state(n, 0);
    std::vector<std::vector<uint32_t>> below(n);  // procedures evaluated inside each body
    std::vector<uint32_t> onStack(first, 0);
    struct Visit {
      uint32_t body;
      std::vector<const LinkedCall*> calls;
      size_t next = 0;
    };
    std::vector<Visit> stack;
    auto push = [&](uint32_t b) {
      state[b] = 1;
      ++onStack[g_.bodies[b].proc];
      stack.push_back(Visit{b, g_.callsOf(b), 0});
    };
    push(entry);
    while (!stack.empty()) {
      Visit& v = stack.back();
      if (v.next < v.calls.size()) {
        const LinkedCall* c = v.calls[v.next++];
        const uint32_t q = c->body;
        if (q == kNone || q < first) continue;  // a clip, or a body as written (walked already)
        uint32_t repeated = kNone;
        if (state[q] == 1 || onStack[g_.bodies[q].proc]) {
          repeated = g_.bodies[q].proc;
        } else if (state[q] == 2) {
          for (uint32_t pr : below[q])
            if (onStack[pr]) repeated = pr;
        }
        if (repeated != kNone) {
          std::string text;
          for (const Visit& s : stack) text += g_.shownName(s.body) + " -> ";
          text += g_.shownName(q);
          if (state[q] == 2 && g_.bodies[q].proc != repeated) text += " -> ... -> " + g_.qualifiedName(repeated);
          error(c->origin->where, "recursion: " + text + "; a procedure cannot be called from inside its own expansion",
                "R5.3");
          return false;
        }
        if (state[q] == 0) push(q);
        continue;
      }
      const uint32_t b = v.body;
      std::vector<uint32_t> mine;
      for (const LinkedCall* c : v.calls) {
        const uint32_t q = c->body;
        if (q == kNone || q < first) continue;
        mine.push_back(g_.bodies[q].proc);
        mine.insert(mine.end(), below[q].begin(), below[q].end());
      }
      std::sort(mine.begin(), mine.end());
      mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
      below[b] = std::move(mine);
      uint64_t count = 0;
      uint32_t depth = 0;
      bool bad = false;
      measure(b, count, depth, bad);
      count_[b] = count;
      depth_[b] = depth == UINT32_MAX ? depth : depth + 1;
      if (bad) return false;  // a callee as written was poisoned: reported
      state[b] = 2;
      --onStack[g_.bodies[b].proc];
      stack.pop_back();
    }
    return true;
  }

  bool withinLimits(uint32_t entry) {
    const LinkLimits& lim = o_.limits;
    if (depth_[entry] > lim.maxDepth) {
      // Follow the deepest chain down to the call that enters level maxDepth + 1.
      uint32_t id = entry, level = 1;
      std::string chain = g_.shownName(entry);
      for (;;) {
        const LinkedCall* deepest = nullptr;
        uint32_t next = 0;
        for (const LinkedCall* c : g_.callsOf(id)) {
          const uint32_t q = c->body;
          if (q != kNone && depth_[q] + 1 == depth_[id]) {
            deepest = c, next = q;
            break;
          }
        }
        if (!deepest) break;  // cannot happen: depth_ came from these calls
        chain += " -> " + g_.shownName(next);
        if (level + 1 > lim.maxDepth) {
          error(deepest->origin->where,
                "this call nests procedures " + std::to_string(level + 1) + " deep, over the limit of " +
                    std::to_string(lim.maxDepth) +
                    " (--max-depth): " + (chain.size() > 400 ? "... " + chain.substr(chain.size() - 400) : chain),
                "limit");
          return false;
        }
        id = next, ++level;
      }
      return false;
    }
    if (count_[entry] > lim.maxClipInstances) {
      // Descend while one expansion of the callee alone would cross the remaining budget; the
      // call found is the one whose repeat (or clip) crosses it.
      uint32_t id = entry;
      uint64_t budget = lim.maxClipInstances;
      for (;;) {
        uint64_t running = 0;
        const LinkedCall* crossing = nullptr;
        uint32_t into = kMissing;
        for (const LinkedCall* c : g_.callsOf(id)) {
          const uint32_t q = c->body;
          const uint64_t one = q == kNone ? 1 : count_[q];
          const uint64_t all = saturatingMul(c->repeat, one);
          if (saturatingAdd(running, all) > budget) {
            crossing = c;
            if (q != kNone && one > budget - running) into = q;
            break;
          }
          running = saturatingAdd(running, all);
        }
        if (!crossing) break;
        if (into != kMissing) {
          budget -= running;
          id = into;
          continue;
        }
        const uint32_t q = crossing->body;
        const uint64_t one = q == kNone ? 1 : count_[q];
        const uint64_t total = saturatingMul(crossing->repeat, one);
        error(crossing->origin->where,
              "expanding this call would make " +
                  (total == UINT64_MAX ? std::string("more than 18446744073709551614") : std::to_string(total)) +
                  " clip instances (" + std::to_string(crossing->repeat) + " x " + std::to_string(one) +
                  "), over the limit of " + std::to_string(lim.maxClipInstances) +
                  " for the whole program (--max-clips); nothing was expanded",
              "limit");
        return false;
      }
      d_.error(p_.modules[p_.entry].path, 0, 0,
               "the program would expand to more than " + std::to_string(lim.maxClipInstances) + " clip instances",
               "limit");
      return false;
    }
    return true;
  }

  // ---- flattening (R6.1-R6.5, D6.1-D6.3) ----

  // Flattens the entry procedure. The expansion is an explicit stack of frames, not C++
  // recursion: a program may nest procedures up to LinkLimits::maxDepth (the CLI allows 10,000)
  // and the stack frames of a recursive walk overflow long before that under AddressSanitizer.
  class Builder {
   public:
    Builder(const Linker& l, Timeline& tl) : l_(l), tl_(tl) {}

    /// Appends every clip instance of one expansion of procedure `id` at tick `t` (entry ticks),
    /// scaled by `scale` (R6.2), under path node `path`, on lane `lane`.
    void expandProcedure(uint32_t id, double scale, double t, uint32_t path, uint32_t lane) {
      t_ = t;
      std::vector<Frame> stack;
      stack.push_back(Frame::ofBody(&l_.g_.stepsOf(id), scale, path, lane));
      while (!stack.empty()) {
        // `f` is a copy's worth of state only until the next push_back; every branch below
        // finishes with f before pushing.
        Frame& f = stack.back();
        switch (f.kind) {
          case Frame::Body: {
            if (f.next == f.body->order.size()) {
              stack.pop_back();
              break;
            }
            const uint32_t o = f.body->order[f.next++];
            const double scale = f.scale;
            const uint32_t path = f.path, lane = f.lane;
            if (!(o & LinkedBody::kParallelStep)) {
              const LinkedCall& c = f.body->calls[o];
              if (c.body == kNone)
                clipCall(c, scale, path, lane);
              else
                stack.push_back(procedureCall(c, scale, path, lane));
            } else {
              stack.push_back(parallelBegin(f.body->parallels[o & ~LinkedBody::kParallelStep], scale, path, lane));
            }
            break;
          }
          case Frame::Repeat: {
            if (f.r < f.call->repeat) {
              // Each repetition starts exactly at t0 + r * D (no drift from summing the inner clips).
              t_ = f.t0 + double(f.r) * f.oneTicks;
              ++f.r;
              const Frame inner = Frame::ofBody(&l_.g_.stepsOf(f.q), f.inner, f.node, f.lane);
              stack.push_back(inner);
              break;
            }
            t_ = f.t0 + double(f.call->repeat) * f.oneTicks;
            // R6.5/D6.3: the call's transition belongs to the last clip(s) of the last repetition;
            // the boundaries between repetitions keep the callee's own last transition.
            const Transition tr = transition(*f.call, f.scale, f.site);
            for (uint32_t i : pending_[f.lane]) tl_.instances[i].transition = tr;
            stack.pop_back();
            break;
          }
          case Frame::Parallel: {
            const LinkedParallel& par = *f.par;
            if (f.branch > 0) {  // the branch f.branch - 1 is finished
              const uint32_t bl = f.lanes.back();
              f.ends.insert(f.ends.end(), pending_[bl].begin(), pending_[bl].end());
            }
            if (f.branch < par.branches.size()) {
              const uint32_t bi = f.branch++;
              const LinkedBranch& b = par.branches[bi];
              const LinkedBody& steps = l_.g_.linked[b.steps];
              const uint32_t bl = newLane(f.lane, f.index, bi);
              tl_.lanes[bl].joints = b.joints;
              tl_.lanes[bl].weight = b.weight;
              // The clip before the parallel leads into the first branch (see ClipInstance::next).
              if (bi == 0) pending_[bl] = f.before;
              f.lanes.push_back(bl);
              // R9: with `duration`, every branch is rescaled to it; without, branches keep their ticks.
              // A sequence's own `duration` (language 2) rescales it as a call rescales a procedure.
              const double bscale = par.duration ? f.scale * *par.duration / steps.ticks
                                    : b.duration ? f.scale * *b.duration / steps.ticks
                                                 : f.scale;
              t_ = f.t0;
              const Frame inner = Frame::ofBody(&steps, bscale, f.path, bl);
              stack.push_back(inner);
              break;
            }
            parallelEnd(f);
            stack.pop_back();
            break;
          }
        }
      }
    }
    uint32_t procName(uint32_t id) {
      auto [it, fresh] = procNames_.try_emplace(id, uint32_t(tl_.procedures.size()));
      if (fresh) tl_.procedures.push_back(l_.g_.qualifiedName(id));
      return it->second;
    }
    const LinkedCall* bad = nullptr;  // first call whose instance got a non-finite or zero length

   private:
    /// One level of the expansion stack.
    struct Frame {
      enum Kind : uint8_t { Body, Repeat, Parallel } kind = Body;
      double scale = 1;  ///< entry ticks per own tick of the body being expanded (R6.2)
      uint32_t path = 0, lane = 0;
      // Body: the steps and the next one to expand.
      const LinkedBody* body = nullptr;
      size_t next = 0;
      // Repeat: a procedure call, expanded once per repetition from t0.
      const LinkedCall* call = nullptr;
      uint32_t q = 0, site = 0, node = 0;
      double inner = 1, oneTicks = 0, t0 = 0;
      uint64_t r = 0;
      // Parallel: the branches, expanded one after another from t0.
      const LinkedParallel* par = nullptr;
      uint32_t index = 0;
      size_t branch = 0;
      double length = 0;
      std::vector<uint32_t> before, ends, lanes;

      static Frame ofBody(const LinkedBody* steps, double scale, uint32_t path, uint32_t lane) {
        Frame f;
        f.kind = Body, f.body = steps, f.scale = scale, f.path = path, f.lane = lane;
        return f;
      }
    };

    uint32_t newLane(uint32_t parent, uint32_t parallel, uint32_t branch) {
      tl_.lanes.push_back(Lane{parent, parallel, branch, {}, -1.0, kNone, kNone});
      pending_.emplace_back();
      return uint32_t(tl_.lanes.size() - 1);
    }
    uint32_t site(const Location& where, const void* key, const std::string& callee) {
      auto [it, fresh] = sites_.try_emplace(key, uint32_t(tl_.calls.size()));
      if (fresh) tl_.calls.push_back(CallSite{where.fileName(), where.line, where.column, callee});
      return it->second;
    }
    uint32_t clipRef(const Callee& c) {
      const uint64_t key = (uint64_t(c.a) << 32) | c.b;
      auto [it, fresh] = clips_.try_emplace(key, uint32_t(tl_.clips.size()));
      if (fresh) {
        const LoadedClipFile& f = l_.p_.clipFiles[c.a];
        const Clip* clip = &f.data->clips[c.b];
        tl_.clips.push_back(ClipRef{f.dottedName + "." + clip->name, c.a, c.b, clip, double(clip->length)});
      }
      return it->second;
    }

    Transition transition(const LinkedCall& c, double scale, uint32_t siteId) const {
      Transition tr;
      tr.call = siteId;
      tr.weightFunction = c.weightFunction;
      if (c.transition < 0) {
        tr.origin = TransitionOrigin::Auto;  // R4.10
      } else if (c.transition == 0) {
        tr.origin = TransitionOrigin::None;
        tr.known = true;
      } else {
        tr.origin = TransitionOrigin::Given;
        tr.known = true;
        tr.ticks = tr.givenTicks = c.transition * scale;  // R6.2: transitions are rescaled too
        tr.seconds = tr.ticks * tl_.tickLength;
      }
      return tr;
    }

    void append(ClipInstance inst, uint32_t lane) {
      const uint32_t index = uint32_t(tl_.instances.size());
      for (uint32_t p : pending_[lane]) tl_.instances[p].next = index;
      pending_[lane].assign(1, index);
      Lane& ln = tl_.lanes[lane];
      if (ln.first == kNone) ln.first = index;
      ln.last = index;
      tl_.instances.push_back(inst);
    }

    /// A call of a clip: `repeat` instances, one after another from t_ (R6.2, R6.3, D6.1).
    void clipCall(const LinkedCall& c, double scale, uint32_t path, uint32_t lane) {
      const double oneTicks = c.duration * scale;  // one repetition, in entry ticks (R6.2)
      const uint32_t ref = clipRef(c.callee);
      const uint32_t siteId = site(c.origin->where, c.origin, tl_.clips[ref].name);
      for (uint64_t r = 0; r < c.repeat; ++r) {
        ClipInstance inst;
        inst.start = t_ * tl_.tickLength;
        inst.ticks = oneTicks;
        inst.seconds = oneTicks * tl_.tickLength;
        inst.rate = tl_.clips[ref].length / inst.seconds;  // R6.3
        if (!(inst.seconds > 0) || !std::isfinite(inst.seconds) || !std::isfinite(inst.rate) || !(inst.rate > 0))
          bad = bad ? bad : &c;
        inst.clip = ref;
        inst.path = path;
        inst.call = siteId;
        inst.lane = lane;
        if (r + 1 < c.repeat) {
          inst.transition.origin = TransitionOrigin::Auto;  // D6.1: inner boundaries are automatic
          inst.transition.call = siteId;
          inst.transition.weightFunction = c.weightFunction;
        } else {
          inst.transition = transition(c, scale, siteId);  // D6.1: the last one uses the call's
        }
        append(inst, lane);
        t_ += oneTicks;
      }
    }

    /// A call of a procedure: rescaled by D / S (R6.2), expanded once per repetition (all share
    /// one path node). Returns the frame that does the repetitions.
    Frame procedureCall(const LinkedCall& c, double scale, uint32_t path, uint32_t lane) {
      const uint32_t body = c.body;
      Frame f;
      f.kind = Frame::Repeat;
      f.call = &c;
      f.q = body;
      f.scale = scale;
      f.lane = lane;
      f.oneTicks = c.duration * scale;
      f.inner = scale * c.duration / l_.ticksOf(body);
      const Body& b = l_.g_.bodies[body];
      f.site = site(c.origin->where, c.origin, l_.g_.qualifiedName(b.proc));
      tl_.paths.push_back(PathNode{path, procName(b.proc), f.site, b.args});
      f.node = uint32_t(tl_.paths.size() - 1);
      f.path = path;
      f.t0 = t_;
      return f;
    }

    /// Starts a parallel (R9): its record, and the frame that expands its branches from t_.
    Frame parallelBegin(const LinkedParallel& par, double scale, uint32_t path, uint32_t lane) {
      Frame f;
      f.kind = Frame::Parallel;
      f.par = &par;
      f.scale = scale;
      f.path = path;
      f.lane = lane;
      f.site = site(par.origin->where, par.origin, "parallel");
      f.index = uint32_t(tl_.parallels.size());
      tl_.parallels.push_back(Parallel{});
      double longest = 0;
      for (const LinkedBranch& b : par.branches)
        longest = std::max(longest, b.duration ? *b.duration : l_.g_.linked[b.steps].ticks);
      f.length = par.duration ? *par.duration : longest;  // own ticks
      f.before = pending_[lane];
      f.t0 = t_;
      return f;
    }

    /// Every branch is expanded: the clip after the parallel follows the last clip of every branch.
    void parallelEnd(Frame& f) {
      pending_[f.lane] = std::move(f.ends);
      Parallel& rec = tl_.parallels[f.index];
      rec.start = f.t0 * tl_.tickLength;
      rec.ticks = f.length * f.scale;
      rec.seconds = rec.ticks * tl_.tickLength;
      rec.equalised = f.par->duration.has_value();
      rec.call = f.site;
      rec.lanes = std::move(f.lanes);
      t_ = f.t0 + f.length * f.scale;
    }

    const Linker& l_;
    Timeline& tl_;
    double t_ = 0;  ///< the expansion's current tick (entry ticks)
    std::vector<std::vector<uint32_t>> pending_{1};
    std::unordered_map<const void*, uint32_t> sites_;
    std::unordered_map<uint64_t, uint32_t> clips_;
    std::unordered_map<uint32_t, uint32_t> procNames_;
  };

  std::optional<Timeline> build(uint32_t entry) {
    const Module& mod = p_.modules[p_.entry];
    Timeline tl;
    tl.program = p_.entryFile;
    tl.module = mod.dottedName;
    tl.procedure = o_.procedure;
    tl.tickLength = mod.tickLength;  // R6.1: the entry module's
    tl.mode = o_.mode;
    tl.ticks = ticksOf(entry);
    tl.seconds = tl.ticks * tl.tickLength;
    tl.instances.reserve(size_t(count_[entry]));
    for (const LoadedClipFile& f : p_.clipFiles) tl.files.push_back(ClipFile{f.dottedName, f.source, f.path, f.data});
    tl.lanes.push_back(Lane{});
    Builder b(*this, tl);
    tl.paths.push_back(PathNode{kNone, b.procName(g_.bodies[entry].proc), kNone, g_.bodies[entry].args});
    b.expandProcedure(entry, 1.0, 0.0, 0, 0);
    if (b.bad) {
      char d[32];
      std::snprintf(d, sizeof d, "%.9g", b.bad->duration);
      error(b.bad->origin->where,
            std::string("this call's clips get no usable length: duration=\"") + d +
                "\" times the rescaling factors above it (R6.2) and the tick length underflows to 0 or overflows",
            "D4.4");
      return std::nullopt;
    }
    for (ClipInstance& i : tl.instances) i.hasTransition = i.next != kNone;  // D6.2 for the last ones
    tl.arguments = g_.arguments;
    tl.entryArguments = entryArguments_;
    return tl;
  }

  /// S of a body (R6.2): as written, or as evaluated (R10.9).
  double ticksOf(uint32_t body) const { return g_.stepsOf(body).ticks; }

  const Program& p_;
  const LinkOptions& o_;
  Diagnostics& d_;
  LinkGraph g_;
  Arguments entryArguments_;
  std::vector<uint8_t> state_, poisoned_;
  std::vector<uint64_t> count_;
  std::vector<uint32_t> depth_;
};

}  // namespace

std::optional<Timeline> link(const Program& program, const LinkOptions& options, Diagnostics& diags) {
  if (program.modules.empty()) return std::nullopt;
  return Linker(program, options, diags).run();
}

}  // namespace hanim::pha
