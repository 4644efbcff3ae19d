#include "converters/validator/validator.h"
#include "converters/x3d/scene.h"
#include "core/xml_document.h"
#include "tests/fuzz/harness/fuzz_limits.h"
#include "tests/fuzz/harness/harness.h"

namespace hanim::fuzz {

void validator(std::string_view bytes) {
  x3d::LoadOptions lo;
  lo.limits.maxFileBytes = 1 << 20;
  lo.loadInlines = false;
  lo.resolveExternProtos = false;
  lo.expansion = fuzzExpansionLimits();  // robustness, not capacity (fuzz_limits.h)
  try {
    const auto scene = x3d::Scene::loadMemory(bytes, "fuzz.x3d", lo);
    const validate::FileReport r = validate::validateScene(*scene);
    (void)validate::formatText({r});
    (void)validate::formatJson({r});
  } catch (const InputError&) {
  }
  try {
    const XmlDocument doc = XmlDocument::parseMemory(bytes, "fuzz.skeleton.xml", lo.limits);
    const validate::FileReport r = validate::validateSkeletonDocument(doc, "fuzz.skeleton.xml");
    (void)validate::formatText({r});
  } catch (const InputError&) {
  }
}

}  // namespace hanim::fuzz
