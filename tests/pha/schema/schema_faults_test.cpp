// pha-spec R10.15 on version-1 faults, one per program: a fault of structure is an error of the
// parser that isStructuralFault counts, and the schema rejects the program; a fault of range or
// uniqueness is an error of the parser only, and the schema accepts the program.

#include "core/xml_document.h"
#include "pha/parser.h"
#include "tests/pha/schema/relaxng_validator.h"
#include "tests/pha/schema/structural_fault.h"

#include <gtest/gtest.h>

namespace hanim::pha::test {
namespace {

std::string program(const std::string& procedureBody) {
  return "<?xml version=\"1.0\"?>\n<pha tickLength=\"0.5\">\n  <load src=\"feet.Steps\"/>\n"
         "  <procedure name=\"main\">\n    " +
         procedureBody + "\n  </procedure>\n</pha>\n";
}

const std::string kCall = "<call name=\"left_step\" duration=\"1\"/>";

struct Judged {
  Diagnostics diags;
  SchemaVerdict verdict;
};

Judged judge(const std::string& text) {
  Judged j;
  const XmlDocument doc = XmlDocument::parseMemory(text, "fault.pha");
  parseModule(doc, "fault", j.diags);
  j.verdict = validateWithSchema(doc.get());
  return j;
}

TEST(PhaSchemaFaults, StructuralFaultsAreRejectedByParserAndSchemaR10_15) {
  const std::vector<std::pair<std::string, std::string>> faults = {
      {"D4.3 unknown attribute", program("<call name=\"left_step\" duraton=\"1\"/>")},
      {"D4.3 unknown element", program("<cal name=\"left_step\" duration=\"1\"/>")},
      {"D4.3 text in a procedure", program(kCall + " step")},
      {"D4.3 a child of call", program("<call name=\"a\" duration=\"1\">" + kCall + "</call>")},
      {"D4.3 joints on a call that is not a branch", program("<call name=\"a\" duration=\"1\" joints=\"l_hip\"/>")},
      {"R4.2 wrong root", "<?xml version=\"1.0\"?><phx tickLength=\"1\"/>"},
      {"R4.2 no tickLength", "<?xml version=\"1.0\"?><pha><procedure name=\"m\">" + kCall + "</procedure></pha>"},
      {"R4.3 a call in pha", "<?xml version=\"1.0\"?><pha tickLength=\"1\">" + kCall + "</pha>"},
      {"R4.4 load without src", "<?xml version=\"1.0\"?><pha tickLength=\"1\"><load/></pha>"},
      {"D4.5 src leaving ROOT", "<?xml version=\"1.0\"?><pha tickLength=\"1\"><include src=\"a..b\"/></pha>"},
      {"R4.6 procedure without name",
       "<?xml version=\"1.0\"?><pha tickLength=\"1\"><procedure>" + kCall + "</procedure></pha>"},
      {"R4.6 procedure name starting with a digit",
       "<?xml version=\"1.0\"?><pha tickLength=\"1\"><procedure name=\"1walk\">" + kCall + "</procedure></pha>"},
      {"R4.8 call without duration", program("<call name=\"left_step\"/>")},
      {"R4.8 call without name", program("<call duration=\"1\"/>")},
      {"D4.8 decimal comma", program("<call name=\"a\" duration=\"1,5\"/>")},
      {"D4.8 INF", "<?xml version=\"1.0\"?><pha tickLength=\"INF\"/>"},
      {"D4.8 repeat 2.0", program("<call name=\"a\" duration=\"1\" repeat=\"2.0\"/>")},
      {"D4.8 sequence weight not a number",
       program("<parallel><sequence weight=\"cosine\">" + kCall + "</sequence></parallel>")},
      {"D4.7 empty procedure", "<?xml version=\"1.0\"?><pha tickLength=\"1\"><procedure name=\"m\"/></pha>"},
      {"D4.7 empty parallel", program("<parallel duration=\"2\"/>")},
      {"D4.7 empty sequence", program("<parallel><sequence joints=\"l_hip\"/></parallel>")},
      {"R9 a procedure in a parallel", program("<parallel><procedure name=\"p\">" + kCall + "</procedure></parallel>")},
      {"R9 joints naming no joint", program("<parallel><call name=\"a\" duration=\"1\" joints=\" \"/></parallel>")},
      {"R7.6 misspelt weight function", program("<call name=\"a\" duration=\"1\" weight=\"cosin\"/>")},
  };
  for (const auto& [what, text] : faults) {
    const Judged j = judge(text);
    EXPECT_TRUE(j.diags.hasErrors()) << what << ": the parser accepts it";
    for (const Diagnostic& d : j.diags.items) {
      if (d.severity == Severity::Error) {
        EXPECT_TRUE(isStructuralFault(d)) << what << ": " << d.format();
      }
    }
    EXPECT_FALSE(j.verdict.valid) << what << ": the schema accepts it";
  }
}

TEST(PhaSchemaFaults, RangeAndUniquenessFaultsAreLeftToThePhaCheckR10_15) {
  const std::vector<std::pair<std::string, std::string>> faults = {
      {"D4.4 duration 0", program("<call name=\"a\" duration=\"0\"/>")},
      {"D4.4 tickLength 0", "<?xml version=\"1.0\"?><pha tickLength=\"0\"/>"},
      {"D4.4 transition below 0", program("<call name=\"a\" duration=\"1\" transition=\"-1\"/>")},
      {"D4.4 repeat 0", program("<call name=\"a\" duration=\"1\" repeat=\"0\"/>")},
      {"D4.4 weight below 0", program("<call name=\"a\" duration=\"1\" weight=\"-0.5\"/>")},
      {"R4.6 a procedure defined twice", "<?xml version=\"1.0\"?><pha tickLength=\"1\"><procedure name=\"m\">" + kCall +
                                             "</procedure><procedure name=\"m\">" + kCall + "</procedure></pha>"},
  };
  for (const auto& [what, text] : faults) {
    const Judged j = judge(text);
    EXPECT_TRUE(j.diags.hasErrors()) << what << ": the parser accepts it";
    for (const Diagnostic& d : j.diags.items) {
      if (d.severity == Severity::Error) {
        EXPECT_FALSE(isStructuralFault(d)) << what << ": " << d.format();
      }
    }
    EXPECT_TRUE(j.verdict.valid) << what << ": the schema rejects it:\n" << j.verdict.text();
  }
}

}  // namespace
}  // namespace hanim::pha::test
