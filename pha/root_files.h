// Where the PHA loader reads ROOT from (pha-spec §4 R4.4/R4.5, D4.5): the file system, a set of
// files held in memory (the fuzz target, tests), or the file system with some files' texts
// replaced (an editor's unsaved documents). The loader asks only these questions, so confinement
// to ROOT (D4.5) works the same way for all of them.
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
  /// A text that changes whenever the contents of `path` may have changed (so a file read before
  /// with the same version need not be read again, pha/clip_file_cache.h); "" when there is no such
  /// text (the file is always read again). The default is "".
  virtual std::string version(const std::string& path) const {
    (void)path;
    return {};
  }
};

/// The file system (realpath, stat, access, read). One shared instance, stateless. Its version()
/// is the file's device, inode, size and modification time (nanoseconds).
const RootFiles& diskFiles();

/// Files in memory, keyed by absolute path ("/root/m/Walks.pha"). Folders are implied by the files'
/// paths; there are no symlinks; relative paths are taken from "/"; `..` above "/" stays at "/".
/// Every add() gives the file a new version (a number unique in the process).
class MemoryFiles final : public RootFiles {
 public:
  /// Adds or replaces a file. `path` is normalised as canonical() does.
  void add(const std::string& path, std::string contents);

  std::string canonical(const std::string& path) const override;
  Kind kind(const std::string& path) const override;
  bool readable(const std::string& path) const override { return kind(path) == Kind::File; }
  std::string read(const std::string& path, uint64_t maxBytes) const override;
  std::string version(const std::string& path) const override;

  /// Lexical normalisation: absolute, no empty, `.` or `..` components, no trailing '/'.
  static std::string normalise(const std::string& path);

 private:
  struct Text {
    std::string contents;
    uint64_t version = 0;
  };
  std::map<std::string, Text> files_;
};

/// The files of `base` (the file system unless told) with the texts of some files replaced: an
/// editor's unsaved documents over what is on disk. A replaced file is a readable file whatever
/// `base` says of its path, so a document not yet saved (or saved elsewhere) can be loaded and
/// included; every other path is answered by `base`. Paths are keyed by `base`'s canonical path
/// when it has one, else by the canonical path of the nearest folder above that exists with the
/// rest appended (relative paths from the working folder). Every replace() gives the file a new
/// version (a number unique in the process). `base` is not owned and must outlive this.
class OverlayFiles final : public RootFiles {
 public:
  explicit OverlayFiles(const RootFiles& base = diskFiles()) : base_(base) {}

  /// Reads `path` as `text` from now on.
  void replace(const std::string& path, std::string text);
  /// Reads `path` from `base` again; false when it was not replaced.
  bool restore(const std::string& path);
  /// Whether `path` is replaced.
  bool replaced(const std::string& path) const { return overlay_.count(keyOf(path)) != 0; }
  size_t size() const { return overlay_.size(); }

  std::string canonical(const std::string& path) const override;
  Kind kind(const std::string& path) const override;
  bool readable(const std::string& path) const override;
  std::string read(const std::string& path, uint64_t maxBytes) const override;
  std::string version(const std::string& path) const override;

 private:
  std::string keyOf(const std::string& path) const;
  const RootFiles& base_;
  struct Text {
    std::string contents;
    uint64_t version = 0;
  };
  std::map<std::string, Text> overlay_;
};

}  // namespace hanim::pha
