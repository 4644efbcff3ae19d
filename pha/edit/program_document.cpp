#include "pha/edit/program_document.h"

#include "core/atomic_file.h"
#include "core/xml_document.h"
#include "pha/parser.h"

#include <algorithm>
#include <cctype>

namespace hanim::pha::edit {

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t'; }

/// The start of the line holding `at`.
size_t lineStart(std::string_view t, size_t at) {
  const size_t nl = at == 0 ? std::string_view::npos : t.rfind('\n', at - 1);
  return nl == std::string_view::npos ? 0 : nl + 1;
}

std::string tagName(std::string_view openTag) {
  size_t b = openTag.find('<');
  if (b == std::string_view::npos) return {};
  size_t e = ++b;
  while (e < openTag.size() && !isBlank(openTag[e]) && openTag[e] != '>' && openTag[e] != '/' && openTag[e] != '\n' &&
         openTag[e] != '\r')
    ++e;
  return std::string(openTag.substr(b, e - b));
}

}  // namespace

std::string reindent(std::string_view text, std::string_view from, std::string_view to) {
  std::string out;
  out.reserve(text.size() + text.size() / 16);
  size_t p = 0;
  bool first = true;
  while (p <= text.size()) {
    const size_t nl = text.find('\n', p);
    const std::string_view line = text.substr(p, nl == std::string_view::npos ? std::string_view::npos : nl - p);
    if (!first && line.substr(0, from.size()) == from) {
      out += to;
      out += line.substr(from.size());
    } else {
      out += line;
    }
    first = false;
    if (nl == std::string_view::npos) break;
    out += '\n';
    p = nl + 1;
  }
  return out;
}

std::string escapeAttribute(std::string_view value, char quote) {
  std::string out;
  out.reserve(value.size());
  for (char c : value) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      case '\t':
        out += "&#9;";
        break;
      case '"':
        out += quote == '"' ? "&quot;" : "\"";
        break;
      case '\'':
        out += quote == '\'' ? "&apos;" : "'";
        break;
      default:
        out += c;
    }
  }
  return out;
}

namespace {

/// The offset of the first byte that does not belong to a well-formed UTF-8 sequence, or npos.
size_t firstNonUtf8(std::string_view t) {
  for (size_t i = 0; i < t.size();) {
    const auto c = uint8_t(t[i]);
    const size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || i + n > t.size()) return i;
    for (size_t k = 1; k < n; ++k)
      if ((uint8_t(t[i + k]) & 0xC0) != 0x80) return i;
    i += n;
  }
  return std::string_view::npos;
}

/// The encoding the XML declaration names ("" when there is none).
std::string declaredEncoding(std::string_view t) {
  if (t.substr(0, 5) != "<?xml") return {};
  const size_t end = t.find("?>");
  const size_t at = t.substr(0, end).find("encoding");
  if (at == std::string_view::npos) return {};
  const size_t q = t.find_first_of("\"'", at);
  if (q == std::string_view::npos || q > end) return {};
  const size_t q2 = t.find(t[q], q + 1);
  return q2 == std::string_view::npos ? std::string() : std::string(t.substr(q + 1, q2 - q - 1));
}

}  // namespace

ProgramDocument::ProgramDocument(std::string path, std::string text) : path_(std::move(path)) {
  XmlDocument::parseMemory(text, path_.empty() ? "(new program)" : path_);  // well-formed, or InputError
  // The editor splices bytes and writes UTF-8: a program in another encoding is not edited.
  std::string enc = declaredEncoding(text);
  for (char& c : enc) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (!enc.empty() && enc != "utf-8" && enc != "utf8" && enc != "us-ascii" && enc != "ascii")
    throw InputError(path_, 1, 1, "the editor reads and writes UTF-8 programs; this one declares '" + enc + "'", "xml");
  if (const size_t bad = firstNonUtf8(text); bad != std::string::npos) {
    const auto [line, column] = lineAndColumn(text, bad);
    throw InputError(path_, line, column, "not UTF-8 text: the editor reads and writes UTF-8 programs", "xml");
  }
  try {
    adopt(std::move(text));
  } catch (const OutlineError& e) {
    const auto [line, column] = lineAndColumn(text_, e.offset);
    throw InputError(path_, line, column, e.what(), "xml");
  }
  savedText_ = text_;
  history_.push_back(State{text_, ""});
  // the document's own conventions, for the lines edits write
  const size_t nl = text_.find('\n');
  if (nl != std::string::npos && nl > 0 && text_[nl - 1] == '\r') newline_ = "\r\n";
  for (const OutlineElement& e : outline_.elements) {
    if (e.children.empty()) continue;
    const auto outer = lineIndent(e.begin), inner = lineIndent(outline_.elements[e.children[0]].begin);
    if (outer && inner && inner->size() > outer->size() && inner->compare(0, outer->size(), *outer) == 0) {
      indentUnit_ = inner->substr(outer->size());
      break;
    }
  }
}

