#include "converters/x3d2ogre/conversion.h"
#include "tests/fuzz/harness/harness.h"

#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace hanim::fuzz {

namespace {

// The converter reads a path (Inline and ExternProto URLs are relative to it), so each input is
// written to one file in a private temporary folder (on tmpfs when TMPDIR points there).
const std::string& inputPath() {
  static const std::string path = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string dir = std::string(tmp && *tmp ? tmp : "/tmp") + "/hanim-fuzz-XXXXXX";
    if (!::mkdtemp(dir.data())) throw std::runtime_error("mkdtemp failed");
    return dir + "/input.x3d";
  }();
  static const bool cleanup = [] {
    // leave nothing behind in TMPDIR when the fuzzer or the replay test exits normally
    std::atexit([] {
      ::unlink(path.c_str());
      ::rmdir(path.substr(0, path.rfind('/')).c_str());
    });
    return true;
  }();
  (void)cleanup;
  return path;
}

}  // namespace

void x3dConvert(std::string_view bytes) {
  const std::string& path = inputPath();
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
  }
  x3d::ConvertOptions options;
  options.load.limits.maxFileBytes = 1 << 20;
  options.load.loadInlines = false;  // an Inline of input.x3d itself would only repeat the work
  // Robustness, not capacity: small expansion limits keep every run well under the 10 s timeout
  // (the defaults allow ~1M boxes, several seconds under ASan).
  options.load.expansion.maxNodes = 100'000;
  options.load.expansion.maxVertices = 500'000;
  Diagnostics diags;
  try {
    const x3d::Conversion c = x3d::convertX3d(path, options, diags);
    (void)c.summary.clips.size();
  } catch (const InputError&) {
  }
  (void)diags.format();
}

}  // namespace hanim::fuzz
