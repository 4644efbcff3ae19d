// Quoting input in messages (core/diagnostics.h validUtf8, inputExcerpt): every message and JSON
// report stays valid UTF-8 whatever bytes the input holds. The byte sequences are written out by
// hand from RFC 3629's table of well-formed sequences.
#include "core/diagnostics.h"
#include "core/diagnostics_json.h"

#include <gtest/gtest.h>

namespace hanim {
namespace {

const std::string kReplacement = "\xEF\xBF\xBD";  // U+FFFD

TEST(Utf8, ValidTextIsKeptAndEveryIllFormedByteReplaced) {
  EXPECT_EQ(validUtf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x92\x83"), "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x92\x83");
  EXPECT_EQ(validUtf8("a\xE9z"), "a" + kReplacement + "z");                          // Latin-1 é
  EXPECT_EQ(validUtf8("\xC0\xAF"), kReplacement + kReplacement);                     // overlong '/'
  EXPECT_EQ(validUtf8("\xED\xA0\x80"), kReplacement + kReplacement + kReplacement);  // a surrogate
  EXPECT_EQ(validUtf8("\xF4\x90\x80\x80").size(), 4 * kReplacement.size());          // beyond U+10FFFF
  EXPECT_EQ(validUtf8("x\xE2\x82"), "x" + kReplacement + kReplacement);              // cut at the end
}

TEST(Utf8, AnExcerptIsCutBeforeACharacterThatDoesNotFit) {
  // "0.9" then four three-byte characters: 3 + 12 bytes
  const std::string s = "0.9\xEF\xAF\xAF\xEB\xBB\xBB\xEE\xBE\xBE\xEF\xAF\xAF";
  EXPECT_EQ(inputExcerpt(s, 20), s);
  EXPECT_EQ(inputExcerpt(s, 10), "0.9\xEF\xAF\xAF\xEB\xBB\xBB");  // 3 + 6; the third would end at 12
  EXPECT_EQ(inputExcerpt(s, 5), "0.9");
  EXPECT_EQ(inputExcerpt("ab\xE9"
                         "cd",
                         4),
            "ab" + kReplacement + "c");  // a stray byte counts as one
}

// Found by the validator fuzz target: hanim-validate --format json aborted when a message quoted
// a cut UTF-8 sequence (nlohmann::json refuses to write invalid UTF-8).
TEST(Utf8, DiagnosticJsonIsValidUtf8) {
  Diagnostic d{Severity::Error, "f\xE9.x3d", 3, 4, "not a number near '0.9\xEF\xAF'", "x3d.number", {}, {}};
  const std::string out = diagnosticJson(d).dump();
  EXPECT_NE(out.find("f" + kReplacement + ".x3d"), std::string::npos) << out;
  EXPECT_NE(out.find("0.9" + kReplacement + kReplacement), std::string::npos) << out;
}

}  // namespace
}  // namespace hanim