ProgramDocument ProgramDocument::open(const std::string& path) {
  std::string text;
  try {
    text = readInputFile(path, XmlLimits{}.maxFileBytes);
  } catch (const InputError&) {
    throw;
  }
  return ProgramDocument(path, std::move(text));
}

void ProgramDocument::adopt(std::string text) {
  Outline o = Outline::scan(text);
  text_ = std::move(text);
  outline_ = std::move(o);
  ++revision_;
}

Module ProgramDocument::parse(const std::string& dottedName, Diagnostics& diags) const {
  try {
    return parseModule(XmlDocument::parseMemory(text_, path_), dottedName, diags);
  } catch (const InputError& e) {
    diags.items.push_back(e.diagnostic);
    return {};
  }
}

const OutlineElement* ProgramDocument::element(const ElementPath& path) const {
  if (outline_.elements.empty()) return nullptr;
  const OutlineElement* e = &outline_.elements[0];
  for (uint32_t i : path) {
    if (i >= e->children.size()) return nullptr;
    e = &outline_.elements[e->children[i]];
  }
  return e;
}

const OutlineElement& ProgramDocument::require(const ElementPath& path) const {
  const OutlineElement* e = element(path);
  if (!e) throw EditError("no element at that place in the program");
  return *e;
}

ElementPath ProgramDocument::pathOf(uint32_t index) const {
  ElementPath p;
  while (index < outline_.elements.size() && outline_.elements[index].parent != UINT32_MAX) {
    const OutlineElement& parent = outline_.elements[outline_.elements[index].parent];
    p.push_back(uint32_t(std::find(parent.children.begin(), parent.children.end(), index) - parent.children.begin()));
    index = outline_.elements[index].parent;
  }
  std::reverse(p.begin(), p.end());
  return p;
}

std::optional<std::string> ProgramDocument::attribute(const ElementPath& path, std::string_view name) const {
  const OutlineElement* e = element(path);
  if (!e) return std::nullopt;
  const OutlineAttribute* a = e->attribute(name);
  if (!a) return std::nullopt;
  return decodeAttributeValue(std::string_view(text_).substr(a->valueBegin, a->valueEnd - a->valueBegin));
}

std::string ProgramDocument::elementText(const ElementPath& path) const {
  const OutlineElement& e = require(path);
  return text_.substr(e.begin, e.end - e.begin);
}

std::pair<int, int> ProgramDocument::placeOf(const ElementPath& path) const {
  return lineAndColumn(text_, require(path).begin);
}

std::optional<ElementPath> ProgramDocument::pathAt(int line, int column) const {
  size_t p = 0;
  for (int l = 1; l < line; ++l) {
    p = text_.find('\n', p);
    if (p == std::string::npos) return std::nullopt;
    ++p;
  }
  const size_t at = p + size_t(std::max(column, 1) - 1);
  for (uint32_t i = 0; i < outline_.elements.size(); ++i)
    if (outline_.elements[i].begin == at) return pathOf(i);
  return std::nullopt;
}

std::optional<std::string> ProgramDocument::lineIndent(size_t begin) const {
  const size_t s = lineStart(text_, begin);
  for (size_t i = s; i < begin; ++i)
    if (!isBlank(text_[i])) return std::nullopt;
  return text_.substr(s, begin - s);
}

std::string ProgramDocument::indentOfChildren(const OutlineElement& parent) const {
  for (uint32_t c : parent.children)
    if (auto in = lineIndent(outline_.elements[c].begin)) return *in;
  return lineIndent(parent.begin).value_or("") + indentUnit_;
}

void ProgramDocument::commit(std::string text, std::string label) {
  if (text == text_) return;
  try {
    adopt(std::move(text));
  } catch (const OutlineError& e) {
    throw EditError(std::string("the edit would not leave well-formed XML: ") + e.what());
  }
  if (groupDepth_ > 0) return;
  history_.resize(at_ + 1);
  history_.push_back(State{text_, std::move(label)});
  ++at_;
}

void ProgramDocument::beginGroup(std::string label) {
  if (groupDepth_++ == 0) {
    groupLabel_ = std::move(label);
    groupStart_ = text_;
  }
}

void ProgramDocument::endGroup() {
  if (groupDepth_ == 0 || --groupDepth_ > 0) return;
  if (text_ == groupStart_) return;
  history_.resize(at_ + 1);
  history_.push_back(State{text_, groupLabel_});
  ++at_;
}

