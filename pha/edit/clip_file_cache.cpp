#include "pha/edit/clip_file_cache.h"

#include <sys/stat.h>

#include <map>
#include <memory>
#include <tuple>

namespace hanim::pha::edit {

X3dClipLoader cachingClipLoader(X3dClipLoader convert) {
  using Key = std::tuple<std::string, long long, long long, long long>;  // path, size, mtime s, ns
  auto cache = std::make_shared<std::map<Key, std::shared_ptr<const SkeletonFile>>>();
  return [cache, convert = std::move(convert)](const std::string& path) -> SkeletonFile {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return convert(path);  // the converter says what is wrong
    const Key k{path, (long long)st.st_size, (long long)st.st_mtim.tv_sec, (long long)st.st_mtim.tv_nsec};
    if (auto it = cache->find(k); it != cache->end()) return *it->second;
    auto made = std::make_shared<const SkeletonFile>(convert(path));
    for (auto it = cache->begin(); it != cache->end();)  // an older state of the same file
      it = std::get<0>(it->first) == path ? cache->erase(it) : std::next(it);
    cache->emplace(k, made);
    return *made;
  };
}

}  // namespace hanim::pha::edit
