// The rule catalogue (core/rules.h) and its documentation: ids unique and well-formed, every rule
// listed in docs/rules.md with its severity, tools and meaning exactly as the table has them, and
// the validator's rules also in docs/hanim-validate.md with an example.
#include "core/rules.h"

#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <regex>
#include <set>

using namespace hanim;

TEST(RuleCatalogue, IdsAreUniqueAndWellFormed) {
  std::set<std::string> ids;
  // dotted lower-case ids (x3d.geometry.index), or pha-spec rule numbers (R4.11, D4.5, R9)
  const std::regex form("[a-z0-9]+(\\.[a-z0-9-]+)*|[RD][0-9]+(\\.[0-9]+)?");
  for (const Rule& r : rules()) {
    EXPECT_TRUE(ids.insert(r.id).second) << r.id;
    EXPECT_TRUE(std::regex_match(std::string(r.id), form)) << r.id;
    EXPECT_STRNE(r.source, "") << r.id;
    EXPECT_STRNE(r.summary, "") << r.id;
    EXPECT_STRNE(r.tools, "") << r.id;
    EXPECT_NE(std::string(r.doc).find(".md"), std::string::npos) << r.id;
  }
  EXPECT_THROW(rule("no.such-rule"), std::logic_error);
  EXPECT_EQ(findRule("no.such-rule"), nullptr);
  EXPECT_EQ(rule("name.alias").severity, Severity::Warning);
  EXPECT_EQ(rule("hierarchy.inserted").severity, Severity::Error);  // R3.5
  EXPECT_EQ(rule("name.nonstandard").severity, Severity::Warning);  // R3.5: warning, not error
}

TEST(RuleCatalogue, DocsRulesListsEveryRuleAsTheTableHasIt) {
  const std::string doc = test::readText(std::string(HANIM_SOURCE_DIR) + "/docs/rules.md");
  std::set<std::string> listed;
  for (const Rule& r : rules()) {
    const std::string doc_ = r.doc;
    const std::string page = doc_.substr(0, doc_.find('#'));
    const std::string row = "| `" + std::string(r.id) + "` | " + severityName(r.severity) + " | " + r.tools + " | " +
                            r.summary + " | [" + page + "](" + r.doc + ") |";
    EXPECT_NE(doc.find(row + "\n"), std::string::npos) << "docs/rules.md has no row\n" << row;
    listed.insert(r.id);
  }
  // and nothing else
  const std::regex rowId("\\n\\| `([^`]+)` \\|");
  for (std::sregex_iterator it(doc.begin(), doc.end(), rowId), end; it != end; ++it)
    EXPECT_TRUE(listed.count((*it)[1].str())) << (*it)[1].str() << " is in docs/rules.md but not in the catalogue";
}

TEST(RuleCatalogue, ValidatorRulesHaveAnExampleInTheValidatorsPage) {
  const std::string doc = test::readText(std::string(HANIM_SOURCE_DIR) + "/docs/hanim-validate.md");
  for (const Rule& r : rules()) {
    if (std::string(r.tools).find("hanim-validate") == std::string::npos) continue;
    if (std::string(r.doc).rfind("hanim-validate.md", 0) != 0) continue;
    const std::string row = "| `" + std::string(r.id) + "` | ";
    const size_t p = doc.find(row);
    ASSERT_NE(p, std::string::npos) << r.id << " has no row in docs/hanim-validate.md";
    const std::string line = doc.substr(p, doc.find('\n', p) - p);
    // | id | severity | source | example |
    EXPECT_NE(line.find(severityName(r.severity)), std::string::npos) << line;
    EXPECT_GE(std::count(line.begin(), line.end(), '|'), 5) << line;
  }
}

TEST(RuleCatalogue, StrictModeAbortsOnAnUnknownId) {
  // checkRuleId reads HANIM_STRICT_RULES once; the suite runs with it set (tests/CMakeLists.txt).
  const char* strict = std::getenv("HANIM_STRICT_RULES");
  if (!strict || std::string(strict) != "1") GTEST_SKIP() << "HANIM_STRICT_RULES is not 1";
  EXPECT_DEATH(
      {
        Diagnostics d;
        d.warning("f", 1, 1, "m", "no.such-rule");
      },
      "not in the catalogue");
  Diagnostics d;
  d.warning("f", 1, 1, "m", "name.alias");  // catalogued: fine
  EXPECT_EQ(d.items.size(), 1u);
}
