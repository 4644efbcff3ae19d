// Clip files kept from one load to the next: an editor loads and links its program again after
// every edit, and most edits change no clip file. With a cache in LoadOptions::clipCache the loader
// reads (or converts) a clip file only when it was not read before at its current version
// (RootFiles::version: for the disk its inode, size and modification time), and gives the same
// shared SkeletonFile otherwise, so the clips keep their addresses and a BoundClipCache
// (pha/clip_cache.h) keeps their bindings too.
#pragma once

#include "core/ogre_xml.h"

#include <map>
#include <memory>
#include <string>

namespace hanim::pha {

class ClipFileCache {
 public:
  /// The file kept for the canonical path `real` when it was kept at `version`; null otherwise
  /// (and always for an empty version). Counts a hit or a miss.
  std::shared_ptr<const SkeletonFile> find(const std::string& real, const std::string& version);
  /// Keeps `data` as the file `real` at `version` (replacing what was kept for `real`); an empty
  /// version keeps nothing.
  void keep(const std::string& real, const std::string& version, std::shared_ptr<const SkeletonFile> data);
  /// Forgets every file.
  void clear() { files_.clear(); }
  size_t size() const { return files_.size(); }
  /// find() calls that gave a file / that did not, since construction.
  size_t hits() const { return hits_; }
  size_t misses() const { return misses_; }

 private:
  struct Kept {
    std::string version;
    std::shared_ptr<const SkeletonFile> data;
  };
  std::map<std::string, Kept> files_;
  size_t hits_ = 0, misses_ = 0;
};

}  // namespace hanim::pha
