// A parsed PHA module (pha-spec.md §4): authoring data, exactly as written, with the place of
// every element. Nothing here is resolved or rescaled; pha/linker.h turns modules into a Timeline.
#pragma once

#include "pha/expression.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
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

/// An attribute value written with `{EXPR}` pieces (R10.4), evaluated when its procedure is
/// expanded. `{{` and `}}` are literal braces and are already unescaped in the literal pieces.
struct Template {
  std::string attribute;  ///< the attribute's name ("duration", "test", ...), for messages
  std::string text;       ///< the value as written
  Location where;         ///< where the value starts: line and column of its first character
  struct Piece {
    std::string literal;  ///< text (when expr is empty)
    std::optional<Expression> expr;
    uint32_t offset = 0;  ///< where the piece's text starts in `text` (after the '{' for an expression)
  };
  std::vector<Piece> pieces;
  /// Exactly one `{EXPR}` and nothing else: the value keeps the expression's type (R10.4).
  bool single() const { return pieces.size() == 1 && pieces[0].expr.has_value(); }
};

/// `<arg name="steps" value="6"/>` inside a call (R10.2).
struct Arg {
  Location where;
  std::string name;
  Template value;  ///< literal or with `{EXPR}`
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
  std::vector<Arg> args;            ///< R10.2, document order
  /// Attributes written with `{EXPR}` (R10.4; name, duration, transition, repeat, weight, joints),
  /// evaluated at expansion; the typed fields above keep their defaults for them.
  std::vector<Template> templates;
  const Template* templateOf(std::string_view attribute) const;
};

struct Step;

/// A `sequence` branch of a parallel (R9), or a single `call` branch wrapped as a one-step sequence.
struct Sequence {
  Location where;
  std::vector<std::string> joints;  ///< joints driven (with everything below them); empty = all
  std::optional<double> weight;     ///< finite, >= 0; nullopt = later branch wins
  /// `duration` of a `sequence` (language 2, R10.4): the branch is rescaled to last that many
  /// ticks (R6.2), as a called procedure is; nullopt = its own ticks.
  std::optional<double> duration;
  std::vector<Step> steps;          ///< one or more
  std::vector<Template> templates;  ///< joints and duration written with `{EXPR}` (R10.4)
  const Template* templateOf(std::string_view attribute) const;
};

/// `<parallel [duration=D]>` (R9, Extension): branches that play at the same time.
struct ParallelStep {
  Location where;
  std::optional<double> duration;     ///< ticks, finite, > 0; nullopt = as long as the longest branch
  std::vector<Sequence> branches;     ///< one or more
  std::optional<Template> durationT;  ///< `duration` written with `{EXPR}` (R10.4)
};

/// `<let name="n" value="{steps * 2}"/>` (R10.6): binds `name` to the end of its block.
struct Let {
  Location where;
  std::string name;
  Template value;
};

/// `<if test="{...}">...</if>` with an optional `<else>...</else>` right after it (R10.7).
struct IfStep {
  Location where;
  Template test;
  std::vector<Step> then;
  bool hasElse = false;
  Location elseWhere;
  std::vector<Step> otherwise;
};

/// `<repeat count="{n}" var="i">...</repeat>` (R10.8).
struct RepeatStep {
  Location where;
  Template count;
  std::string var;  ///< "" = none
  std::vector<Step> body;
};

/// One item of a procedure body or of a sequence. A linked (evaluated) body holds only calls and
/// parallels; let, if and repeat exist only in modules as written (language 2, R10.6-R10.8).
struct Step {
  std::variant<Call, ParallelStep, Let, IfStep, RepeatStep> item;
};

/// `<param name="steps" default="4"/>` (R10.1).
struct Param {
  Location where;
  std::string name;
  std::optional<Value> defaultValue;  ///< R10.3 literal; nullopt = required
};

/// `<procedure name="...">` (R4.6).
struct Procedure {
  Location where;
  std::string name;           ///< unique in its module (R4.6), matches [A-Za-z_][A-Za-z0-9_-]*
  std::vector<Param> params;  ///< R10.1, document order
  bool isVirtual = false;     ///< `virtual="true"` (R10.12)
  bool isOverride = false;    ///< `override="true"` (R10.12)
  std::vector<Step> steps;    ///< one or more (D4.7)
  /// Whether it uses anything of language 2 (params, let, if, repeat, `{EXPR}`, args, super.):
  /// its expansion depends on values and is evaluated per call (pha/evaluation.h).
  bool language2 = false;
  const Param* findParam(std::string_view name) const;
};

/// One `.pha` file.
struct Module {
  std::string path;         ///< the file as opened (as in diagnostics)
  std::string dottedName;   ///< its path from ROOT with dots, no extension (D4.9)
  Location where;           ///< the `pha` root element
  double tickLength = 0.0;  ///< seconds per tick, finite, > 0 (R4.2, D4.4)
  std::string extends;      ///< R10.12: the base module's dotted name; "" = none
  Location extendsWhere;    ///< the `pha` element, for errors at `extends`
  std::vector<Load> loads;
  std::vector<Include> includes;
  std::vector<Procedure> procedures;  ///< document order

  /// The procedure named `name`, or nullptr.
  const Procedure* find(const std::string& name) const;
};

}  // namespace hanim::pha
