// Evaluation of language-2 procedures (pha-spec.md §10): a procedure whose expansion depends on
// values (params, let, if, repeat, `{EXPR}`) or on its receiver (virtual calls, R10.13) is
// evaluated once per argument set and receiver into a body of plain calls and parallels, which
// the linker flattens as it flattens a version-1 procedure.
#pragma once

#include "core/diagnostics.h"
#include "pha/link_graph.h"
#include "pha/linker.h"

#include <cstdint>
#include <optional>

namespace hanim::pha {

/// Evaluates procedure `entry` (a procedure id of `graph`) for receiver module `receiver` with the
/// entry arguments `given` (R10.2: `--arg`; params not given take their defaults), and everything
/// it calls that is evaluated too. New bodies are appended to graph.bodies. Errors (R10.x, D4.x
/// after substitution, R5.3 on the chain, limits) go to `diags` with the expansion chain as notes.
/// Returns the entry's body, or nullopt after an error. `entryArguments` receives the entry's.
std::optional<uint32_t> evaluateEntry(LinkGraph& graph, uint32_t entry, uint32_t receiver,
                                      const std::vector<std::pair<std::string, std::string>>& given,
                                      const LinkLimits& limits, Diagnostics& diags, Arguments& entryArguments);

/// The arguments of a call as passed by `--arg NAME=VALUE` (R10.3: a D4.8 number is a number).
Value argumentValue(const std::string& text);

}  // namespace hanim::pha
