#include "viewer/file_watcher.h"

#include <sys/stat.h>

namespace hanim::viewer {

FileWatcher::Stamp FileWatcher::stampOf(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  return {int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec, int64_t(st.st_size)};
}

void FileWatcher::watch(const std::vector<std::string>& files) {
  files_ = files;
  stamps_.clear();
  for (const std::string& f : files_) stamps_.push_back(stampOf(f));
}

bool FileWatcher::changed() {
  bool any = false;
  for (size_t i = 0; i < files_.size(); ++i) {
    const Stamp s = stampOf(files_[i]);
    if (!(s == stamps_[i])) {
      stamps_[i] = s;
      any = true;
    }
  }
  return any;
}

}  // namespace hanim::viewer
