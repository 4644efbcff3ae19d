// The rule catalogue of the suite: every diagnostic id any tool prints ([id] at the end of a
// diagnostic line, "rule" in JSON) is one row here — its severity, where the rule comes from (a
// clause of H-Anim 2.0 / X3D, a rule of pha-spec.md, or a project decision), a one-line meaning
// and the docs page that explains it. A check that two tools make (skin weights, names, a missing
// humanoid) is one function with one id. docs/rules.md lists the table; a test keeps the two in
// step, and the test suite runs with HANIM_STRICT_RULES=1, which makes any diagnostic with an id
// outside the table abort the program.
#pragma once

#include "core/diagnostics.h"

#include <string_view>
#include <vector>

namespace hanim {

struct Rule {
  const char* id;  ///< stable id, e.g. "name.alias"; printed as [id]
  /// The severity the rule is reported with. Where a tool reports it differently (the converter
  /// repairs what the validator rejects, or turns a reader warning into an error because it
  /// writes nothing), the summary says so.
  Severity severity;
  const char* tools;    ///< the tools that report it: "x3d2ogre", "hanim-validate", "pha", "pha-view", "all"
  const char* source;   ///< where the rule comes from ("R3.4", "H-Anim 2.0 §4.9 / Schematron", "project")
  const char* summary;  ///< what is found, one line
  const char* doc;      ///< the page of docs/ that explains it, with an anchor ("x3d2ogre.md#names")
};

/// Every rule, grouped by subject.
const std::vector<Rule>& rules();

/// The rule with this id, or nullptr.
const Rule* findRule(std::string_view id);

/// The rule with this id; throws std::logic_error for an unknown id (a programming error: every
/// diagnostic must be catalogued).
const Rule& rule(std::string_view id);

}  // namespace hanim
