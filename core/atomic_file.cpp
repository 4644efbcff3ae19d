#include "core/atomic_file.h"

#include "core/output_policy.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace hanim {

namespace {

std::string dirOf(const std::string& path) {
  const size_t s = path.find_last_of('/');
  return s == std::string::npos ? "." : (s == 0 ? "/" : path.substr(0, s));
}

// Fault-injection for the kill test (tests/core/kill_test.cpp, docs/reliability.md): with
// HANIM_TEST_WRITE_STALL_US=N, outputs are written in 64 KiB pieces with an N µs pause after each,
// and the pause is repeated between the renames of a set, so a test can SIGKILL a run while it is
// writing or committing. Unset (always, outside tests): one write per file, no pause.
unsigned stallMicros() {
  static const unsigned us = [] {
    const char* e = std::getenv("HANIM_TEST_WRITE_STALL_US");
    return e ? unsigned(std::strtoul(e, nullptr, 10)) : 0u;
  }();
  return us;
}

std::string stageTemporary(const std::string& path, std::string_view content) {
  std::string tmpl = path + ".tmp-XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  const int fd = mkstemp(buf.data());
  if (fd < 0) throw std::runtime_error(path + ": cannot create output: " + std::strerror(errno));
  const std::string tmp(buf.data());
  const char* p = content.data();
  size_t left = content.size();
  const unsigned stall = stallMicros();
  while (left > 0) {
    const ssize_t w = ::write(fd, p, stall ? std::min<size_t>(left, 64 << 10) : left);
    if (w < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error(path + ": write failed: " + std::strerror(e));
    }
    p += w;
    left -= size_t(w);
    if (stall) ::usleep(stall);
  }
  if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) {
    const int e = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    throw std::runtime_error(path + ": cannot finish output: " + std::strerror(e));
  }
  ::close(fd);
  return tmp;
}

void syncDir(const std::string& path) {
  const int d = ::open(dirOf(path).c_str(), O_RDONLY | O_DIRECTORY);
  if (d >= 0) {
    ::fsync(d);
    ::close(d);
  }
}

bool exists(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0;
}

}  // namespace

void writeFileAtomic(const std::string& path, std::string_view content, bool overwrite) {
  OutputSet set(overwrite);
  set.add(path, content);
  set.commit();
}

OutputSet::~OutputSet() {
  if (!committed_)
    for (const std::string& t : temps_) ::unlink(t.c_str());
}

void OutputSet::add(const std::string& path, std::string_view content) {
  if (committed_) throw std::logic_error("OutputSet already committed");
  if (!overwrite_ && exists(path)) throw OutputError(path, 0, 0, kOutputExists, "io.exists");
  for (const std::string& f : finals_)
    if (f == path) throw std::runtime_error(path + ": written twice by one run");
  temps_.push_back(stageTemporary(path, content));
  finals_.push_back(path);
}

void OutputSet::commit() {
  for (size_t i = 0; i < temps_.size(); ++i) {
    if (!overwrite_ && exists(finals_[i])) throw OutputError(finals_[i], 0, 0, kOutputExists, "io.exists");
  }
  for (size_t i = 0; i < temps_.size(); ++i) {
    if (std::rename(temps_[i].c_str(), finals_[i].c_str()) != 0)
      throw std::runtime_error(finals_[i] + ": cannot move output into place: " + std::strerror(errno));
    syncDir(finals_[i]);
    if (stallMicros() && i + 1 < temps_.size()) ::usleep(stallMicros());
  }
  committed_ = true;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read file: " + std::strerror(errno));
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace hanim
