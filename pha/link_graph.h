// What the PHA linker knows between its passes (pha/linker.h): every procedure as written, every
// body the flattening expands — a procedure as written, or one evaluated for its arguments and
// receiver (language 2, pha/evaluation.h) — and what each call of a body names.
#pragma once

#include "pha/loader.h"
#include "pha/name_resolution.h"
#include "pha/timeline.h"

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace hanim::pha {

/// One call of a linked body: what the flattening reads of it.
struct LinkedCall {
  double duration = 0;           ///< ticks of one repetition, in the body's own ticks (R6.2)
  double transition = -1;        ///< ticks; < 0 = automatic (R4.10)
  uint64_t repeat = 1;           ///< >= 1
  const Call* origin = nullptr;  ///< the call as written (its place; one call site per element)
  Callee callee;                 ///< what the name resolved to (a clip, or the procedure)
  uint32_t body = kNone;         ///< for a procedure: the body it expands (LinkGraph::bodies)
  int8_t weightFunction = -1;    ///< as Call::weightFunction
};

struct LinkedParallel;

/// The steps of a procedure as the flattening expands them: its calls and parallels, in order.
struct LinkedBody {
  std::vector<LinkedCall> calls;
  std::vector<LinkedParallel> parallels;
  /// The steps in document order: an index into calls, or kParallelStep | an index into parallels.
  std::vector<uint32_t> order;
  double ticks = 0;  ///< S of R6.2 (R10.9: of the body as evaluated), summed in document order
  static constexpr uint32_t kParallelStep = 0x80000000u;
};

/// A branch of a linked parallel (R9).
struct LinkedBranch {
  std::vector<std::string> joints;
  double weight = -1;              ///< < 0 = not given
  std::optional<double> duration;  ///< a sequence's own duration (language 2)
  uint32_t steps = kNone;          ///< its steps (LinkGraph::linked)
};

struct LinkedParallel {
  const ParallelStep* origin = nullptr;  ///< the element as written (its place)
  std::optional<double> duration;
  std::vector<LinkedBranch> branches;
};

/// One body the flattening can expand.
struct Body {
  uint32_t steps = kNone;     ///< its linked steps (LinkGraph::linked); kNone for a procedure that
                              ///< is only evaluated (language 2)
  uint32_t proc = kNone;      ///< the procedure (implementation) it is a body of
  uint32_t receiver = kNone;  ///< R10.13 receiver module; kNone for a body as written
  uint32_t args = kNone;      ///< index into LinkGraph::arguments; kNone = none
  uint32_t parent = kNone;    ///< the body that first called it (for chains)
  const Call* via = nullptr;  ///< the call (as written) that first called it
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
  std::deque<LinkedBody> linked;  ///< the steps of bodies and of parallel branches
  std::vector<Arguments> arguments;

  /// Links the steps of a procedure as written (calls and parallels only) into `linked`.
  uint32_t linkAsWritten(const std::vector<Step>& steps);
  /// Appends a new, empty LinkedBody and returns its index.
  uint32_t newLinked();
  /// Closes a linked body: its ticks summed in document order.
  void finishLinked(uint32_t index);
  const LinkedBody& stepsOf(uint32_t body) const { return linked[bodies[body].steps]; }

  uint32_t procId(const Callee& c) const { return base[c.a] + c.b; }
  const Procedure& proc(uint32_t id) const { return program.modules[procOf[id].first].procedures[procOf[id].second]; }
  uint32_t moduleOf(uint32_t id) const { return procOf[id].first; }
  std::string qualifiedName(uint32_t id) const {
    return qualifiedProcedureName(program, procOf[id].first, procOf[id].second);
  }
  /// The name with its arguments, for chains: "Walks.walk(steps=6)".
  std::string shownName(uint32_t body) const;
  /// Every call of a body in document order (parallels flattened).
  std::vector<const LinkedCall*> callsOf(uint32_t body) const;
};

}  // namespace hanim::pha
