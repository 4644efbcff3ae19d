#include "core/diagnostics_json.h"

namespace hanim {

nlohmann::ordered_json diagnosticJson(const Diagnostic& d, bool withFile) {
  nlohmann::ordered_json j;
  j["severity"] = severityName(d.severity);
  j["rule"] = d.rule;
  // every text valid UTF-8, whatever bytes of the input a message quotes (JSON holds UTF-8 only)
  if (withFile) j["file"] = validUtf8(d.file);
  j["line"] = d.line;
  j["column"] = d.column;
  if (!d.node.empty()) j["node"] = validUtf8(d.node);
  j["message"] = validUtf8(d.message);
  if (!d.suggestion.empty()) j["suggestion"] = validUtf8(d.suggestion);
  return j;
}

nlohmann::ordered_json diagnosticsSummaryJson(const Diagnostics& d) {
  return {{"errors", d.count(Severity::Error)},
          {"warnings", d.count(Severity::Warning)},
          {"notes", d.count(Severity::Note)}};
}

nlohmann::ordered_json diagnosticsJson(const Diagnostics& d) {
  nlohmann::ordered_json j;
  j["diagnostics"] = nlohmann::ordered_json::array();
  for (const Diagnostic& x : d.items) j["diagnostics"].push_back(diagnosticJson(x));
  j["summary"] = diagnosticsSummaryJson(d);
  return j;
}

}  // namespace hanim
