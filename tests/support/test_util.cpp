#include "tests/support/test_util.h"

#include "core/tool_process.h"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include <zlib.h>

namespace hanim::test {

namespace {
void removeTree(const std::string& p) {
  struct stat st {};
  if (lstat(p.c_str(), &st) != 0) return;
  if (S_ISDIR(st.st_mode)) {
    if (DIR* d = opendir(p.c_str())) {
      while (dirent* e = readdir(d)) {
        const std::string n = e->d_name;
        if (n != "." && n != "..") removeTree(p + "/" + n);
      }
      closedir(d);
    }
    rmdir(p.c_str());
  } else {
    unlink(p.c_str());
  }
}
}  // namespace

TempDir::TempDir() {
  const char* base = std::getenv("TMPDIR");
  std::string t = std::string(base && *base ? base : "/tmp") + "/hanim-test-XXXXXX";
  std::vector<char> buf(t.begin(), t.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed");
  path_ = buf.data();
}

TempDir::~TempDir() {
  if (!std::getenv("HANIM_KEEP_TEMP")) removeTree(path_);
}

RunResult run(const std::vector<std::string>& argv, const std::string& cwd) {
  if (argv.empty()) throw std::invalid_argument("run: no program");
  ProcessOptions o;
  o.workingDirectory = cwd;
  o.maxOutputBytes = size_t(1) << 30;  // tests compare whole outputs
  ProcessResult p = runProcess(argv[0], std::vector<std::string>(argv.begin() + 1, argv.end()), o);
  RunResult r;
  r.exitCode = !p.started ? 127 : p.exitStatus >= 0 ? p.exitStatus : 128 + p.signal;
  r.out = std::move(p.out);
  r.err = std::move(p.err);
  return r;
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream o(path, std::ios::binary);
  o << text;
  if (!o) throw std::runtime_error("cannot write " + path);
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool fileExists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

std::vector<std::string> listDir(const std::string& dir) {
  std::vector<std::string> r;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n != "." && n != "..") r.push_back(n);
    }
    closedir(d);
  }
  std::sort(r.begin(), r.end());
  return r;
}

std::string sharedDir() {
  const char* env = std::getenv("HANIM_SHARED_DIR");
  std::string d = env && *env ? env : HANIM_SHARED_DIR;
  return fileExists(d + "/corpus") ? d : std::string();
}

std::string corpusFile(const std::string& relative) {
  const std::string d = sharedDir();
  if (d.empty()) return {};
  const std::string p = d + "/corpus/" + relative;
  return fileExists(p) ? p : std::string();
}

std::string gzipZeros(uint64_t size) {
  z_stream z{};
  if (deflateInit2(&z, 9, Z_DEFLATED, 16 + MAX_WBITS, 9, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("gzipZeros: deflateInit2");
  std::string out, zeros(1 << 20, '\0');
  char buf[1 << 16];
  uint64_t done = 0;
  int flush = Z_NO_FLUSH;
  while (flush != Z_FINISH) {
    const size_t n = size_t(std::min<uint64_t>(zeros.size(), size - done));
    done += n;
    z.next_in = reinterpret_cast<Bytef*>(zeros.data());
    z.avail_in = uInt(n);
    flush = done == size ? Z_FINISH : Z_NO_FLUSH;
    do {
      z.next_out = reinterpret_cast<Bytef*>(buf);
      z.avail_out = sizeof buf;
      deflate(&z, flush);
      out.append(buf, sizeof buf - z.avail_out);
    } while (z.avail_out == 0);
  }
  deflateEnd(&z);
  return out;
}

}  // namespace hanim::test
