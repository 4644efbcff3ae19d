#include "core/xml_document.h"
#include "pha/parser.h"
#include "tests/fuzz/harness/harness.h"

namespace hanim::fuzz {

void phaParser(std::string_view text) {
  XmlLimits limits;
  limits.maxFileBytes = 1 << 20;
  try {
    const XmlDocument doc = XmlDocument::parseMemory(text, "fuzz.pha", limits);
    Diagnostics diags;
    (void)pha::parseModule(doc, "fuzz", diags);
  } catch (const InputError&) {
  }
  // the number grammars of D4.8 on the raw bytes too
  (void)pha::parseDouble(text.substr(0, 64));
  (void)pha::parseCount(text.substr(0, 64));
}

}  // namespace hanim::fuzz
