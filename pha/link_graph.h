// What the PHA linker knows between its passes (pha/linker.h): every procedure as written, every
// body the flattening expands — a procedure as written, or one evaluated for its arguments and
// receiver (language 2, pha/evaluation.h) — and what each call of a body names.
#pragma once

#include "pha/loader.h"
#include "pha/name_resolution.h"
#include "pha/timeline.h"

#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace hanim::pha {

/// What a call of a body plays: a clip (callee), or a body (index into LinkGraph::bodies).
struct Target {
  Callee callee;
  uint32_t body = kNone;
  const Call* origin = nullptr;  ///< for a call of an evaluated body: the call as written
};

/// One body the flattening can expand.
struct Body {
  const std::vector<Step>* steps = nullptr;  ///< calls and parallels only once evaluated
  uint32_t proc = kNone;                     ///< the procedure (implementation) it is a body of
  uint32_t receiver = kNone;                 ///< R10.13 receiver module; kNone for a body as written
  uint32_t args = kNone;                     ///< index into LinkGraph::arguments; kNone = none
  uint32_t parent = kNone;                   ///< the body that first called it (for chains)
  const Call* via = nullptr;                 ///< the call (as written) that first called it
  double ticks = 0;                          ///< S of R6.2/R10.9 (evaluated bodies)
};

struct LinkGraph {
  explicit LinkGraph(const Program& p);

  const Program& program;
  std::vector<uint32_t> base;                         ///< first procedure id of each module
  std::vector<std::pair<uint32_t, uint32_t>> procOf;  ///< procedure id -> (module, procedure)
  /// Names resolved when the modules are read (R10.11: every name without `{}`).
  std::unordered_map<const Call*, Callee> resolved;
  std::unordered_set<const Call*> superCalls;  ///< `super.v` calls (R10.13)
  /// Per procedure: its expansion depends on values or on the receiver (language 2), so it is
  /// evaluated per call; otherwise its body as written is expanded.
  std::vector<uint8_t> dynamic;
  /// Bodies: [0, procOf.size()) each procedure as written (same index as its id); then the bodies
  /// evaluated for an argument set and receiver.
  std::vector<Body> bodies;
  std::deque<std::vector<Step>> storage;  ///< the evaluated bodies' steps
  std::vector<Target> targets;            ///< what the calls of evaluated bodies play (Call::target)
  std::vector<Arguments> arguments;

  uint32_t procId(const Callee& c) const { return base[c.a] + c.b; }
  const Procedure& proc(uint32_t id) const { return program.modules[procOf[id].first].procedures[procOf[id].second]; }
  uint32_t moduleOf(uint32_t id) const { return procOf[id].first; }
  std::string qualifiedName(uint32_t id) const {
    return qualifiedProcedureName(program, procOf[id].first, procOf[id].second);
  }
  /// The name with its arguments, for chains: "Walks.walk(steps=6)".
  std::string shownName(uint32_t body) const;
  /// What `c`, a call of a body, plays.
  Target target(const Call& c) const {
    if (c.target != Call::kNoTarget) return targets[c.target];
    return resolvedTarget(c);
  }
  Target resolvedTarget(const Call& c) const;
  /// Where `c` is written (an evaluated call's origin's place).
  const Location& whereOf(const Call& c) const {
    return c.target != Call::kNoTarget ? targets[c.target].origin->where : c.where;
  }
  /// The calls of a body in document order (parallels flattened).
  std::vector<const Call*> callsOf(uint32_t body) const;
};

}  // namespace hanim::pha
