// Where every element and attribute of an XML document is in its source text: the byte spans the
// program editor (pha/edit/program_document.h) splices, so that an edit changes the bytes of what
// it edits and leaves every other byte of the file as it was (comments, attribute order and
// quotes, indentation, line ends).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hanim::pha::edit {

/// An attribute as written: `name="value"` or `name='value'`. Offsets are byte offsets into the
/// scanned text.
struct OutlineAttribute {
  std::string name;
  size_t begin = 0;       ///< first byte of the name
  size_t valueBegin = 0;  ///< first byte of the value, after the opening quote
  size_t valueEnd = 0;    ///< one past the value's last byte (the closing quote)
  char quote = '"';       ///< the quote it is written with: '"' or '\''
};

/// An element as written. Offsets are byte offsets into the scanned text; [begin, end) is the
/// whole element, its start tag's '<' to its end tag's '>' inclusive.
struct OutlineElement {
  std::string name;
  size_t begin = 0;          ///< the start tag's '<'
  size_t startTagEnd = 0;    ///< one past the start tag's '>' (of "/>" for an empty element)
  size_t contentEnd = 0;     ///< the end tag's '<'; == startTagEnd for an empty element
  size_t end = 0;            ///< one past the last byte of the element
  bool selfClosing = false;  ///< written as `<name .../>`
  uint32_t parent = UINT32_MAX;
  std::vector<OutlineAttribute> attributes;  ///< in the order written
  std::vector<uint32_t> children;            ///< child elements (indices into Outline::elements), in order
  /// The attribute named `name`, or nullptr.
  const OutlineAttribute* attribute(std::string_view name) const;
};

/// The text is not XML the scanner can outline (it accepts every well-formed document: the text
/// is checked with libxml2 before it is outlined, so this means a broken invariant or a document
/// that is not well-formed). `offset` is where scanning stopped.
class OutlineError : public std::runtime_error {
 public:
  OutlineError(const std::string& what, size_t offset) : std::runtime_error(what), offset(offset) {}
  size_t offset;
};

/// The elements of one document, in document order (a parent before its children); elements[0]
/// is the root element.
struct Outline {
  std::vector<OutlineElement> elements;
  /// Scans a well-formed document: the prolog (XML declaration, comments, processing
  /// instructions, a DOCTYPE without an internal subset holding '>' in quotes), elements with
  /// attributes in either quote, text, CDATA sections, comments and processing instructions
  /// inside. Throws OutlineError when the text is not of that form.
  static Outline scan(std::string_view text);
};

/// An attribute value as XML reads it: the predefined entities (&lt; &gt; &amp; &quot; &apos;) and
/// character references (&#N; &#xN;, as UTF-8) replaced; other text as is.
std::string decodeAttributeValue(std::string_view raw);

/// The first character's line and column (both 1-based, columns in bytes) of `offset` in `text`.
std::pair<int, int> lineAndColumn(std::string_view text, size_t offset);

}  // namespace hanim::pha::edit
