// The edits the studio's widgets make, in PHA terms, each one undo step of the document: calls
// from the library (with the `load` or `include` they need, R4.4/R4.5), durations snapped to
// quarter ticks (R4.8), repeat counts, transitions (R4.10: a length, or automatic), parallels and
// their branches (§9), and language-2 blocks (R10.1, R10.7, R10.8).
#pragma once

#include "pha/edit/library.h"
#include "pha/edit/program_document.h"

#include <optional>
#include <string>

namespace hanim::pha::edit {

/// Adds `<load src=FILE/>` (clips) or `<include src=MODULE/>` (procedures) when the document has
/// none for it: a load after the last load, an include after the last include (or the last load),
/// else first in `pha`. Returns whether one was added.
bool ensureLoad(ProgramDocument& doc, const std::string& file);
bool ensureInclude(ProgramDocument& doc, const std::string& module);

/// A call of `clip` as child `index` of `parent` (a procedure, sequence or block), with its load,
/// lasting the clip's length in the program's ticks (`tickLength` seconds each), snapped.
ElementPath addClipCall(ProgramDocument& doc, const ElementPath& parent, uint32_t index, const LibraryClip& clip,
                        double tickLength);
/// A call of `procedure`, qualified by its module unless it is `ownModule`, with its include,
/// lasting `ticks`.
ElementPath addProcedureCall(ProgramDocument& doc, const ElementPath& parent, uint32_t index,
                             const LibraryProcedure& procedure, const std::string& ownModule, double ticks);

/// `duration`, snapped (snapTicks).
void setDuration(ProgramDocument& doc, const ElementPath& call, double ticks);
/// `repeat` (1 removes the attribute).
void setRepeat(ProgramDocument& doc, const ElementPath& call, uint64_t count);
/// `transition` in ticks (snapped to quarter ticks, 0 allowed), or nullopt for automatic (the
/// attribute removed).
void setTransition(ProgramDocument& doc, const ElementPath& call, std::optional<double> ticks);
/// The branch's `joints` (a preset's or any names); "" removes it (the whole body).
void setJoints(ProgramDocument& doc, const ElementPath& branch, const std::string& joints);

/// Wraps `count` steps of `parent` from `first` in `<parallel>`: each becomes a branch.
ElementPath makeParallel(ProgramDocument& doc, const ElementPath& parent, uint32_t first, uint32_t count);
/// Gives the parallel a `duration` equal to its longest branch, so every branch is rescaled to it
/// (R9). Returns that duration.
double equaliseBranches(ProgramDocument& doc, const ElementPath& parallel);

/// Wraps steps in a language-2 block: `repeat` (count 2), `if` (test "{true}") or `sequence`.
ElementPath wrapInBlock(ProgramDocument& doc, const ElementPath& parent, uint32_t first, uint32_t count,
                        const std::string& kind);
/// A `<param name default/>` after the procedure's last param (R10.1: params come first);
/// `defaultValue` nullopt = required.
ElementPath addParam(ProgramDocument& doc, const ElementPath& procedure, const std::string& name,
                     const std::optional<std::string>& defaultValue);

}  // namespace hanim::pha::edit
