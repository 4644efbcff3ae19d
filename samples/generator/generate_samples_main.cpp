// hanim-sample-gen OUTDIR: writes every sample file below OUTDIR (normally samples/), all or
// nothing (core/atomic_file.h). Output is byte-identical on every run.
#include "core/atomic_file.h"
#include "samples/generator/sample_set.h"

#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>

int main(int argc, char** argv) {
  if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::printf(
        "usage: hanim-sample-gen OUTDIR\n"
        "Writes the sample humanoids (OUTDIR/humanoids), the clip library and PHA programs\n"
        "(OUTDIR/programs). Existing files are replaced; run it on samples/ to regenerate.\n");
    return 0;
  }
  if (argc == 2 && std::strcmp(argv[1], "--version") == 0) {
    std::printf("hanim-sample-gen 0.1.0\n");
    return 0;
  }
  if (argc != 2 || argv[1][0] == '-') {
    std::fprintf(stderr, "usage: hanim-sample-gen OUTDIR (see --help)\n");
    return 2;
  }
  try {
    const std::filesystem::path out = argv[1];
    const auto files = hanim::samples::generateSamples();
    hanim::OutputSet set(true);
    for (const auto& f : files) {
      const std::filesystem::path p = out / f.path;
      std::filesystem::create_directories(p.parent_path());
      set.add(p.string(), f.content);
    }
    set.commit();
    std::printf("hanim-sample-gen: wrote %zu files to %s\n", files.size(), out.string().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hanim-sample-gen: error: %s\n", e.what());
    return 1;
  }
}
