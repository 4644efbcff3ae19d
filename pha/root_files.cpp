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

std::string OverlayFiles::keyOf(const std::string& path) const {
  if (std::string c = base_.canonical(path); !c.empty()) return c;
  // not in base: the canonical path of the nearest existing folder above, the rest appended
  std::string head = path, rest;
  while (!head.empty()) {
    const size_t slash = head.find_last_of('/');
    const std::string name = slash == std::string::npos ? head : head.substr(slash + 1);
    rest = rest.empty() ? name : name + "/" + rest;
    head = slash == std::string::npos ? std::string() : head.substr(0, slash);
    if (slash == 0) head = "/";
    if (head.empty()) break;
    if (std::string c = base_.canonical(head); !c.empty()) return MemoryFiles::normalise(c + "/" + rest);
    if (head == "/") break;
  }
  const std::string here = base_.canonical(".");
  return MemoryFiles::normalise((path.empty() || path[0] != '/' ? here + "/" : std::string()) + rest);
}

void OverlayFiles::replace(const std::string& path, std::string text) {
  overlay_[keyOf(path)] = Text{std::move(text), nextTextVersion()};
}

bool OverlayFiles::restore(const std::string& path) { return overlay_.erase(keyOf(path)) != 0; }

std::string OverlayFiles::canonical(const std::string& path) const {
  if (std::string c = base_.canonical(path); !c.empty()) return c;
  const std::string key = keyOf(path);
  return overlay_.count(key) ? key : std::string();
}

RootFiles::Kind OverlayFiles::kind(const std::string& path) const {
  return overlay_.count(keyOf(path)) ? Kind::File : base_.kind(path);
}

bool OverlayFiles::readable(const std::string& path) const {
  return overlay_.count(keyOf(path)) != 0 || base_.readable(path);
}

std::string OverlayFiles::read(const std::string& path, uint64_t maxBytes) const {
  auto it = overlay_.find(keyOf(path));
  if (it == overlay_.end()) return base_.read(path, maxBytes);
  if (uint64_t(it->second.contents.size()) > maxBytes)
    throw InputError(path, 0, 0, "file is larger than the limit of " + std::to_string(maxBytes) + " bytes", "limit");
  return it->second.contents;
}

std::string OverlayFiles::version(const std::string& path) const {
  auto it = overlay_.find(keyOf(path));
  return it == overlay_.end() ? base_.version(path) : "overlay:" + std::to_string(it->second.version);
}

}  // namespace hanim::pha
