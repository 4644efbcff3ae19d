// Running the converter's stylesheets with libxslt, locked down: libxslt security preferences
// forbid writing files, creating folders and any network access, and allow reading files only
// inside the stylesheet's own folder (xsl:import/include); stylesheets themselves are parsed with
// core's safe XML reader (no DTD, no entities, no network).
#pragma once

#include "core/diagnostics.h"

#include <libxml/tree.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hanim::x3d {

class Stylesheet {
 public:
  /// Parses and compiles `path`. Throws InputError (rule "xslt") when it cannot be read or compiled.
  static Stylesheet load(const std::string& path);
  Stylesheet(Stylesheet&&) noexcept;
  Stylesheet& operator=(Stylesheet&&) noexcept;
  ~Stylesheet();

  /// Applies the stylesheet to `input` with string parameters (passed as XPath string literals, so
  /// no quoting is needed). Returns the serialised result. Throws InputError (rule "xslt") with the
  /// stylesheet's messages when the transformation fails or a security preference refuses an action.
  std::string apply(const xmlDoc* input, const std::vector<std::pair<std::string, std::string>>& params = {}) const;

  /// The same in two steps, for callers that inspect the result tree before serialising it.
  struct DocFree {
    void operator()(xmlDoc* d) const;
  };
  using Result = std::unique_ptr<xmlDoc, DocFree>;
  Result transform(const xmlDoc* input, const std::vector<std::pair<std::string, std::string>>& params = {}) const;
  /// Serialises a transform() result with the stylesheet's xsl:output settings.
  std::string serialise(const xmlDoc* result) const;

  const std::string& path() const { return path_; }

 private:
  Stylesheet() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
};

}  // namespace hanim::x3d
