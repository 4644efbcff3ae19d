// Atomic output: write to a temporary file in the destination folder, fsync, then rename, so a
// failed or killed run leaves either the old file or none, never a partial one (architecture.md §4).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hanim {

/// Writes `content` to `path` atomically. Without `overwrite`, an existing `path` is an error.
/// Throws std::runtime_error with a message naming the path on failure (the temporary is removed).
void writeFileAtomic(const std::string& path, std::string_view content, bool overwrite);

/// A group of outputs committed together: every file is first written to a temporary; commit()
/// renames them all into place. If anything fails before commit() (or the object is destroyed
/// without commit()), the temporaries are removed and no destination is touched.
class OutputSet {
 public:
  explicit OutputSet(bool overwrite) : overwrite_(overwrite) {}
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();

  /// Stages `content` for `path` (written to a temporary now). Throws on I/O errors or when `path`
  /// exists and overwriting was not allowed.
  void add(const std::string& path, std::string_view content);
  /// Renames every staged file into place.
  void commit();
  const std::vector<std::string>& paths() const { return finals_; }

 private:
  bool overwrite_;
  std::vector<std::string> temps_, finals_;
  bool committed_ = false;
};

/// Reads a whole file; throws std::runtime_error naming the path.
std::string readFile(const std::string& path);

}  // namespace hanim
