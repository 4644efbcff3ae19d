// A parsed PHA module (pha-spec.md §4): authoring data, exactly as written, with the place of
// every element. Nothing here is resolved or rescaled; pha/linker.h turns modules into a Timeline.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace hanim::pha {

/// Where an element starts in its file.
struct Location {
  std::shared_ptr<const std::string> file;  ///< the file as opened (shared by all elements of a module)
  int line = 0;                             ///< 1-based; 0 = unknown
  int column = 0;                           ///< 1-based; 0 = unknown
  const std::string& fileName() const;      ///< *file, or "" when unset
};

/// `<load src="a.b.File"/>` (R4.4).
struct Load {
  Location where;
  std::string src;  ///< dotted name as written (D4.5 checked by the parser)
};

/// `<include src="a.b.Module"/>` (R4.5).
struct Include {
  Location where;
  std::string src;  ///< dotted name as written (D4.5 checked by the parser)
};

/// `<call name=... duration=... [transition=...] [repeat=...] [weight=...] [joints=...]/>` (R4.8).
struct Call {
  Location where;
  std::string name;                  ///< callee, unqualified or qualified (R4.11), non-empty
  double duration = 0.0;             ///< ticks of ONE repetition in the caller's ticks, finite, > 0 (D4.4, R6.2)
  std::optional<double> transition;  ///< ticks, finite, >= 0; nullopt = automatic (R4.10)
  uint64_t repeat = 1;               ///< >= 1; values beyond 2^64-1 saturate (the linker's limit stops them)
  /// `weight` written as a number: the R9 overlap weight of the branch, finite, >= 0; only meaningful
  /// when the call is a branch of a parallel. nullopt when absent or written as a function name.
  std::optional<double> weight;
  /// `weight` written as a weight-function name (linear|cosine|circular|cubic, R7.6 per-call
  /// extension): the shape of the transitions this call decides. nullopt = the program's default.
  /// -1 = absent; 0 linear, 1 cosine, 2 circular, 3 cubic (the order of pha/weight_function.h).
  int8_t weightFunction = -1;
  std::vector<std::string> joints;  ///< R9 joints a branch drives; only allowed on a call that is
                                    ///< itself a branch (a direct child of `parallel`)
};

struct Step;

/// A `sequence` branch of a parallel (R9), or a single `call` branch wrapped as a one-step sequence.
struct Sequence {
  Location where;
  std::vector<std::string> joints;  ///< joints driven (with everything below them); empty = all
  std::optional<double> weight;     ///< finite, >= 0; nullopt = later branch wins
  std::vector<Step> steps;          ///< one or more
};

/// `<parallel [duration=D]>` (R9, Extension): branches that play at the same time.
struct ParallelStep {
  Location where;
  std::optional<double> duration;  ///< ticks, finite, > 0; nullopt = as long as the longest branch
  std::vector<Sequence> branches;  ///< one or more
};

/// One item of a procedure body or of a sequence: a call or a parallel.
struct Step {
  std::variant<Call, ParallelStep> item;
};

/// `<procedure name="...">` (R4.6).
struct Procedure {
  Location where;
  std::string name;         ///< unique in its module (R4.6), matches [A-Za-z_][A-Za-z0-9_-]*
  std::vector<Step> steps;  ///< one or more (D4.7)
};

/// One `.pha` file.
struct Module {
  std::string path;         ///< the file as opened (as in diagnostics)
  std::string dottedName;   ///< its path from ROOT with dots, no extension (D4.9)
  Location where;           ///< the `pha` root element
  double tickLength = 0.0;  ///< seconds per tick, finite, > 0 (R4.2, D4.4)
  std::vector<Load> loads;
  std::vector<Include> includes;
  std::vector<Procedure> procedures;  ///< document order

  /// The procedure named `name`, or nullptr.
  const Procedure* find(const std::string& name) const;
};

}  // namespace hanim::pha
