#include "pha/clip_file_cache.h"

namespace hanim::pha {

std::shared_ptr<const SkeletonFile> ClipFileCache::find(const std::string& real, const std::string& version) {
  auto it = files_.find(real);
  if (version.empty() || it == files_.end() || it->second.version != version) {
    ++misses_;
    return nullptr;
  }
  ++hits_;
  return it->second.data;
}

void ClipFileCache::keep(const std::string& real, const std::string& version,
                         std::shared_ptr<const SkeletonFile> data) {
  if (version.empty() || !data) return;
  files_[real] = Kept{version, std::move(data)};
}

}  // namespace hanim::pha
