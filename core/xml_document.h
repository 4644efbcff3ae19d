// Safe XML parsing with libxml2 for every reader of the suite: no network, no DTD loading, no
// external entities, no entity substitution beyond libxml2's defaults (predefined and character
// references only), huge-input protection on, line numbers kept for diagnostics.
#pragma once

#include "core/diagnostics.h"

#include <libxml/tree.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hanim {

/// Limits applied while reading (hardening; each is configurable by the tools).
struct XmlLimits {
  uint64_t maxFileBytes = 512ull << 20;  ///< larger files are refused before parsing
  int maxDepth = 256;                    ///< element nesting depth
  uint64_t maxElements = 20'000'000;     ///< element count
};

/// The whole of an input file. Throws InputError at (path, 0, 0): rule "io" when it cannot be
/// read or is not a regular file, "limit" when it is larger than `maxBytes`.
std::string readInputFile(const std::string& path, uint64_t maxBytes);

/// Where a reader of another encoding (ClassicVRML, converters/x3d/vrml_reader.h) wrote an element
/// or an attribute value of the tree it built: its line and column, and the span of the value's text
/// in XmlDocument::text() (for an element: the node's first token; for an attribute: the value as
/// written, without its quotes, when it is one token, else length 0).
struct SourceMark {
  const void* what = nullptr;  ///< the xmlNode (element) or xmlAttr (attribute value)
  int line = 0, column = 0;
  size_t offset = 0, length = 0;
  bool exact = false;  ///< offset/length are exactly the value's text (an attribute of one token)
};

/// A parsed document; frees itself.
class XmlDocument {
 public:
  XmlDocument() = default;
  XmlDocument(XmlDocument&&) noexcept;
  XmlDocument& operator=(XmlDocument&&) noexcept;
  ~XmlDocument();

  /// Parses a file. Throws InputError (file, line, column from libxml2) when the file cannot be
  /// read (rule "io"), is not well-formed XML ("xml"), declares entities that would need
  /// expansion or external loading ("xml.entity"), or breaks a limit ("limit").
  static XmlDocument parseFile(const std::string& path, const XmlLimits& limits = {});
  /// Parses a buffer; `name` is used in diagnostics.
  static XmlDocument parseMemory(std::string_view text, const std::string& name, const XmlLimits& limits = {});
  /// parseMemory on text the document takes over (no copy).
  static XmlDocument parseText(std::string text, const std::string& name, const XmlLimits& limits = {});
  /// A document made by another encoding's reader: `doc` (taken over), the source `text` it was read
  /// from, and the places of its elements and attribute values in that text (each marked node's
  /// and attribute's `_private` then holds its mark's index + 1).
  static XmlDocument adopt(xmlDoc* doc, const std::string& name, std::string text, std::vector<SourceMark> marks);

  xmlDoc* get() const { return doc_; }
  /// Gives the parsed tree to the caller, who frees it (xmlFreeDoc, or a libxslt stylesheet that
  /// takes it over); get() is null afterwards and the element-keyed queries no longer apply.
  xmlDoc* release() {
    xmlDoc* d = doc_;
    doc_ = nullptr;
    tagStarts_.clear();
    return d;
  }
  xmlNode* root() const;
  const std::string& name() const { return name_; }
  /// The source text (kept for column numbers and for byte-preserving edits).
  const std::string& text() const { return text_; }
  /// 1-based column of the '<' of the element's start tag, on the line lineOf(n) gives (0 if it
  /// cannot be found). Exact for elements of a parsed document: where libxml2 would give a start
  /// tag written over several lines the line where it *ends*, parsing sets the element's line
  /// (xmlGetLineNo, lineOf) to the line of its '<' (below 65535 lines; beyond, libxml2's line is
  /// kept and the column is 0 for such tags), and records the '<' offset. Documents in another
  /// encoding than UTF-8/ASCII (transcoded by libxml2) fall back to searching the line's text.
  /// For an adopted document, the element's column in text(); otherwise as above.
  int columnOf(const xmlNode* n) const;
  /// 1-based line of the element: its mark for an adopted document, else lineOf(n).
  int lineAt(const xmlNode* n) const;
  /// The mark of an element or attribute value of an adopted document (nullptr otherwise).
  const SourceMark* mark(const void* elementOrAttribute) const;
  /// True for a document made by adopt().
  bool adopted() const { return !marks_.empty(); }

 private:
  xmlDoc* doc_ = nullptr;
  std::string name_;
  std::string text_;
  mutable std::vector<size_t> lineStarts_;
  /// Start tag '<' offsets in text_, by element, sorted by node address (filled while parsing).
  std::vector<std::pair<const xmlNode*, size_t>> tagStarts_;
  std::vector<SourceMark> marks_;  ///< adopted documents: in the reader's order (see adopt)
};

// Small accessors over libxml2 nodes.
inline std::string_view nodeName(const xmlNode* n) { return reinterpret_cast<const char*>(n->name); }
/// The attribute's value, or nullopt when absent.
std::optional<std::string> attribute(const xmlNode* n, const char* name);
/// First element child named `name`, or nullptr.
xmlNode* child(const xmlNode* n, const char* name);
/// 1-based line of the element (0 if unknown).
int lineOf(const xmlNode* n);

/// Formats a float as OGRE XML wants it: `%.9g` (round-trips float32 exactly), "-0" written as "0".
std::string formatFloat(float v);
/// The same into `buf` (at least 32 bytes); returns the number of characters written.
size_t formatFloatTo(char* buf, float v);
/// Formats a double in the shortest form that reads back to the same double. Used for values the
/// writer computes (rotation angles and axes, bind deltas), so reading them back in double and
/// rounding to float recovers the model's float exactly.
std::string formatDouble(double v);
size_t formatDoubleTo(char* buf, double v);
/// Escapes &, <, >, " and ' for an attribute value.
std::string xmlEscape(std::string_view s);

}  // namespace hanim
