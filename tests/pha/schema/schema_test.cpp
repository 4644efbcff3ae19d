// pha-spec R10.15: the schema (pha/schema/pha.rng) accepts exactly what the parser accepts, on
// every PHA program of the source tree, and the language-2 programs written for it.

#include "core/xml_document.h"
#include "pha/parser.h"
#include "tests/pha/schema/relaxng_validator.h"
#include "tests/pha/schema/structural_fault.h"
#include "tests/pha/schema/test_programs.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace hanim::pha::test {
namespace {

const std::string kLanguage2Dir = "tests/pha/programs/lang2/";
const std::string kSchemaProgramsDir = "tests/pha/programs/lang2/schema";
const std::string kGuideProgramsDir = "tests/pha/programs/lang2/guide";

SchemaVerdict validateFile(const std::string& relative) {
  const XmlDocument doc = XmlDocument::parseFile(sourcePath(relative));
  return validateWithSchema(doc.get());
}

TEST(PhaSchema, CompilesAsRelaxNg) {
  const SchemaVerdict v = validateFile("samples/programs/Walks.pha");
  EXPECT_TRUE(v.valid) << v.text();
}

// R10.15 both directions: the parser finds no error -> the schema accepts; the parser finds a
// structural fault (isStructuralFault) -> the schema rejects. Other errors are not judged.
TEST(PhaSchema, AgreesWithTheParserOnEveryCommittedProgramR10_15) {
  const std::vector<std::string> programs = committedPhaPrograms();
  size_t judged = 0, samples = 0, samplesJudged = 0;
  for (const std::string& relative : programs) {
    const bool isSample = relative.rfind("samples/", 0) == 0;
    samples += isSample;
    std::optional<XmlDocument> doc;
    try {
      doc = XmlDocument::parseFile(sourcePath(relative));
    } catch (const InputError& e) {
      ADD_FAILURE() << relative << " is not well-formed XML: " << e.diagnostic.format();
      continue;
    }
    Diagnostics diags;
    parseModule(*doc, std::filesystem::path(relative).stem().string(), diags);
    const SchemaVerdict verdict = validateWithSchema(doc->get());
    const Diagnostic* structural = nullptr;
    for (const Diagnostic& d : diags.items)
      if (d.severity == Severity::Error && !structural && isStructuralFault(d)) structural = &d;
    if (!diags.hasErrors()) {
      EXPECT_TRUE(verdict.valid) << relative << ": the parser accepts it, the schema rejects it:\n" << verdict.text();
    } else if (structural) {
      EXPECT_FALSE(verdict.valid) << relative << ": the parser reports a structural fault the schema accepts:\n  "
                                  << structural->format();
    } else {
      continue;  // only non-structural errors: not the schema's to judge
    }
    ++judged;
    samplesJudged += isSample;
  }
  EXPECT_GT(samples, 0u) << "no program under samples/";
  EXPECT_EQ(samplesJudged, samples) << "every sample program is valid, so every one is judged";
  EXPECT_GE(judged, samples);
}

TEST(PhaSchema, AcceptsEveryValidLanguage2ProgramR10_15) {
  const std::vector<std::string> programs = programsIn(kSchemaProgramsDir, "valid-");
  EXPECT_GE(programs.size(), 10u) << "the valid programs of " << kSchemaProgramsDir;
  for (const std::string& relative : programs) {
    const SchemaVerdict v = validateFile(relative);
    EXPECT_TRUE(v.valid) << relative << ":\n" << v.text();
  }
}

TEST(PhaSchema, RejectsEveryInvalidLanguage2ProgramR10_15) {
  const std::vector<std::string> programs = programsIn(kSchemaProgramsDir, "invalid-");
  EXPECT_GE(programs.size(), 10u) << "the invalid programs of " << kSchemaProgramsDir;
  for (const std::string& relative : programs) EXPECT_FALSE(validateFile(relative).valid) << relative;
}

// The guide's programs (docs/pha-language.md) fail, where they fail, for reasons of names, values
// or time: their structure is valid.
TEST(PhaSchema, AcceptsEveryGuideProgramR10_15) {
  const std::vector<std::string> programs = programsIn(kGuideProgramsDir);
  EXPECT_GE(programs.size(), 10u) << "the programs of " << kGuideProgramsDir;
  for (const std::string& relative : programs) {
    const SchemaVerdict v = validateFile(relative);
    EXPECT_TRUE(v.valid) << relative << ":\n" << v.text();
  }
}

}  // namespace
}  // namespace hanim::pha::test