std::string ProgramDocument::undoLabel() const { return canUndo() ? history_[at_].label : std::string(); }
std::string ProgramDocument::redoLabel() const { return canRedo() ? history_[at_ + 1].label : std::string(); }

void ProgramDocument::undo() {
  if (!canUndo()) return;
  --at_;
  adopt(history_[at_].text);
}

void ProgramDocument::redo() {
  if (!canRedo()) return;
  ++at_;
  adopt(history_[at_].text);
}

void ProgramDocument::setAttribute(const ElementPath& path, std::string_view name, std::string_view value,
                                   std::string label) {
  const OutlineElement& e = require(path);
  std::string t = text_;
  if (const OutlineAttribute* a = e.attribute(name)) {
    t.replace(a->valueBegin, a->valueEnd - a->valueBegin, escapeAttribute(value, a->quote));
  } else {
    size_t at = e.startTagEnd - (e.selfClosing ? 2 : 1);
    while (at > e.begin && (isBlank(t[at - 1]) || t[at - 1] == '\n' || t[at - 1] == '\r')) --at;
    t.insert(at, " " + std::string(name) + "=\"" + escapeAttribute(value, '"') + "\"");
  }
  commit(std::move(t), label.empty() ? "set " + std::string(name) : std::move(label));
}

void ProgramDocument::removeAttribute(const ElementPath& path, std::string_view name, std::string label) {
  const OutlineElement& e = require(path);
  const OutlineAttribute* a = e.attribute(name);
  if (!a) return;
  size_t b = a->begin;
  while (b > e.begin && (isBlank(text_[b - 1]) || text_[b - 1] == '\n' || text_[b - 1] == '\r')) --b;
  std::string t = text_;
  t.erase(b, a->valueEnd + 1 - b);
  commit(std::move(t), label.empty() ? "remove " + std::string(name) : std::move(label));
}

namespace {

/// Where an element begins after an edit, found again in the new outline.
ElementPath pathOfBegin(const ProgramDocument& d, size_t begin) {
  const auto& els = d.outline().elements;
  for (uint32_t i = 0; i < els.size(); ++i)
    if (els[i].begin == begin) return d.pathOf(i);
  throw EditError("the edited element cannot be found again");
}

/// The first element that begins at or after `at` (the element kept first by an unwrap, which
/// may follow a comment that was inside the wrapper).
ElementPath pathAtOrAfter(const ProgramDocument& d, size_t at) {
  const auto& els = d.outline().elements;
  for (uint32_t i = 0; i < els.size(); ++i)
    if (els[i].begin >= at) return d.pathOf(i);
  return {};
}

}  // namespace

ElementPath ProgramDocument::insertElement(const ElementPath& parentPath, uint32_t index, std::string_view xml,
                                           std::string label) {
  const OutlineElement& p = require(parentPath);
  if (index > p.children.size()) throw EditError("no such place among the element's children");
  const std::string indent = indentOfChildren(p);
  const std::string parentIndent = lineIndent(p.begin).value_or("");
  const std::string body = reindent(xml, "", indent);
  std::string t = text_;
  size_t at;  // where the new element's '<' lands
  if (index < p.children.size()) {
    const OutlineElement& c = outline_.elements[p.children[index]];
    at = c.begin;
    t.insert(c.begin, body + (lineIndent(c.begin) ? newline_ + indent : std::string()));
  } else if (!p.children.empty()) {
    const OutlineElement& c = outline_.elements[p.children.back()];
    at = c.end + newline_.size() + indent.size();
    t.insert(c.end, newline_ + indent + body);
  } else if (p.selfClosing) {
    size_t b = p.startTagEnd - 2;
    while (b > p.begin && (isBlank(t[b - 1]) || t[b - 1] == '\n' || t[b - 1] == '\r')) --b;
    const std::string open = ">" + newline_ + indent;
    at = b + open.size();
    t.replace(b, p.startTagEnd - b, open + body + newline_ + parentIndent + "</" + p.name + ">");
  } else {
    const size_t s = lineStart(t, p.contentEnd);
    const bool ownLine = s > p.startTagEnd && std::all_of(t.begin() + long(s), t.begin() + long(p.contentEnd), isBlank);
    if (ownLine) {
      at = s + indent.size();
      t.insert(s, indent + body + newline_);
    } else {
      at = p.contentEnd + newline_.size() + indent.size();
      t.insert(p.contentEnd, newline_ + indent + body + newline_ + parentIndent);
    }
  }
  commit(std::move(t), label.empty() ? "insert " + tagName(xml) : std::move(label));
  return pathOfBegin(*this, at);
}

