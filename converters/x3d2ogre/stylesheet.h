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
  /// The stylesheet at `path`, compiled once per process and shared (compiled again when the file's
  /// size or modification time changes). Thread-safe; transforming with it is too. Throws as load().
  static std::shared_ptr<const Stylesheet> cached(const std::string& path);
  Stylesheet(Stylesheet&&) noexcept;
  Stylesheet& operator=(Stylesheet&&) noexcept;
  ~Stylesheet();

  struct DocFree {
    void operator()(xmlDoc* d) const;
  };
  using Result = std::unique_ptr<xmlDoc, DocFree>;
  /// Applies the stylesheet to `input` with string parameters (passed as XPath string literals, so
  /// no quoting is needed) and returns the result tree (which keeps the stylesheet line of every
  /// literal result element, result_tree.h). Throws InputError (rule "xslt") with the stylesheet's
  /// messages when the transformation fails or a security preference refuses an action.
  Result transform(const xmlDoc* input, const std::vector<std::pair<std::string, std::string>>& params = {}) const;

  const std::string& path() const { return path_; }

 private:
  Stylesheet() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
};

}  // namespace hanim::x3d
