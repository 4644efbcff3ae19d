// The procedures of an edited program laid out in ticks as the editor's timeline draws them: the
// steps of each procedure one after another (R6.1), a call lasting duration x repeat ticks
// (R4.8, R6.2), the branches of a parallel side by side in lanes named by their body part (§9),
// language-2 blocks (R10.6-R10.8) as frames around their steps. Read from the document as written:
// nothing is linked, so values written with `{EXPR}` have no known length (drawn one tick long).
#pragma once

#include "pha/edit/program_document.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hanim::pha::edit {

struct LayoutBlock {
  ElementPath path;     ///< the element in the document
  std::string kind;     ///< its element name: call, parallel, sequence, if, else, repeat, let, param
  std::string label;    ///< call: the callee as written; repeat: "repeat 3"; if: the test; ...
  double start = 0.0;   ///< ticks from the procedure's start
  double length = 0.0;  ///< ticks (0 for let and param)
  bool known = true;    ///< false when a length it depends on is written with `{EXPR}`
  int row = 0;          ///< 0 = the procedure's sequence; branches of a parallel below it
  int depth = 0;        ///< nesting: 0 for the procedure's own steps
  std::string lane;     ///< the body part of the branch it plays in ("" on row 0)
  // calls (as written; nullopt when absent or an expression)
  std::optional<double> duration, transition;
  uint64_t repeat = 1;
  int branches = 0;  ///< parallel: number of branches
};

struct ProcedureLayout {
  ElementPath path;  ///< the procedure element
  std::string name;
  std::vector<LayoutBlock> blocks;  ///< document order (a frame before the steps inside it)
  double length = 0.0;              ///< ticks of one run of the procedure as written
  int rows = 1;
  std::vector<std::string> laneNames;  ///< by row: "" for row 0, then the branches' body parts
};

/// Every `procedure` of the document, in document order.
std::vector<ProcedureLayout> layoutProcedures(const ProgramDocument& doc);

/// Ticks rounded to the nearest quarter tick, at least a quarter (what dragging an edge gives).
double snapTicks(double ticks);

/// A number of ticks as the editor writes it: the shortest decimal that reads back the same.
std::string formatTicks(double ticks);

}  // namespace hanim::pha::edit
