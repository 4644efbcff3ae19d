// An open PHA program in the editor: the file's text, its outline (source_outline.h) and the
// edits made to it. Every edit splices the bytes of what it changes — an attribute value, an
// element, the indentation of the lines it moves — so a file opened and saved unchanged is
// identical, and an edited file keeps its comments, attribute order, quotes, indentation and line
// ends everywhere else. Each edit is one step of the undo history.
#pragma once

#include "core/diagnostics.h"
#include "pha/edit/source_outline.h"
#include "pha/module.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hanim::pha::edit {

/// An element by the child indices that lead to it from the root element: {} is the `pha` root,
/// {3} its fourth child element, {3, 0} that one's first child element. Only elements count
/// (text, comments and processing instructions do not).
using ElementPath = std::vector<uint32_t>;

/// An edit that cannot be made as asked (a path that names no element, an index out of range, a
/// move into the moved element itself). The document is unchanged.
class EditError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class ProgramDocument {
 public:
  /// A document of `text`, named `path` (where save() writes; "" = not yet saved anywhere). The text
  /// must be well-formed XML (checked with libxml2: core/xml_document.h) in UTF-8 (no other
  /// encoding declared, every byte part of a UTF-8 sequence); throws InputError with the place
  /// otherwise (rule "xml"). A PHA error in a well-formed text does not stop editing: parse() reports
  /// it.
  ProgramDocument(std::string path, std::string text);
  /// Opens a file (InputError when it cannot be read or is not well-formed XML).
  static ProgramDocument open(const std::string& path);

  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }
  const Outline& outline() const { return outline_; }
  /// The line end the document uses ("\r\n" when its first line end is one, else "\n").
  const std::string& newline() const { return newline_; }
  /// One level of indentation as the document writes it (the first difference in leading
  /// whitespace between an element and its first child on lines of their own; "  " when none).
  const std::string& indentUnit() const { return indentUnit_; }

  /// The text parsed as a PHA module (pha/parser.h), with errors in `diags` at the document's
  /// lines and columns. `dottedName` as the loader computes it (D4.9).
  Module parse(const std::string& dottedName, Diagnostics& diags) const;

  // --- reading the structure -------------------------------------------------------------
  /// The element at `path`, or nullptr when the path names none.
  const OutlineElement* element(const ElementPath& path) const;
  /// The path of outline element `index`.
  ElementPath pathOf(uint32_t index) const;
  /// An attribute's value as XML reads it (entities decoded), or nullopt when absent.
  std::optional<std::string> attribute(const ElementPath& path, std::string_view name) const;
  /// The element as written (its bytes), for copying.
  std::string elementText(const ElementPath& path) const;
  /// 1-based line and column of the element's '<' (what the parser's Location gives).
  std::pair<int, int> placeOf(const ElementPath& path) const;
  /// The element whose start tag begins at 1-based (line, column): maps a parsed Location back
  /// to the outline. nullopt when none does.
  std::optional<ElementPath> pathAt(int line, int column) const;

  // --- edits (each one undo step, labelled for the Edit menu) ------------------------------
  /// Sets an attribute: replaces the value of an existing one in place (its quote kept; the
  /// value escaped for it), or appends ` name="value"` at the end of the start tag.
  void setAttribute(const ElementPath& path, std::string_view name, std::string_view value, std::string label = {});
  /// Removes an attribute and the whitespace before it; nothing when it is absent.
  void removeAttribute(const ElementPath& path, std::string_view name, std::string label = {});
  /// Inserts `xml` (one element, as it is to be written; its later lines indented relative to its
  /// first) as child `index` of `parent` (index == child count appends), on a line of its own
  /// at the indentation of its new siblings (or the parent's plus one level). An empty parent
  /// written `<x/>` is opened into `<x>` ... `</x>`. Returns the new element's path.
  ElementPath insertElement(const ElementPath& parent, uint32_t index, std::string_view xml, std::string label = {});
  /// Removes the element with its line when it stands on lines of its own.
  void removeElement(const ElementPath& path, std::string label = {});
  /// Moves an element (with its comments-free text, re-indented for its new depth) to child
  /// `index` of `parent`, `index` counted after the element is taken out. Returns its new path.
  ElementPath moveElement(const ElementPath& from, const ElementPath& parent, uint32_t index, std::string label = {});
  /// Wraps `count` consecutive children of `parent`, from `first`, in a new element written as
  /// `openTag` (e.g. `<parallel>`) and `</name>`: the wrapped lines are indented one level more.
  /// Returns the new element's path.
  ElementPath wrapChildren(const ElementPath& parent, uint32_t first, uint32_t count, std::string_view openTag,
                           std::string label = {});
  /// Replaces the element by its children (the inverse of wrapChildren): their lines are
  /// indented one level less. Returns the path of the first of them.
  ElementPath unwrap(const ElementPath& path, std::string label = {});

  /// Several edits as one undo step: between begin and end, the edits share `label` and one
  /// undo undoes them all. Nests (the outermost label wins).
  void beginGroup(std::string label);
  void endGroup();

  // --- history -----------------------------------------------------------------------------
  bool canUndo() const { return at_ > 0; }
  bool canRedo() const { return at_ + 1 < history_.size(); }
  /// The label of the edit undo() would undo / redo() would redo ("" when none).
  std::string undoLabel() const;
  std::string redoLabel() const;
  void undo();
  void redo();
  /// A counter that changes with every edit, undo and redo (for views to know they are stale).
  uint64_t revision() const { return revision_; }

  // --- saving ------------------------------------------------------------------------------
  /// Whether the text differs from what was last opened or saved.
  bool modified() const { return text_ != savedText_; }
  /// Writes the text to path() atomically (replacing the file). Throws InputError (rule "io")
  /// when it cannot be written, and the document stays modified.
  void save();
  /// Writes to `path` (atomically; an existing file is replaced only with `overwrite`) and makes
  /// it the document's path.
  void saveAs(const std::string& path, bool overwrite);

 private:
  struct State {
    std::string text;
    std::string label;  ///< the edit that made this state
  };
  /// Replaces the text by `text` as one edit labelled `label` (re-outlines it; throws EditError,
  /// unchanged, when the result is not well-formed).
  void commit(std::string text, std::string label);
  void adopt(std::string text);
  const OutlineElement& require(const ElementPath& path) const;
  /// The whitespace between the start of the element's line and its '<' when only whitespace is
  /// there, else nullopt.
  std::optional<std::string> lineIndent(size_t begin) const;
  std::string indentOfChildren(const OutlineElement& parent) const;

  std::string path_, text_, savedText_;
  Outline outline_;
  std::string newline_ = "\n", indentUnit_ = "  ";
  std::vector<State> history_;
  size_t at_ = 0;
  uint64_t revision_ = 0;
  int groupDepth_ = 0;
  std::string groupLabel_;
  std::string groupStart_;  ///< the text when the outermost group began
};

/// Changes the indentation of every line of `text` after its first: a line beginning with `from`
/// gets `to` in its place; other lines are left as they are.
std::string reindent(std::string_view text, std::string_view from, std::string_view to);

/// `value` escaped for an attribute written with `quote`.
std::string escapeAttribute(std::string_view value, char quote);

}  // namespace hanim::pha::edit
