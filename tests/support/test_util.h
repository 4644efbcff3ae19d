// Helpers shared by the test suites.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hanim::test {

/// A fresh temporary folder, removed (with its contents) when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

struct RunResult {
  int exitCode = -1;  ///< exit status, or 128 + signal
  std::string out, err;
};

/// Runs a program (argv[0] looked up in PATH) with no shell, capturing stdout and stderr.
RunResult run(const std::vector<std::string>& argv, const std::string& cwd = {});

void writeText(const std::string& path, const std::string& text);
std::string readText(const std::string& path);
bool fileExists(const std::string& path);
std::vector<std::string> listDir(const std::string& dir);

/// `size` zero bytes as one gzip member, deflated in pieces (never held inflated in memory): about
/// 1 KiB per MiB.
std::string gzipZeros(uint64_t size);

/// ../shared (corpus, data) or "" if it is missing.
std::string sharedDir();
/// A corpus file's path, or "" when the corpus is not there (callers GTEST_SKIP).
std::string corpusFile(const std::string& relative);

}  // namespace hanim::test
