// Reading a stylesheet's result tree back as structure (skeleton_output.h, mesh_output.h). The
// stylesheets write OGRE XML shapes with the converter's elements and attributes (namespace
// urn:hanim:x3d2ogre, prefix h) where C++ supplies the data; nothing of the tree is serialised as
// it is: core's writers write the files from the structure read here. So the reading is strict:
// an element or attribute the OGRE writer would not write is refused rather than dropped.
//
// Every refusal is an InputError with rule "xslt" at the stylesheet file and the line of the
// stylesheet instruction that made the element (libxslt keeps the line of literal result
// elements; for elements made by xsl:element the nearest ancestor's line is used, 0 if none).
//
// Stylesheets report their decisions as elements anywhere in the result:
//   <h:diagnostic severity="note|warning|error" rule="ID" ref="N" [node="..."] [suggestion="..."]>
//     message</h:diagnostic>
// ref is the h:ref of the normalised document's element the message is about (its place in the
// input is used; 0 or absent = the input file). rule must be an id of core's rule catalogue.
#pragma once

#include "converters/x3d/normalized_view.h"
#include "core/diagnostics.h"

#include <libxml/tree.h>

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace hanim::x3d {

class ResultTree {
 public:
  /// `stylesheet`: the stylesheet's path (the file diagnostics name).
  ResultTree(xmlDoc* result, std::string stylesheet);

  /// The root element. Throws (fail) when there is none.
  xmlNode* root() const;

  /// Removes every <h:diagnostic> of the tree and returns them, placed at the input nodes their
  /// ref names in `view`. Throws (fail) on a bad severity, an unknown rule or ref.
  Diagnostics takeDiagnostics(const NormalizedView& view);

  /// An InputError at the stylesheet line that made `n`.
  [[noreturn]] void fail(const xmlNode* n, const std::string& why) const;
  /// The stylesheet line that made `n` (or its nearest ancestor with one), 0 if unknown.
  int lineOf(const xmlNode* n) const;

  /// Element children of `n` (in the converter's namespace when `hanim`, else without namespace).
  std::vector<xmlNode*> children(const xmlNode* n, bool hanim = false) const;
  /// The one child element named `name` (fail when there are none or several).
  xmlNode* one(const xmlNode* n, const char* name) const;
  /// Children named `name` (without namespace).
  std::vector<xmlNode*> all(const xmlNode* n, const char* name) const;
  /// Fails unless `n`'s attributes are among `plain` (no namespace) and `hanim` (h:), its element
  /// children among `elements` (no namespace) and `hanimElements` (h:), and it holds no text but
  /// white space.
  void allowOnly(const xmlNode* n, std::initializer_list<const char*> plain, std::initializer_list<const char*> hanim,
                 std::initializer_list<const char*> elements, std::initializer_list<const char*> hanimElements) const;

  /// The value of attribute `name` (an h: attribute when `hanim`); fail when absent.
  std::string attr(const xmlNode* n, const char* name, bool hanim = false) const;
  /// The value, or `fallback` when absent.
  std::string attrOr(const xmlNode* n, const char* name, const std::string& fallback, bool hanim = false) const;
  /// A finite number (strtod syntax, surrounding blanks allowed); fail otherwise.
  double number(const xmlNode* n, const char* name) const;
  /// A 0-based index below `limit`; fail otherwise (`what` names it in the message).
  size_t index(const xmlNode* n, const char* name, size_t limit, const char* what, bool hanim = false) const;
  /// "true"/"1" or "false"/"0"; `fallback` when absent; fail otherwise.
  bool boolean(const xmlNode* n, const char* name, bool fallback) const;

  /// True for elements in the converter's namespace.
  static bool isHanim(const xmlNode* n);
  /// `<name>` or `<h:name>` for messages.
  static std::string tag(const xmlNode* n);

  const std::string& stylesheet() const { return stylesheet_; }

 private:
  xmlDoc* result_;
  std::string stylesheet_;
};

}  // namespace hanim::x3d
