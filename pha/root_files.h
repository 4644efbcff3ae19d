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

/// Another RootFiles (the disk by default) with the texts of some files replaced: the program
/// editor links the document being edited, saved or not, with everything else read as it is.
/// A replaced file that does not exist in the base exists here (its folder must exist there).
/// Every set() gives the file a new version (a number unique in the process); the other files
/// have the base's versions. `base` is not owned and must outlive this.
class OverlayFiles final : public RootFiles {
 public:
  explicit OverlayFiles(const RootFiles& base = diskFiles()) : base_(base) {}
  /// Replaces the text of `path` (relative paths are taken from the current folder). Throws
  /// InputError (rule "io") when its folder does not exist in the base.
  void set(const std::string& path, std::string contents);
  /// Reads `path` from the base again; false when it was not replaced.
  bool restore(const std::string& path);
  /// Forgets every replacement.
  void clear() { texts_.clear(); }
  /// Whether `path` is replaced.
  bool replaced(const std::string& path) const;
  /// How many files are replaced.
  size_t size() const { return texts_.size(); }

  std::string canonical(const std::string& path) const override;
  Kind kind(const std::string& path) const override;
  bool readable(const std::string& path) const override;
  std::string read(const std::string& path, uint64_t maxBytes) const override;
  std::string version(const std::string& path) const override;

 private:
  struct Text {
    std::string contents;
    uint64_t version = 0;
  };
  /// The key of `path`: its canonical path in the base when it exists there, else its folder's
  /// canonical path and its name.
  std::string key(const std::string& path) const;
  /// The replaced text of `path`, or null.
  const Text* find(const std::string& path) const;
  const RootFiles& base_;
  std::map<std::string, Text> texts_;
};

}  // namespace hanim::pha
