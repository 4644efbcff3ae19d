#include "converters/validator/fix.h"
#include "converters/x3d/humanoid.h"
#include "converters/x3d/scene.h"
#include "converters/x3d/scene_input.h"
#include "tests/fuzz/harness/fuzz_limits.h"
#include "tests/fuzz/harness/harness.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace hanim::fuzz {

namespace {

x3d::LoadOptions options() {
  x3d::LoadOptions lo;
  lo.limits.maxFileBytes = 1 << 20;
  lo.loadInlines = false;
  lo.resolveExternProtos = false;
  lo.expansion = fuzzExpansionLimits();  // robustness, not capacity (fuzz_limits.h)
  return lo;
}

/// Loads `text` as a scene and does what the tools do with it: the H-Anim view, every transform
/// field parsed, and hanim-validate --fix, whose output must load again.
void readScene(std::string_view text, const char* name) {
  const x3d::LoadOptions lo = options();
  std::unique_ptr<x3d::Scene> scene;
  try {
    scene = x3d::Scene::loadMemory(text, name, lo);
  } catch (const InputError&) {
    return;
  }
  Diagnostics d;
  try {
    (void)x3d::findHumanoids(*scene, d);
  } catch (const InputError&) {
  }
  for (const x3d::Node* n : scene->allNodes()) try {
      (void)x3d::readTransformFields(*n);
    } catch (const InputError&) {
    }
  validate::FixResult fix;
  try {
    fix = validate::fixScene(*scene);
  } catch (const InputError&) {
    return;
  }
  if (fix.text == scene->document.text()) return;
  // The fix only replaces names with names: what loaded before loads after.
  try {
    (void)x3d::Scene::loadMemory(fix.text, name, lo);
  } catch (const InputError& e) {
    if (e.diagnostic.rule == "vrml" || e.diagnostic.rule == "xml") {
      std::fprintf(stderr, "the fixed text no longer parses: %s\n", e.diagnostic.format().c_str());
      std::abort();
    }
  }
}

}  // namespace

void vrmlReader(std::string_view bytes) {
  // The ClassicVRML / VRML97 reader: a text without a header gets an X3D 4 one, so the runs go to
  // the reader and not to the format check.
  if (!bytes.empty() && bytes[0] == '#') return readScene(bytes, "fuzz.x3dv");
  readScene("#X3D V4.0 utf8\n" + std::string(bytes), "fuzz.x3dv");
}

void gzipInput(std::string_view bytes) {
  // gzip input by content: the inflater with its limit, then the encoding detection and a reader.
  readScene(bytes, "fuzz.wrl.gz");
}

}  // namespace hanim::fuzz
