// libFuzzer target: see tests/fuzz/harness/harness.h (hanim::fuzz::phaEdit).
#include "tests/fuzz/harness/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  hanim::fuzz::phaEdit(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