namespace {

/// The span removing an element takes: with its line when it stands on lines of its own.
std::pair<size_t, size_t> removalSpan(std::string_view t, const OutlineElement& e) {
  const size_t s = lineStart(t, e.begin);
  bool alone = std::all_of(t.begin() + long(s), t.begin() + long(e.begin), isBlank);
  size_t after = e.end;
  while (after < t.size() && isBlank(t[after])) ++after;
  if (after < t.size() && t[after] != '\n' && t[after] != '\r') alone = false;
  if (!alone || s == 0) return {e.begin, e.end};
  size_t b = s - 1;  // the '\n' ending the line before
  if (b > 0 && t[b - 1] == '\r') --b;
  return {b, after};
}

}  // namespace

void ProgramDocument::removeElement(const ElementPath& path, std::string label) {
  if (path.empty()) throw EditError("the root element cannot be removed");
  const OutlineElement& e = require(path);
  const auto [b, end] = removalSpan(text_, e);
  std::string t = text_;
  t.erase(b, end - b);
  commit(std::move(t), label.empty() ? "remove " + e.name : std::move(label));
}

ElementPath ProgramDocument::moveElement(const ElementPath& from, const ElementPath& parentPath, uint32_t index,
                                         std::string label) {
  if (from.empty()) throw EditError("the root element cannot be moved");
  const OutlineElement& e = require(from);
  const OutlineElement& p = require(parentPath);
  if (p.begin >= e.begin && p.end <= e.end) throw EditError("an element cannot be moved into itself");
  const std::string moved = reindent(text_.substr(e.begin, e.end - e.begin), lineIndent(e.begin).value_or(""), "");
  const auto [b, end] = removalSpan(text_, e);
  const size_t parentBegin = p.begin > e.begin ? p.begin - (end - b) : p.begin;
  const std::string name = e.name;
  // take it out, then put it in, as one undo step
  beginGroup(label.empty() ? "move " + name : std::move(label));
  ElementPath result;
  try {
    std::string t = text_;
    t.erase(b, end - b);
    commit(std::move(t), {});
    result = insertElement(pathOfBegin(*this, parentBegin), index, moved, {});
  } catch (...) {
    adopt(groupStart_);
    endGroup();
    throw;
  }
  endGroup();
  return result;
}

ElementPath ProgramDocument::wrapChildren(const ElementPath& parentPath, uint32_t first, uint32_t count,
                                          std::string_view openTag, std::string label) {
  const OutlineElement& p = require(parentPath);
  if (count == 0 || first + count > p.children.size()) throw EditError("no such children to wrap");
  const OutlineElement& a = outline_.elements[p.children[first]];
  const OutlineElement& z = outline_.elements[p.children[first + count - 1]];
  const std::string indent = lineIndent(a.begin).value_or("");
  const std::string name = tagName(openTag);
  const std::string inner =
      reindent(std::string_view(text_).substr(a.begin, z.end - a.begin), indent, indent + indentUnit_);
  std::string t = text_;
  t.replace(a.begin, z.end - a.begin,
            std::string(openTag) + newline_ + indent + indentUnit_ + inner + newline_ + indent + "</" + name + ">");
  const size_t at = a.begin;
  commit(std::move(t), label.empty() ? "wrap in " + name : std::move(label));
  return pathOfBegin(*this, at);
}

ElementPath ProgramDocument::unwrap(const ElementPath& path, std::string label) {
  if (path.empty()) throw EditError("the root element cannot be unwrapped");
  const OutlineElement& e = require(path);
  if (e.children.empty()) throw EditError("'" + e.name + "' holds no elements to keep");
  size_t b = e.startTagEnd, z = e.contentEnd;
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (b < z && space(text_[b])) ++b;
  while (z > b && space(text_[z - 1])) --z;
  const std::string outer = lineIndent(e.begin).value_or("");
  const std::string inner = lineIndent(outline_.elements[e.children[0]].begin).value_or(outer + indentUnit_);
  std::string t = text_;
  const size_t at = e.begin;
  t.replace(e.begin, e.end - e.begin, reindent(std::string_view(text_).substr(b, z - b), inner, outer));
  const std::string name = e.name;
  commit(std::move(t), label.empty() ? "unwrap " + name : std::move(label));
  return pathAtOrAfter(*this, at);
}

void ProgramDocument::save() {
  if (path_.empty()) throw InputError("", 0, 0, "the program has no file name yet", "io");
  saveAs(path_, true);
}

void ProgramDocument::saveAs(const std::string& path, bool overwrite) {
  try {
    writeFileAtomic(path, text_, overwrite);
  } catch (const std::exception& e) {
    throw InputError(path, 0, 0, e.what(), "io");
  }
  path_ = path;
  savedText_ = text_;
}

}  // namespace hanim::pha::edit
