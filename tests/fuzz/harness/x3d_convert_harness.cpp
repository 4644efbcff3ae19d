#include "converters/x3d2ogre/conversion.h"
#include "tests/fuzz/harness/harness.h"

#include "core/process_temp_dir.h"
#include "tests/fuzz/harness/fuzz_limits.h"

#include <filesystem>
#include <string>

namespace hanim::fuzz {

namespace {

/// A private empty folder (textures are confined to it, so none is found): inside the process's
/// temporary folder (core/process_temp_dir.h), removed with it at exit.
const std::string& emptyFolder() {
  static const std::string dir = [] {
    const std::string d = processTempDir() + "/empty";
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

void x3dConvert(std::string_view bytes) {
  x3d::ConvertOptions options;
  options.load.limits.maxFileBytes = 1 << 20;
  // From memory, under a short name (no file to write per run, no heap copies of a long path in
  // every diagnostic place); nothing outside the text is read: no Inline, no ExternProto file, and
  // textures only inside an empty folder.
  options.load.loadInlines = false;
  options.load.resolveExternProtos = false;
  options.load.confineTo = emptyFolder();
  options.load.expansion = fuzzExpansionLimits();
  // The conversion walks the expanded tree several times (joints, shapes, skin, the normalised
  // view), each visit costing microseconds under ASan: a scene of USEd groups at 20,000 nodes took
  // 1.8 s a run, and a campaign's corpus fills with such scenes.
  options.load.expansion.maxNodes = 2'000;
  Diagnostics diags;
  try {
    const x3d::Conversion c = x3d::convertX3dText(bytes, "f.x3d", options, diags);
    (void)c.summary.clips.size();
  } catch (const InputError&) {
  }
  (void)diags.format();
}

}  // namespace hanim::fuzz
