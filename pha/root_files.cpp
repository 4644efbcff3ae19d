#include "pha/root_files.h"

#include "core/diagnostics.h"
#include "core/xml_document.h"

#include <sys/stat.h>
#include <unistd.h>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace hanim::pha {

namespace {

class DiskFiles final : public RootFiles {
 public:
  std::string canonical(const std::string& path) const override {
    char buf[PATH_MAX];
    if (!::realpath(path.c_str(), buf)) return {};
    return buf;
  }
  Kind kind(const std::string& path) const override {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0) return Kind::Missing;
    if (S_ISREG(st.st_mode)) return Kind::File;
    if (S_ISDIR(st.st_mode)) return Kind::Folder;
    return Kind::Other;
  }
  bool readable(const std::string& path) const override {
    return kind(path) == Kind::File && ::access(path.c_str(), R_OK) == 0;
  }
  std::string read(const std::string& path, uint64_t maxBytes) const override { return readInputFile(path, maxBytes); }
  std::string version(const std::string& path) const override {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return {};
    return std::to_string(uint64_t(st.st_dev)) + ":" + std::to_string(uint64_t(st.st_ino)) + ":" +
           std::to_string(uint64_t(st.st_size)) + ":" + std::to_string(int64_t(st.st_mtim.tv_sec)) + "." +
           std::to_string(int64_t(st.st_mtim.tv_nsec));
  }
};

// The versions of texts held in memory: unique in the process, so two MemoryFiles (or an
// OverlayFiles) with the same path never give the same version to different texts.
uint64_t nextTextVersion() {
  static std::atomic<uint64_t> counter{0};
  return ++counter;
}

}  // namespace

const RootFiles& diskFiles() {
  static const DiskFiles disk;
  return disk;
}

std::string MemoryFiles::normalise(const std::string& path) {
  std::vector<std::string> parts;
  size_t i = 0;
  while (i <= path.size()) {
    size_t j = path.find('/', i);
    if (j == std::string::npos) j = path.size();
    const std::string part = path.substr(i, j - i);
    if (part == "..") {
      if (!parts.empty()) parts.pop_back();
    } else if (!part.empty() && part != ".") {
      parts.push_back(part);
    }
    i = j + 1;
  }
  std::string r;
  for (const std::string& p : parts) r += "/" + p;
  return r.empty() ? "/" : r;
}

void MemoryFiles::add(const std::string& path, std::string contents) {
  files_[normalise(path)] = Text{std::move(contents), nextTextVersion()};
}

std::string MemoryFiles::version(const std::string& path) const {
  auto it = files_.find(normalise(path));
  return it == files_.end() ? std::string() : "memory:" + std::to_string(it->second.version);
}

RootFiles::Kind MemoryFiles::kind(const std::string& path) const {
  const std::string p = normalise(path);
  if (files_.count(p)) return Kind::File;
  // A folder exists when some file lies under it; "/" always exists.
  if (p == "/") return Kind::Folder;
  const std::string prefix = p + "/";
  auto it = files_.lower_bound(prefix);
  return it != files_.end() && it->first.compare(0, prefix.size(), prefix) == 0 ? Kind::Folder : Kind::Missing;
}

std::string MemoryFiles::canonical(const std::string& path) const {
  return kind(path) == Kind::Missing ? std::string() : normalise(path);
}

std::string MemoryFiles::read(const std::string& path, uint64_t maxBytes) const {
  auto it = files_.find(normalise(path));
  if (it == files_.end()) throw InputError(path, 0, 0, std::string("cannot read file: ") + std::strerror(ENOENT), "io");
  if (uint64_t(it->second.contents.size()) > maxBytes)
    throw InputError(path, 0, 0, "file is larger than the limit of " + std::to_string(maxBytes) + " bytes", "limit");
  return it->second.contents;
}

std::string OverlayFiles::key(const std::string& path) const {
  if (std::string c = base_.canonical(path); !c.empty()) return c;
  const size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string f = base_.canonical(folder);
  if (f.empty() || name.empty() || name == "." || name == "..") return {};
  return (f == "/" ? "" : f) + "/" + name;
}

const OverlayFiles::Text* OverlayFiles::find(const std::string& path) const {
  const std::string k = key(path);
  if (k.empty()) return nullptr;
  auto it = texts_.find(k);
  return it == texts_.end() ? nullptr : &it->second;
}

void OverlayFiles::set(const std::string& path, std::string contents) {
  const std::string k = key(path);
  if (k.empty()) throw InputError(path, 0, 0, "its folder does not exist", "io");
  texts_[k] = Text{std::move(contents), nextTextVersion()};
}

bool OverlayFiles::restore(const std::string& path) {
  const std::string k = key(path);
  return !k.empty() && texts_.erase(k) != 0;
}

bool OverlayFiles::replaced(const std::string& path) const { return find(path) != nullptr; }

std::string OverlayFiles::canonical(const std::string& path) const {
  return find(path) ? key(path) : base_.canonical(path);
}

RootFiles::Kind OverlayFiles::kind(const std::string& path) const { return find(path) ? Kind::File : base_.kind(path); }

bool OverlayFiles::readable(const std::string& path) const { return find(path) || base_.readable(path); }

std::string OverlayFiles::read(const std::string& path, uint64_t maxBytes) const {
  const Text* t = find(path);
  if (!t) return base_.read(path, maxBytes);
  if (uint64_t(t->contents.size()) > maxBytes)
    throw InputError(path, 0, 0, "file is larger than the limit of " + std::to_string(maxBytes) + " bytes", "limit");
  return t->contents;
}

std::string OverlayFiles::version(const std::string& path) const {
  const Text* t = find(path);
  return t ? "overlay:" + std::to_string(t->version) : base_.version(path);
}

}  // namespace hanim::pha
