// The edit session (pha/edit/edit_session.h): the document is linked from its text, saved or
// not; an edit that makes the program call itself (R5.3) is undone and refused with the chain.
#include "pha/edit/edit_session.h"

#include "core/atomic_file.h"
#include "pha/cli/program.h"
#include "pha/edit/program_edits.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

namespace hanim::pha::edit {
namespace {

const std::string kPrograms = std::string(HANIM_SOURCE_DIR) + "/samples/programs";

SessionOptions samplesRoot() {
  SessionOptions o;
  o.choice.root = kPrograms;
  o.x3dClips = cli::x3dClipLoader(nullptr);
  return o;
}

const std::string kTwoProcedures =
    "<pha tickLength=\"0.5\">\n"
    "  <load src=\"feet_movements1.Steps\"/>\n"
    "  <procedure name=\"walk\">\n"
    "    <call name=\"feet_movements1.Steps.left_step\" duration=\"1\"/>\n"
    "  </procedure>\n"
    "  <procedure name=\"main\">\n"
    "    <call name=\"walk\" duration=\"2\"/>\n"
    "  </procedure>\n"
    "</pha>\n";

TEST(EditSession, LinksTheUnsavedTextAndLeavesTheFileAlone) {
  const test::TempDir tmp;
  const std::string file = tmp.file("Mine.pha");
  writeFileAtomic(file, kTwoProcedures, false);
  EditSession s(ProgramDocument::open(file), samplesRoot());
  ASSERT_TRUE(s.timeline()) << s.diagnostics().format();
  EXPECT_DOUBLE_EQ(s.timeline()->seconds, 2 * 0.5);  // R6.1: 2 ticks of 0.5 s
  EXPECT_TRUE(s.apply([](ProgramDocument& d) { setDuration(d, {2, 0}, 3); }));
  EXPECT_DOUBLE_EQ(s.timeline()->seconds, 3 * 0.5);
  EXPECT_EQ(readFile(file), kTwoProcedures);  // not saved: the disk keeps the old text
  s.undo();
  EXPECT_DOUBLE_EQ(s.timeline()->seconds, 1.0);
  // a broken edit links with the error at its line; the document still holds it
  EXPECT_FALSE(s.apply([](ProgramDocument& d) { d.setAttribute({2, 0}, "duration", "-1"); }));
  ASSERT_FALSE(s.diagnostics().items.empty());
  EXPECT_EQ(s.diagnostics().items[0].line, 7);
  EXPECT_EQ(s.diagnostics().items[0].file, file);
}

TEST(EditSession, ACallThatWouldMakeTheProgramCallItselfIsRefusedWithTheChain) {
  EditSession s(ProgramDocument("", kTwoProcedures), samplesRoot());
  ASSERT_TRUE(s.timeline()) << s.diagnostics().format();
  const std::string before = s.document().text();
  // walk calling walk: R5.3
  LibraryProcedure self;
  self.module = s.moduleName();
  self.name = "walk";
  try {
    s.apply([&](ProgramDocument& d) { addProcedureCall(d, {1}, 1, self, s.moduleName(), 1); });
    FAIL() << "accepted";
  } catch (const EditError& e) {
    EXPECT_NE(std::string(e.what()).find("Untitled.walk -> Untitled.walk"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.document().text(), before);
  EXPECT_FALSE(s.document().canRedo() && s.document().redoLabel().empty());
  ASSERT_TRUE(s.timeline());
}

// The form shows the automatic transition's computed length (R4.10, R7.3): for the boundary after
// main's third call of Walks.pha (line 22, normal_walk repeated 5 times, into the turn), the length
// `pha timeline --json` reports there.
TEST(EditSession, AutomaticTransitionLengthsAreThoseOfTheTimelineJson) {
  const std::string walks = kPrograms + "/Walks.pha";
  EditSession s(ProgramDocument::open(walks), samplesRoot());
  ASSERT_TRUE(s.timeline()) << s.diagnostics().format();
  const test::RunResult r =
      test::run({std::string(HANIM_BINARY_DIR) + "/pha/pha", "timeline", "--json", "--root", kPrograms, walks});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // the 14th clip is the right step of the fifth repetition of main's third call (two clips each,
  // after 2 + 2 of the first two calls)
  const size_t at = [&] {
    size_t p = 0;
    for (int i = 0; i < 14; ++i) p = r.out.find("{\"clip\"", p + 1);
    return p;
  }();
  const size_t tr = r.out.find("\"transition\":{\"seconds\":", at);
  ASSERT_NE(tr, std::string::npos);
  const double expected = std::stod(r.out.substr(tr + 25));
  EXPECT_EQ(s.document().placeOf({7, 2}), std::make_pair(22, 5));
  const std::optional<double> got = s.automaticTransition(22, 5);
  ASSERT_TRUE(got);
  EXPECT_NEAR(*got, expected, 1e-9);
  EXPECT_GT(expected, 0.0);
  // a call with a given transition decides no automatic one
  EXPECT_FALSE(s.automaticTransition(23, 5));
}

}  // namespace
}  // namespace hanim::pha::edit
