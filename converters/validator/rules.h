// The rule catalogue of hanim-validate: every check has a stable id, one severity, the source it
// comes from (a clause of H-Anim 2.0 / X3D, an original model requirement R3.x of pha-spec.md, or
// a project decision) and a one-line summary. docs/hanim-validate.md lists the same table with an
// example message per rule; a test keeps the two in step.
#pragma once

#include "core/diagnostics.h"

#include <string_view>
#include <vector>

namespace hanim::validate {

struct Rule {
  const char* id;       ///< stable id, e.g. "name.alias"; printed as [id]
  Severity severity;    ///< fixed per rule (--werror turns warnings into a failing exit status)
  const char* source;   ///< where the rule comes from ("R3.4", "H-Anim 2.0 §4.9 / Schematron", "project")
  const char* summary;  ///< what is checked, one line
};

/// Every rule, in the order of docs/hanim-validate.md.
const std::vector<Rule>& rules();

/// The rule with this id; throws std::logic_error for an unknown id (a programming error: every
/// diagnostic the validator emits must be catalogued).
const Rule& rule(std::string_view id);

}  // namespace hanim::validate
