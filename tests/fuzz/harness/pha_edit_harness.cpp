#include "core/diagnostics.h"
#include "core/xml_document.h"
#include "pha/edit/program_document.h"
#include "pha/edit/program_edits.h"
#include "pha/edit/program_layout.h"
#include "tests/fuzz/harness/harness.h"

#include <stdexcept>
#include <string>

namespace hanim::fuzz {

namespace {

/// Every element's spans lie inside the text and inside its parent's, in order.
void checkOutline(const pha::edit::ProgramDocument& d) {
  const auto& els = d.outline().elements;
  for (const pha::edit::OutlineElement& e : els) {
    if (!(e.begin < e.startTagEnd && e.startTagEnd <= e.contentEnd && e.contentEnd <= e.end &&
          e.end <= d.text().size()))
      throw std::logic_error("an element's spans are out of order");
    if (d.text()[e.begin] != '<') throw std::logic_error("an element does not start at '<'");
    for (const auto& a : e.attributes)
      if (!(e.begin < a.begin && a.begin < a.valueBegin && a.valueBegin <= a.valueEnd && a.valueEnd < e.startTagEnd))
        throw std::logic_error("an attribute's spans are outside its start tag");
    if (e.parent != UINT32_MAX) {
      const auto& p = els[e.parent];
      if (e.begin < p.startTagEnd || e.end > p.contentEnd) throw std::logic_error("a child outside its parent");
    }
  }
}

/// After an edit: still well-formed (libxml2 says so) and outlined consistently.
void checkEdited(const pha::edit::ProgramDocument& d) {
  XmlDocument::parseMemory(d.text(), "edited.pha");  // InputError here is a bug: the edit broke the XML
  checkOutline(d);
}

}  // namespace

void phaEdit(std::string_view bytes) {
  std::optional<pha::edit::ProgramDocument> doc;
  try {
    doc.emplace("fuzz.pha", std::string(bytes));
  } catch (const InputError&) {
    return;  // not XML: refused with its place
  }
  pha::edit::ProgramDocument& d = *doc;
  const std::string original = d.text();
  checkOutline(d);
  Diagnostics diags;
  (void)d.parse("fuzz", diags);
  (void)pha::edit::layoutProcedures(d);
  // A deterministic walk of edits over the first elements, each one undoable; edits that cannot
  // be made are refused (EditError) and change nothing.
  const size_t n = std::min<size_t>(d.outline().elements.size(), 12);
  uint32_t h = 2166136261u;
  for (char c : bytes) h = (h ^ uint8_t(c)) * 16777619u;
  for (size_t i = 0; i < n; ++i) {
    if (i >= d.outline().elements.size()) break;
    const pha::edit::ElementPath p = d.pathOf(uint32_t(i));
    const std::string before = d.text();
    try {
      switch ((h >> (i % 29)) % 9) {
        case 0:
          d.setAttribute(p, "duration", "1.5");
          break;
        case 1:
          d.setAttribute(p, "name", "a\"b'c&<d>");
          break;
        case 2:
          d.removeAttribute(p, "name");
          break;
        case 3:
          d.insertElement(p, 0, "<call name=\"x\" duration=\"1\"/>");
          break;
        case 4:
          d.removeElement(p);
          break;
        case 5:
          d.wrapChildren(p, 0, uint32_t(d.element(p)->children.size()), "<parallel>");
          break;
        case 6:
          d.unwrap(p);
          break;
        case 7:
          d.moveElement(p, {}, 0);
          break;
        default:
          pha::edit::setRepeat(d, p, 3);
          break;
      }
    } catch (const pha::edit::EditError&) {
      if (d.text() != before) throw std::logic_error("a refused edit changed the text");
      continue;
    }
    checkEdited(d);
    (void)pha::edit::layoutProcedures(d);
  }
  while (d.canUndo()) d.undo();
  if (d.text() != original) throw std::logic_error("undoing every edit does not give the text back");
}

}  // namespace hanim::fuzz
