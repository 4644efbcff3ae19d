#include "pha/linker.h"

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

template <class F>
void forEachCall(const std::vector<Step>& steps, F&& f) {
  for (const Step& s : steps) {
    if (const Call* c = std::get_if<Call>(&s.item)) {
      f(*c);
    } else {
      for (const Sequence& b : std::get<ParallelStep>(s.item).branches) forEachCall(b.steps, f);
    }
  }
}

/// R6.2: S = sum(duration * repeat) of a body, in its own ticks; a parallel counts as its
/// `duration`, or its longest branch when it has none (R9).
double bodyTicks(const std::vector<Step>& steps) {
  double s = 0;
  for (const Step& st : steps) {
    if (const Call* c = std::get_if<Call>(&st.item)) {
      s += c->duration * double(c->repeat);
    } else {
      const ParallelStep& p = std::get<ParallelStep>(st.item);
      if (p.duration) {
        s += *p.duration;
      } else {
        double longest = 0;
        for (const Sequence& b : p.branches) longest = std::max(longest, bodyTicks(b.steps));
        s += longest;
      }
    }
  }
  return s;
}

class Linker {
 public:
  Linker(const Program& p, const LinkOptions& o, Diagnostics& d) : p_(p), o_(o), d_(d) {
    for (uint32_t m = 0; m < p_.modules.size(); ++m) {
      base_.push_back(uint32_t(procOf_.size()));
      for (uint32_t i = 0; i < p_.modules[m].procedures.size(); ++i) procOf_.emplace_back(m, i);
    }
    state_.assign(procOf_.size(), 0);
    poisoned_.assign(procOf_.size(), 0);
    count_.assign(procOf_.size(), 0);
    depth_.assign(procOf_.size(), 0);
  }

