// Where the PHA loader reads ROOT from (pha-spec §4 R4.4/R4.5, D4.5): the file system, or a set of
// files held in memory (the fuzz target, tests). The loader asks only these four questions, so
// confinement to ROOT (D4.5) works the same way for both.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace hanim::pha {

class RootFiles {
 public:
  enum class Kind { Missing, File, Folder, Other };

  virtual ~RootFiles() = default;
  /// The canonical absolute path of `path` (every symlink and `.`/`..` resolved), "" when it does
  /// not exist. Two paths naming the same file give the same string (R5.1/R5.2: read once).
  virtual std::string canonical(const std::string& path) const = 0;
  /// What `path` is (symlinks followed).
  virtual Kind kind(const std::string& path) const = 0;
  /// True when `path` is a file this process may open for reading.
  virtual bool readable(const std::string& path) const = 0;
  /// The whole file. Throws InputError at (path, 0, 0): rule "io" when it cannot be read, "limit"
  /// when it is larger than `maxBytes`.
  virtual std::string read(const std::string& path, uint64_t maxBytes) const = 0;
};

/// The file system (realpath, stat, access, read). One shared instance, stateless.
const RootFiles& diskFiles();

/// Files in memory, keyed by absolute path ("/root/m/Walks.pha"). Folders are implied by the files'
/// paths; there are no symlinks; relative paths are taken from "/"; `..` above "/" stays at "/".
class MemoryFiles final : public RootFiles {
 public:
  /// Adds or replaces a file. `path` is normalised as canonical() does.
  void add(const std::string& path, std::string contents);

  std::string canonical(const std::string& path) const override;
  Kind kind(const std::string& path) const override;
  bool readable(const std::string& path) const override { return kind(path) == Kind::File; }
  std::string read(const std::string& path, uint64_t maxBytes) const override;

  /// Lexical normalisation: absolute, no empty, `.` or `..` components, no trailing '/'.
  static std::string normalise(const std::string& path);

 private:
  std::map<std::string, std::string> files_;
};

/// Another RootFiles (the disk by default) with the texts of some files replaced: the program
/// editor links the document being edited, saved or not, with everything else read as it is.
/// A replaced file that does not exist in the base exists here (its folder must exist there).
class OverlayFiles final : public RootFiles {
 public:
  explicit OverlayFiles(const RootFiles& base = diskFiles()) : base_(base) {}
  /// Replaces the text of `path` (relative paths are taken from the current folder).
  void set(const std::string& path, std::string contents);
  /// Forgets every replacement.
  void clear() { texts_.clear(); }

  std::string canonical(const std::string& path) const override;
  Kind kind(const std::string& path) const override;
  bool readable(const std::string& path) const override;
  std::string read(const std::string& path, uint64_t maxBytes) const override;

 private:
  /// The key of `path`: its canonical path in the base when it exists there, else its folder's
  /// canonical path and its name.
  std::string key(const std::string& path) const;
  const RootFiles& base_;
  std::map<std::string, std::string> texts_;
};

}  // namespace hanim::pha
