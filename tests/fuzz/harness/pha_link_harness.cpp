#include "pha/blender.h"
#include "pha/linker.h"
#include "pha/loader.h"
#include "pha/root_files.h"
#include "pha/timeline_format.h"
#include "tests/fuzz/harness/harness.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace hanim::fuzz {

std::vector<BundleFile> phaBundle(std::string_view bytes) {
  static constexpr std::string_view marker = "\n==> ";
  std::vector<BundleFile> files;
  std::string_view path = "Main.pha";
  for (;;) {
    const size_t at = bytes.find(marker);
    files.push_back({path, bytes.substr(0, at)});
    if (at == std::string_view::npos) break;
    bytes.remove_prefix(at + marker.size());
    const size_t eol = bytes.find('\n');
    path = bytes.substr(0, eol);
    bytes = eol == std::string_view::npos ? std::string_view() : bytes.substr(eol + 1);
  }
  return files;
}

void phaLink(std::string_view bytes) {
  pha::MemoryFiles mem;
  for (const BundleFile& f : phaBundle(bytes)) mem.add("/fuzz/root/" + std::string(f.path), std::string(f.text));
  pha::LoadOptions lo;
  lo.root = "/fuzz/root";
  lo.files = &mem;
  Diagnostics diags;
  pha::Program program;
  try {
    program = pha::loadProgram("/fuzz/root/Main.pha", lo, diags);
  } catch (const pha::UnreadableInput&) {
    return;  // e.g. "==> Main.pha" replaced the entry by a folder name: a correct answer
  }
  pha::LinkOptions options;
  options.limits.maxClipInstances = 20'000;  // keeps every run fast; the limit code is exercised too
  options.limits.maxDepth = 64;
  std::optional<pha::Timeline> timeline = pha::link(program, options, diags);
  (void)diags.format();
  if (!timeline) return;
  (void)pha::timelineJson(*timeline);
  (void)pha::timelineTable(*timeline);
  // Blend the program on the skeleton of the first clip file that has a valid one (R11.1).
  for (const pha::LoadedClipFile& f : program.clipFiles) {
    if (!f.data) continue;
    try {
      pha::Blender blender(*timeline, f.data->skeleton);
      std::vector<Transform> pose(blender.boneCount());
      const double d = blender.duration();
      for (double u : {0.0, 0.13, 0.5, 0.77, 1.0, 0.3}) blender.modelPose(u * d, pose.data());
    } catch (const std::invalid_argument&) {
      // an invalid skeleton (e.g. a cycle) or a clip the blender refuses: documented
    }
    break;
  }
}

}  // namespace hanim::fuzz