  std::optional<Timeline> run() {
    // D4.11: every name of every procedure of every module read.
    for (uint32_t m = 0; m < p_.modules.size(); ++m)
      for (const Procedure& proc : p_.modules[m].procedures)
        forEachCall(proc.steps, [&](const Call& c) { resolved_[&c] = resolveCall(p_, m, c, d_); });

    const Module& entryModule = p_.modules[p_.entry];
    const Procedure* entry = entryModule.find(o_.procedure);
    uint32_t entryId = kMissing;
    if (entry) {
      entryId = base_[p_.entry] + uint32_t(entry - entryModule.procedures.data());
    } else if (o_.requireEntry) {
      std::vector<std::string> names;
      for (const Procedure& pr : entryModule.procedures) names.push_back(pr.name);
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
    for (uint32_t id = 0; id < procOf_.size(); ++id) walk(id);

    // The limits are judged whatever else is wrong, so one run reports them with the rest.
    if (entryId == kMissing || poisoned_[entryId]) return std::nullopt;
    const bool within = withinLimits(entryId);
    if (!within || d_.hasErrors()) return std::nullopt;
    return build(entryId);
  }

 private:
  void error(const Location& at, const std::string& message, const std::string& rule) {
    d_.error(at.fileName(), at.line, at.column, message, rule);
  }
  void note(const Location& at, const std::string& message, const std::string& rule = {}) {
    d_.note(at.fileName(), at.line, at.column, message, rule);
  }

  // ---- recursion, counts and depths (R5.3, limits) ----

  Callee calleeOf(const Call& c) const {
    auto it = resolved_.find(&c);
    return it == resolved_.end() ? Callee{} : it->second;
  }
  uint32_t procId(const Callee& c) const { return base_[c.a] + c.b; }
  const Procedure& proc(uint32_t id) const { return p_.modules[procOf_[id].first].procedures[procOf_[id].second]; }
  std::string qualifiedName(uint32_t id) const {
    return qualifiedProcedureName(p_, procOf_[id].first, procOf_[id].second);
  }

  struct Frame {
    uint32_t proc;
    const Call* via;  // the call that entered it (nullptr for a walk's start)
    std::vector<std::pair<const Call*, uint32_t>> edges;
    size_t next = 0;
  };

  Frame frame(uint32_t id, const Call* via) const {
    Frame f{id, via, {}, 0};
    forEachCall(proc(id).steps, [&](const Call& c) {
      const Callee ce = calleeOf(c);
      if (ce.kind == Callee::Procedure) f.edges.emplace_back(&c, procId(ce));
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
    for (const Frame& f : stack) chain += qualifiedName(f.proc) + " -> ";
    chain += qualifiedName(q);
    error(call.where, "recursion: " + chain + "; a procedure cannot be called from inside its own expansion", "R5.3");
    for (size_t i = 1; i < stack.size(); ++i)
      note(stack[i].via->where, qualifiedName(stack[i - 1].proc) + " calls " + qualifiedName(stack[i].proc) + " here",
           "R5.3");
    note(call.where,
         qualifiedName(stack.back().proc) + " calls " + qualifiedName(q) + " here, which is already being expanded",
         "R5.3");
  }

  // Clip instances of one expansion of `steps` (saturating) and deepest procedure level below it.
  void measure(const std::vector<Step>& steps, uint64_t& count, uint32_t& depth, bool& bad) const {
    for (const Step& st : steps) {
      if (const Call* c = std::get_if<Call>(&st.item)) {
        const Callee ce = calleeOf(*c);
        if (ce.kind == Callee::Clip) {
          count = saturatingAdd(count, c->repeat);
        } else if (ce.kind == Callee::Procedure) {
          const uint32_t q = procId(ce);
          if (state_[q] != 2 || poisoned_[q]) bad = true;
          count = saturatingAdd(count, saturatingMul(c->repeat, count_[q]));
          depth = std::max(depth, depth_[q]);
        } else {
          bad = true;
        }
      } else {
        for (const Sequence& b : std::get<ParallelStep>(st.item).branches) measure(b.steps, count, depth, bad);
      }
    }
  }

  void finish(uint32_t id) {
    uint64_t count = 0;
    uint32_t depth = 0;
    bool bad = false;
    measure(proc(id).steps, count, depth, bad);
    count_[id] = count;
    depth_[id] = depth == UINT32_MAX ? depth : depth + 1;
    poisoned_[id] = bad;
    state_[id] = 2;
  }

  // Calls of a body in document order (parallels flattened), for the limit searches.
  std::vector<const Call*> callsOf(uint32_t id) const {
    std::vector<const Call*> r;
    forEachCall(proc(id).steps, [&](const Call& c) { r.push_back(&c); });
    return r;
  }

  bool withinLimits(uint32_t entry) {
    const LinkLimits& lim = o_.limits;
    if (depth_[entry] > lim.maxDepth) {
      // Follow the deepest chain down to the call that enters level maxDepth + 1.
      uint32_t id = entry, level = 1;
      std::string chain = qualifiedName(entry);
      for (;;) {
        const Call* deepest = nullptr;
        uint32_t next = 0;
        for (const Call* c : callsOf(id)) {
          const Callee ce = calleeOf(*c);
          if (ce.kind == Callee::Procedure && depth_[procId(ce)] + 1 == depth_[id]) {
            deepest = c, next = procId(ce);
            break;
          }
        }
        if (!deepest) break;  // cannot happen: depth_ came from these calls
        chain += " -> " + qualifiedName(next);
        if (level + 1 > lim.maxDepth) {
          error(deepest->where,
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
        const Call* crossing = nullptr;
        uint32_t into = kMissing;
        for (const Call* c : callsOf(id)) {
          const Callee ce = calleeOf(*c);
          const uint64_t one = ce.kind == Callee::Clip ? 1 : count_[procId(ce)];
          const uint64_t all = saturatingMul(c->repeat, one);
          if (saturatingAdd(running, all) > budget) {
            crossing = c;
            if (ce.kind == Callee::Procedure && one > budget - running) into = procId(ce);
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
        const Callee ce = calleeOf(*crossing);
        const uint64_t one = ce.kind == Callee::Clip ? 1 : count_[procId(ce)];
        const uint64_t total = saturatingMul(crossing->repeat, one);
        error(crossing->where,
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
      stack.push_back(Frame::ofBody(&l_.proc(id).steps, scale, path, lane));
      while (!stack.empty()) {
        // `f` is a copy's worth of state only until the next push_back; every branch below
        // finishes with f before pushing.
        Frame& f = stack.back();
        switch (f.kind) {
          case Frame::Body: {
            if (f.next == f.body->size()) {
              stack.pop_back();
              break;
            }
            const Step& st = (*f.body)[f.next++];
            const double scale = f.scale;
            const uint32_t path = f.path, lane = f.lane;
            if (const Call* c = std::get_if<Call>(&st.item)) {
              const Callee ce = l_.calleeOf(*c);
              if (ce.kind == Callee::Clip)
                clipCall(*c, ce, scale, path, lane);
              else
                stack.push_back(procedureCall(*c, ce, scale, path, lane));
            } else {
              stack.push_back(parallelBegin(std::get<ParallelStep>(st.item), scale, path, lane));
            }
            break;
          }
          case Frame::Repeat: {
            if (f.r < f.call->repeat) {
              // Each repetition starts exactly at t0 + r * D (no drift from summing the inner clips).
              t_ = f.t0 + double(f.r) * f.oneTicks;
              ++f.r;
              const Frame inner = Frame::ofBody(&l_.proc(f.q).steps, f.inner, f.node, f.lane);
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
            const ParallelStep& par = *f.par;
            if (f.branch > 0) {  // the branch f.branch - 1 is finished
              const uint32_t bl = f.lanes.back();
              f.ends.insert(f.ends.end(), pending_[bl].begin(), pending_[bl].end());
            }
            if (f.branch < par.branches.size()) {
              const uint32_t bi = f.branch++;
              const Sequence& b = par.branches[bi];
              const uint32_t bl = newLane(f.lane, f.index, bi);
              tl_.lanes[bl].joints = b.joints;
              tl_.lanes[bl].weight = b.weight ? *b.weight : -1.0;
              // The clip before the parallel leads into the first branch (see ClipInstance::next).
              if (bi == 0) pending_[bl] = f.before;
              f.lanes.push_back(bl);
              // R9: with `duration`, every branch is rescaled to it; without, branches keep their ticks.
              const double bscale = par.duration ? f.scale * *par.duration / bodyTicks(b.steps) : f.scale;
              t_ = f.t0;
              const Frame inner = Frame::ofBody(&b.steps, bscale, f.path, bl);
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
      if (fresh) tl_.procedures.push_back(l_.qualifiedName(id));
      return it->second;
    }
    const Call* bad = nullptr;  // first call whose instance got a non-finite or zero length

   private:
    /// One level of the expansion stack.
    struct Frame {
      enum Kind : uint8_t { Body, Repeat, Parallel } kind = Body;
      double scale = 1;  ///< entry ticks per own tick of the body being expanded (R6.2)
      uint32_t path = 0, lane = 0;
      // Body: the steps and the next one to expand.
      const std::vector<Step>* body = nullptr;
      size_t next = 0;
      // Repeat: a procedure call, expanded once per repetition from t0.
      const Call* call = nullptr;
      uint32_t q = 0, site = 0, node = 0;
      double inner = 1, oneTicks = 0, t0 = 0;
      uint64_t r = 0;
      // Parallel: the branches, expanded one after another from t0.
      const ParallelStep* par = nullptr;
      uint32_t index = 0;
      size_t branch = 0;
      double length = 0;
      std::vector<uint32_t> before, ends, lanes;

      static Frame ofBody(const std::vector<Step>* steps, double scale, uint32_t path, uint32_t lane) {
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

    Transition transition(const Call& c, double scale, uint32_t siteId) const {
      Transition tr;
      tr.call = siteId;
      tr.weightFunction = c.weightFunction;
      if (!c.transition) {
        tr.origin = TransitionOrigin::Auto;  // R4.10
      } else if (*c.transition == 0) {
        tr.origin = TransitionOrigin::None;
        tr.known = true;
      } else {
        tr.origin = TransitionOrigin::Given;
        tr.known = true;
        tr.ticks = tr.givenTicks = *c.transition * scale;  // R6.2: transitions are rescaled too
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
    void clipCall(const Call& c, const Callee& ce, double scale, uint32_t path, uint32_t lane) {
      const double oneTicks = c.duration * scale;  // one repetition, in entry ticks (R6.2)
      const uint32_t ref = clipRef(ce);
      const uint32_t siteId = site(c.where, &c, tl_.clips[ref].name);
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
    Frame procedureCall(const Call& c, const Callee& ce, double scale, uint32_t path, uint32_t lane) {
      Frame f;
      f.kind = Frame::Repeat;
      f.call = &c;
      f.q = l_.procId(ce);
      f.scale = scale;
      f.lane = lane;
      f.oneTicks = c.duration * scale;
      f.inner = scale * c.duration / bodyTicks(l_.proc(f.q).steps);
      f.site = site(c.where, &c, l_.qualifiedName(f.q));
      tl_.paths.push_back(PathNode{path, procName(f.q), f.site});
      f.node = uint32_t(tl_.paths.size() - 1);
      f.path = path;
      f.t0 = t_;
      return f;
    }

    /// Starts a parallel (R9): its record, and the frame that expands its branches from t_.
    Frame parallelBegin(const ParallelStep& par, double scale, uint32_t path, uint32_t lane) {
      Frame f;
      f.kind = Frame::Parallel;
      f.par = &par;
      f.scale = scale;
      f.path = path;
      f.lane = lane;
      f.site = site(par.where, &par, "parallel");
      f.index = uint32_t(tl_.parallels.size());
      tl_.parallels.push_back(Parallel{});
      double longest = 0;
      for (const Sequence& b : par.branches) longest = std::max(longest, bodyTicks(b.steps));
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
    tl.ticks = bodyTicks(proc(entry).steps);
    tl.seconds = tl.ticks * tl.tickLength;
    tl.instances.reserve(size_t(count_[entry]));
    for (const LoadedClipFile& f : p_.clipFiles) tl.files.push_back(ClipFile{f.dottedName, f.source, f.path, f.data});
    tl.lanes.push_back(Lane{});
    Builder b(*this, tl);
    tl.paths.push_back(PathNode{kNone, b.procName(entry), kNone});
    b.expandProcedure(entry, 1.0, 0.0, 0, 0);
    if (b.bad) {
      char d[32];
      std::snprintf(d, sizeof d, "%.9g", b.bad->duration);
      error(b.bad->where,
            std::string("this call's clips get no usable length: duration=\"") + d +
                "\" times the rescaling factors above it (R6.2) and the tick length underflows to 0 or overflows",
            "D4.4");
      return std::nullopt;
    }
    for (ClipInstance& i : tl.instances) i.hasTransition = i.next != kNone;  // D6.2 for the last ones
    return tl;
  }

  const Program& p_;
  const LinkOptions& o_;
  Diagnostics& d_;
  std::vector<uint32_t> base_;
  std::vector<std::pair<uint32_t, uint32_t>> procOf_;
  std::unordered_map<const Call*, Callee> resolved_;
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
