// The rule catalogue (validator_rules.h) and its documentation: ids unique and well-formed, every
// id documented in docs/hanim-validate.md with its source; and the name suggestion helper.
#include "converters/validator/rules.h"
#include "converters/validator/figure.h"

#include "core/hanim_tables.h"

#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <regex>
#include <set>

using namespace hanim;
using namespace hanim::validate;

TEST(ValidatorRules, IdsAreUniqueAndWellFormed) {
  std::set<std::string> ids;
  const std::regex form("[a-z0-9]+(\\.[a-z0-9-]+)?");
  for (const Rule& r : rules()) {
    EXPECT_TRUE(ids.insert(r.id).second) << r.id;
    EXPECT_TRUE(std::regex_match(std::string(r.id), form)) << r.id;
    EXPECT_STRNE(r.source, "");
    EXPECT_STRNE(r.summary, "");
  }
  EXPECT_THROW(rule("no.such-rule"), std::logic_error);
  EXPECT_EQ(rule("name.alias").severity, Severity::Warning);
  EXPECT_EQ(rule("hierarchy.inserted").severity, Severity::Error);  // R3.5
  EXPECT_EQ(rule("name.nonstandard").severity, Severity::Warning);  // R3.5: warning, not error
}

TEST(ValidatorRules, EveryRuleIsDocumented) {
  const std::string doc = test::readText(std::string(HANIM_SOURCE_DIR) + "/docs/hanim-validate.md");
  for (const Rule& r : rules()) {
    const std::string row = "| `" + std::string(r.id) + "` | ";
    const size_t p = doc.find(row);
    ASSERT_NE(p, std::string::npos) << r.id << " has no row in docs/hanim-validate.md";
    const std::string line = doc.substr(p, doc.find('\n', p) - p);
    // | id | severity | source | example |
    EXPECT_NE(line.find(severityName(r.severity)), std::string::npos) << line;
    EXPECT_GE(std::count(line.begin(), line.end(), '|'), 5) << line;
  }
}

TEST(ValidatorRules, NearestStandardJoint) {
  EXPECT_EQ(nearestStandardJoint("l_elbw", nullptr), "l_elbow");  // one deletion
  EXPECT_EQ(nearestStandardJoint("L_Hip", nullptr), "l_hip");     // case only
  EXPECT_EQ(nearestStandardJoint("x_pigtails", nullptr), "");     // nothing close
  // "l_tarsal_distal_interphalangeal_1": 1 edit from the ray-2..5 joints, 7 from the ray-1 joint
  // l_tarsal_interphalangeal_1. A humanoid with every other standard joint (JinLOA4) gets the one
  // it lacks suggested, since the others would only make duplicates.
  Figure f;
  for (const JointInfo& j : standardJoints())
    if (std::string(j.name) != "l_tarsal_interphalangeal_1") {
      FigureJoint used;
      used.standard = j.name;
      f.joints.push_back(used);
    }
  EXPECT_EQ(nearestStandardJoint("l_tarsal_distal_interphalangeal_1", nullptr), "l_tarsal_distal_interphalangeal_2");
  EXPECT_EQ(nearestStandardJoint("l_tarsal_distal_interphalangeal_1", &f), "l_tarsal_interphalangeal_1");
}
