// Output: GCC-style text (architecture.md §4) and the JSON of architecture.md §5.
#include "converters/validator/validator.h"
#include "core/diagnostics_json.h"

#include <nlohmann/json.hpp>

namespace hanim::validate {

std::string formatText(const std::vector<FileReport>& reports) {
  std::string r;
  for (const FileReport& f : reports)
    for (const HumanoidReport& h : f.humanoids) r += h.diagnostics.format();
  return r;
}

namespace {
std::string plural(size_t n, const char* word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }
}  // namespace

std::string formatSummary(const std::vector<FileReport>& reports) {
  std::string r;
  for (const FileReport& f : reports)
    for (const HumanoidReport& h : f.humanoids) {
      r += h.file + ": ";
      if (f.unreadable)
        r += "unreadable";
      else if (!h.humanoid) {
        // a file that could not be parsed vs. one that parsed but holds no humanoid
        const std::string first = h.diagnostics.items.empty() ? std::string() : h.diagnostics.items.front().rule;
        const bool parsed =
            first != "xml" && first != "xml.entity" && first != "limit" && first != "x3d" && first != "input.kind";
        r += parsed ? "no humanoid" : "not read";
      } else {
        r += "humanoid '" + *h.humanoid + "'";
        if (h.version) r += " version '" + *h.version + "'";
        r += ", loa " + (h.declaredLoa ? std::to_string(*h.declaredLoa) : std::string("undeclared")) + " (complete " +
             std::to_string(h.completeLoa) + "), " + plural(h.joints, "joint");
      }
      r += ": " + plural(h.diagnostics.count(Severity::Error), "error") + ", " +
           plural(h.diagnostics.count(Severity::Warning), "warning") + ", " +
           plural(h.diagnostics.count(Severity::Note), "note") + "\n";
    }
  return r;
}

std::string formatJson(const std::vector<FileReport>& reports) {
  using nlohmann::ordered_json;
  ordered_json files = ordered_json::array();
  for (const FileReport& f : reports)
    for (const HumanoidReport& h : f.humanoids) {
      ordered_json e;
      e["file"] = h.file;
      e["humanoid"] = h.humanoid ? ordered_json(*h.humanoid) : ordered_json(nullptr);
      e["version"] = h.version ? ordered_json(*h.version) : ordered_json(nullptr);
      e["loa"] = {{"declared", h.declaredLoa ? ordered_json(*h.declaredLoa) : ordered_json(nullptr)},
                  {"complete", h.completeLoa >= 0 ? ordered_json(h.completeLoa) : ordered_json(nullptr)}};
      e["joints"] = h.joints;
      ordered_json diags = ordered_json::array();
      for (const Diagnostic& d : h.diagnostics.items) diags.push_back(diagnosticJson(d, false));
      e["diagnostics"] = std::move(diags);
      e["summary"] = diagnosticsSummaryJson(h.diagnostics);
      files.push_back(std::move(e));
    }
  ordered_json doc;
  doc["files"] = std::move(files);
  return doc.dump(2) + "\n";
}

}  // namespace hanim::validate
