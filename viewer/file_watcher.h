// Live reload support: polls modification times and sizes of a set of files (the viewer asks
// once per second). Polling needs no inotify and sees edits through editors that replace files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hanim::viewer {

class FileWatcher {
 public:
  /// Starts watching `files` (their state now is the baseline). A file that does not exist is
  /// watched too: its appearance counts as a change.
  void watch(const std::vector<std::string>& files);
  /// True when any watched file's mtime or size differs from the baseline; the baseline is then
  /// updated, so one edit is reported once.
  bool changed();
  const std::vector<std::string>& files() const { return files_; }

 private:
  struct Stamp {
    int64_t mtimeNs = -1;  // -1 = missing
    int64_t size = -1;
    bool operator==(const Stamp& o) const { return mtimeNs == o.mtimeNs && size == o.size; }
  };
  static Stamp stampOf(const std::string& path);
  std::vector<std::string> files_;
  std::vector<Stamp> stamps_;
};

}  // namespace hanim::viewer
