// Diagnostics as JSON, the same objects in every tool's report (architecture.md §5):
// {"severity", "rule", "file", "line", "column", "node"?, "message", "suggestion"?}.
#pragma once

#include "core/diagnostics.h"

#include <nlohmann/json.hpp>

namespace hanim {

/// One diagnostic; `withFile` = false leaves "file" out (reports grouped per file).
nlohmann::ordered_json diagnosticJson(const Diagnostic& d, bool withFile = true);
/// {"errors", "warnings", "notes"}: the counts of `d`.
nlohmann::ordered_json diagnosticsSummaryJson(const Diagnostics& d);
/// {"diagnostics": [...], "summary": {...}}: every diagnostic of `d` with its file.
nlohmann::ordered_json diagnosticsJson(const Diagnostics& d);

}  // namespace hanim
