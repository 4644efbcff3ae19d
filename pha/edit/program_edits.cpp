#include "pha/edit/program_edits.h"

#include "pha/edit/program_layout.h"

#include <algorithm>
#include <cmath>

namespace hanim::pha::edit {

namespace {

std::string tag(const std::string& name, const std::vector<std::pair<std::string, std::string>>& attrs) {
  std::string t = "<" + name;
  for (const auto& [k, v] : attrs) t += " " + k + "=\"" + escapeAttribute(v, '"') + "\"";
  return t + "/>";
}

/// The index after the last child of `pha` named `name` (or of `fallback`), else 0.
uint32_t afterLast(const ProgramDocument& doc, const std::string& name, const std::string& fallback) {
  const OutlineElement* root = doc.element({});
  int last = -1, lastFallback = -1;
  for (uint32_t i = 0; i < root->children.size(); ++i) {
    const std::string& n = doc.outline().elements[root->children[i]].name;
    if (n == name) last = int(i);
    if (n == fallback) lastFallback = int(i);
  }
  return uint32_t((last >= 0 ? last : lastFallback) + 1);
}

bool hasTop(const ProgramDocument& doc, const std::string& name, const std::string& src) {
  const OutlineElement* root = doc.element({});
  for (uint32_t i = 0; i < root->children.size(); ++i)
    if (doc.outline().elements[root->children[i]].name == name && doc.attribute({i}, "src") == src) return true;
  return false;
}

/// `path` after an element was inserted at top-level index `at`: a later sibling's index moves.
ElementPath shifted(ElementPath path, uint32_t at) {
  if (!path.empty() && path[0] >= at) ++path[0];
  return path;
}

}  // namespace

bool ensureLoad(ProgramDocument& doc, const std::string& file) {
  if (hasTop(doc, "load", file)) return false;
  doc.insertElement({}, afterLast(doc, "load", ""), tag("load", {{"src", file}}), "load " + file);
  return true;
}

bool ensureInclude(ProgramDocument& doc, const std::string& module) {
  if (hasTop(doc, "include", module)) return false;
  doc.insertElement({}, afterLast(doc, "include", "load"), tag("include", {{"src", module}}), "include " + module);
  return true;
}

ElementPath addClipCall(ProgramDocument& doc, const ElementPath& parent, uint32_t index, const LibraryClip& clip,
                        double tickLength) {
  doc.beginGroup("add " + clip.name);
  ElementPath p = parent;
  try {
    const uint32_t at = afterLast(doc, "load", "");
    if (ensureLoad(doc, clip.file)) p = shifted(p, at);
    const double ticks = tickLength > 0 ? snapTicks(clip.seconds / tickLength) : 1.0;
    p = doc.insertElement(p, index, tag("call", {{"name", clip.qualified()}, {"duration", formatTicks(ticks)}}));
  } catch (...) {
    doc.endGroup();
    throw;
  }
  doc.endGroup();
  return p;
}

ElementPath addProcedureCall(ProgramDocument& doc, const ElementPath& parent, uint32_t index,
                             const LibraryProcedure& procedure, const std::string& ownModule, double ticks) {
  doc.beginGroup("add " + procedure.name);
  ElementPath p = parent;
  try {
    std::string name = procedure.name;
    if (procedure.module != ownModule) {
      const uint32_t at = afterLast(doc, "include", "load");
      if (ensureInclude(doc, procedure.module)) p = shifted(p, at);
      name = procedure.qualified();
    }
    p = doc.insertElement(p, index, tag("call", {{"name", name}, {"duration", formatTicks(snapTicks(ticks))}}));
  } catch (...) {
    doc.endGroup();
    throw;
  }
  doc.endGroup();
  return p;
}

void setDuration(ProgramDocument& doc, const ElementPath& call, double ticks) {
  doc.setAttribute(call, "duration", formatTicks(snapTicks(ticks)), "change duration");
}

void setRepeat(ProgramDocument& doc, const ElementPath& call, uint64_t count) {
  if (count <= 1)
    doc.removeAttribute(call, "repeat", "repeat once");
  else
    doc.setAttribute(call, "repeat", std::to_string(count), "repeat " + std::to_string(count));
}

void setTransition(ProgramDocument& doc, const ElementPath& call, std::optional<double> ticks) {
  if (!ticks)
    doc.removeAttribute(call, "transition", "automatic transition");
  else
    doc.setAttribute(call, "transition", formatTicks(std::max(0.0, std::round(*ticks * 4.0) / 4.0)),
                     "change transition");
}

void setJoints(ProgramDocument& doc, const ElementPath& branch, const std::string& joints) {
  if (joints.empty())
    doc.removeAttribute(branch, "joints", "whole body");
  else
    doc.setAttribute(branch, "joints", joints, "joints " + joints);
}

ElementPath makeParallel(ProgramDocument& doc, const ElementPath& parent, uint32_t first, uint32_t count) {
  return doc.wrapChildren(parent, first, count, "<parallel>", "make parallel");
}

double equaliseBranches(ProgramDocument& doc, const ElementPath& parallel) {
  if (!doc.element(parallel) || doc.element(parallel)->name != "parallel") throw EditError("not a parallel");
  // the branches' own lengths: laid out without the duration the parallel may have
  ProgramDocument scratch(doc.path(), doc.text());
  scratch.removeAttribute(parallel, "duration");
  double longest = 0.0;
  for (const ProcedureLayout& p : layoutProcedures(scratch))
    for (const LayoutBlock& b : p.blocks)
      if (b.path.size() == parallel.size() + 1 && std::equal(parallel.begin(), parallel.end(), b.path.begin()))
        longest = std::max(longest, b.length);
  if (longest <= 0) throw EditError("the parallel has no branch with a known length");
  doc.setAttribute(parallel, "duration", formatTicks(longest), "equalise branches");
  return longest;
}

ElementPath wrapInBlock(ProgramDocument& doc, const ElementPath& parent, uint32_t first, uint32_t count,
                        const std::string& kind) {
  if (kind == "repeat") return doc.wrapChildren(parent, first, count, "<repeat count=\"2\">", "repeat block");
  if (kind == "if") return doc.wrapChildren(parent, first, count, "<if test=\"{true}\">", "if block");
  if (kind == "sequence") return doc.wrapChildren(parent, first, count, "<sequence>", "sequence block");
  throw EditError("no block '" + kind + "' (repeat, if or sequence)");
}

ElementPath addParam(ProgramDocument& doc, const ElementPath& procedure, const std::string& name,
                     const std::optional<std::string>& defaultValue) {
  const OutlineElement& p = *doc.element(procedure);
  uint32_t at = 0;
  for (uint32_t i = 0; i < p.children.size(); ++i)
    if (doc.outline().elements[p.children[i]].name == "param") at = i + 1;
  std::vector<std::pair<std::string, std::string>> attrs{{"name", name}};
  if (defaultValue) attrs.emplace_back("default", *defaultValue);
  return doc.insertElement(procedure, at, tag("param", attrs), "parameter " + name);
}

}  // namespace hanim::pha::edit
