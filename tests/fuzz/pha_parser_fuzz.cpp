// libFuzzer target: the PHA parser (pha-spec §4) on arbitrary bytes. Diagnostics and InputErrors
// are correct answers; a crash, leak, hang or other exception is a bug.
#include "core/xml_document.h"
#include "pha/parser.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  hanim::XmlLimits limits;
  limits.maxFileBytes = 1 << 20;
  try {
    const hanim::XmlDocument doc = hanim::XmlDocument::parseMemory(text, "fuzz.pha", limits);
    hanim::Diagnostics diags;
    (void)hanim::pha::parseModule(doc, "fuzz", diags);
  } catch (const hanim::InputError&) {
  }
  // the number grammars of D4.8 on the raw bytes too
  (void)hanim::pha::parseDouble(text.substr(0, 64));
  (void)hanim::pha::parseCount(text.substr(0, 64));
  return 0;
}
