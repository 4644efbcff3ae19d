// The editable program (pha/edit/program_document.h): edits splice only what they change, every
// other byte of the file stays as written; one undo step per edit.
#include "pha/edit/program_document.h"

#include "core/atomic_file.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace hanim::pha::edit {
namespace {

namespace fs = std::filesystem;

const std::string kWalk =
    "<?xml version=\"1.0\"?>\n"
    "<!-- two steps -->\n"
    "<pha tickLength='0.8'>\n"
    "    <load src=\"feet.Steps\"/>\n"
    "    <procedure name=\"walk\">\n"
    "        <call duration=\"1\" name=\"feet.Steps.left_step\"/>  <!-- left first -->\n"
    "        <call name=\"feet.Steps.right_step\" duration=\"1\"/>\n"
    "    </procedure>\n"
    "</pha>\n";

TEST(ProgramDocument, OutlineFindsElementsAttributesAndTheDocumentsConventions) {
  const ProgramDocument d("walk.pha", kWalk);
  EXPECT_EQ(d.indentUnit(), "    ");
  EXPECT_EQ(d.newline(), "\n");
  ASSERT_NE(d.element({1, 0}), nullptr);
  EXPECT_EQ(d.element({1, 0})->name, "call");
  EXPECT_EQ(d.attribute({1, 0}, "name"), "feet.Steps.left_step");
  EXPECT_EQ(d.attribute({}, "tickLength"), "0.8");
  EXPECT_EQ(d.element({1, 2}), nullptr);
  EXPECT_EQ(d.placeOf({1, 1}), std::make_pair(7, 9));
  EXPECT_EQ(d.pathAt(7, 9), (ElementPath{1, 1}));
  EXPECT_FALSE(d.modified());
}

TEST(ProgramDocument, SetAttributeChangesOnlyTheValueAndKeepsItsQuote) {
  ProgramDocument d("walk.pha", kWalk);
  d.setAttribute({}, "tickLength", "0.5");
  d.setAttribute({1, 0}, "duration", "1.25");
  std::string want = kWalk;
  want.replace(want.find("0.8"), 3, "0.5");
  want.replace(want.find("duration=\"1\""), 12, "duration=\"1.25\"");
  EXPECT_EQ(d.text(), want);
  // a new attribute goes at the end of the start tag; quotes in the value are escaped
  d.setAttribute({1, 1}, "transition", "0.5");
  d.setAttribute({1}, "note", "it's \"here\" & <now>");
  want.replace(want.find("right_step\" duration=\"1\"/>"), 26, "right_step\" duration=\"1\" transition=\"0.5\"/>");
  want.replace(want.find("name=\"walk\">"), 12, "name=\"walk\" note=\"it's &quot;here&quot; &amp; &lt;now>\">");
  EXPECT_EQ(d.text(), want);
  EXPECT_EQ(d.attribute({1}, "note"), "it's \"here\" & <now>");
  d.removeAttribute({1, 1}, "transition");
  want.replace(want.find(" transition=\"0.5\""), 17, "");
  EXPECT_EQ(d.text(), want);
  EXPECT_TRUE(d.modified());
}

TEST(ProgramDocument, InsertRemoveAndMoveKeepIndentationAndComments) {
  ProgramDocument d("walk.pha", kWalk);
  const ElementPath p = d.insertElement({1}, 2, "<call name=\"turn\" duration=\"2\"/>");
  EXPECT_EQ(p, (ElementPath{1, 2}));
  std::string want = kWalk;
  const std::string afterRight = "right_step\" duration=\"1\"/>";
  want.insert(want.find(afterRight) + afterRight.size(), "\n        <call name=\"turn\" duration=\"2\"/>");
  EXPECT_EQ(d.text(), want);
  // move the new call to the front: its line goes with it
  EXPECT_EQ(d.moveElement({1, 2}, {1}, 0), (ElementPath{1, 0}));
  want = kWalk;
  want.insert(want.find("        <call duration"), "        <call name=\"turn\" duration=\"2\"/>\n");
  EXPECT_EQ(d.text(), want);
  // removing the left step keeps its comment (not part of the element) on the line
  d.removeElement({1, 1});
  EXPECT_NE(d.text().find("\n          <!-- left first -->\n"), std::string::npos) << d.text();
  EXPECT_EQ(d.text().find("left_step"), std::string::npos);
}

TEST(ProgramDocument, InsertIntoAnEmptyElementOpensIt) {
  ProgramDocument d("p.pha", "<pha tickLength=\"1\">\n  <procedure name=\"a\" />\n</pha>\n");
  d.insertElement({0}, 0, "<call name=\"x\" duration=\"1\"/>");
  EXPECT_EQ(d.text(),
            "<pha tickLength=\"1\">\n  <procedure name=\"a\">\n    <call name=\"x\" duration=\"1\"/>\n  "
            "</procedure>\n</pha>\n");
}

TEST(ProgramDocument, WrapAndUnwrapIndentOneLevel) {
  ProgramDocument d("walk.pha", kWalk);
  const ElementPath par = d.wrapChildren({1}, 0, 2, "<parallel>");
  EXPECT_EQ(par, (ElementPath{1, 0}));
  const std::string want =
      "<?xml version=\"1.0\"?>\n"
      "<!-- two steps -->\n"
      "<pha tickLength='0.8'>\n"
      "    <load src=\"feet.Steps\"/>\n"
      "    <procedure name=\"walk\">\n"
      "        <parallel>\n"
      "            <call duration=\"1\" name=\"feet.Steps.left_step\"/>  <!-- left first -->\n"
      "            <call name=\"feet.Steps.right_step\" duration=\"1\"/>\n"
      "        </parallel>\n"
      "    </procedure>\n"
      "</pha>\n";
  EXPECT_EQ(d.text(), want);
  EXPECT_EQ(d.element({1, 0, 1})->name, "call");
  d.unwrap({1, 0});
  EXPECT_EQ(d.text(), kWalk);
}

// Found by the pha_edit fuzz target: a wrapper whose content starts with a comment; the comment
// stays, and the path returned is the first kept element's.
TEST(ProgramDocument, UnwrapKeepsACommentBeforeTheFirstChild) {
  ProgramDocument d("p.pha",
                    "<pha tickLength=\"1\">\n  <procedure name=\"a\">\n    <sequence>\n      <!-- legs -->\n"
                    "      <call name=\"x\" duration=\"1\"/>\n    </sequence>\n  </procedure>\n</pha>\n");
  EXPECT_EQ(d.unwrap({0, 0}), (ElementPath{0, 0}));
  EXPECT_EQ(
      d.text(),
      "<pha tickLength=\"1\">\n  <procedure name=\"a\">\n    <!-- legs -->\n    <call name=\"x\" duration=\"1\"/>\n"
      "  </procedure>\n</pha>\n");
}

TEST(ProgramDocument, UndoRedoAndGroupsAreOneStepEach) {
  ProgramDocument d("walk.pha", kWalk);
  d.setAttribute({1, 0}, "duration", "2", "stretch left step");
  d.beginGroup("equalise");
  d.setAttribute({1, 0}, "duration", "3");
  d.setAttribute({1, 1}, "duration", "3");
  d.endGroup();
  EXPECT_EQ(d.undoLabel(), "equalise");
  d.undo();
  EXPECT_EQ(d.attribute({1, 0}, "duration"), "2");
  EXPECT_EQ(d.attribute({1, 1}, "duration"), "1");
  EXPECT_EQ(d.undoLabel(), "stretch left step");
  d.undo();
  EXPECT_EQ(d.text(), kWalk);
  EXPECT_FALSE(d.modified());
  EXPECT_FALSE(d.canUndo());
  d.redo();
  d.redo();
  EXPECT_EQ(d.attribute({1, 1}, "duration"), "3");
  // a new edit after an undo drops the redo branch
  d.undo();
  d.removeElement({0});
  EXPECT_FALSE(d.canRedo());
}

TEST(ProgramDocument, CrlfFilesKeepTheirLineEnds) {
  std::string crlf;
  for (char c : kWalk) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  ProgramDocument d("walk.pha", crlf);
  EXPECT_EQ(d.newline(), "\r\n");
  d.insertElement({1}, 2, "<call name=\"turn\" duration=\"2\"/>");
  d.removeElement({1, 0});
  for (size_t i = 0; i < d.text().size(); ++i)
    if (d.text()[i] == '\n') ASSERT_EQ(d.text()[i - 1], '\r') << "at " << i;
}

TEST(ProgramDocument, BadEditsAreRefusedAndChangeNothing) {
  ProgramDocument d("walk.pha", kWalk);
  EXPECT_THROW(d.setAttribute({7}, "x", "1"), EditError);
  EXPECT_THROW(d.moveElement({1}, {1, 0}, 0), EditError);
  EXPECT_THROW(d.insertElement({1}, 9, "<call/>"), EditError);
  EXPECT_THROW(d.removeElement({}), EditError);
  EXPECT_EQ(d.text(), kWalk);
  EXPECT_FALSE(d.canUndo());
  EXPECT_THROW(ProgramDocument("bad.pha", "<pha>\n  <call>\n</pha>\n"), InputError);
  // found by the pha_edit fuzz target: bytes libxml2 took in an encoding it did not know, and
  // refused once an edit moved them; the editor takes UTF-8 only, and says where it is not
  try {
    ProgramDocument("latin.pha", "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<pha tickLength=\"1\"/>\n");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'iso-8859-1'"), std::string::npos) << e.what();
  }
  try {
    ProgramDocument("bytes.pha", "<pha tickLength=\"1\">\n  <!-- caf\xe9 -->\n</pha>\n");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.line, 2);
    EXPECT_EQ(e.diagnostic.column, 11);
  }
}

// Round trip (issue acceptance): every program of the samples and the tests, opened and saved
// unchanged, is byte-identical.
TEST(ProgramDocument, EverySampleAndTestProgramSavesByteIdentical) {
  const test::TempDir tmp;
  int n = 0;
  for (const char* top : {"samples", "tests"}) {
    for (const auto& f : fs::recursive_directory_iterator(std::string(HANIM_SOURCE_DIR) + "/" + top)) {
      if (!f.is_regular_file() || f.path().extension() != ".pha") continue;
      const std::string original = readFile(f.path().string());
      ProgramDocument d = [&] {
        try {
          return ProgramDocument::open(f.path().string());
        } catch (const InputError&) {  // a test program that is deliberately not XML
          return ProgramDocument("", "<pha/>");
        }
      }();
      if (d.path().empty()) continue;
      const std::string out = tmp.path() + "/" + std::to_string(n++) + ".pha";
      d.saveAs(out, false);
      ASSERT_EQ(readFile(out), original) << f.path();
      EXPECT_FALSE(d.modified());
    }
  }
  EXPECT_GT(n, 40);
}

}  // namespace
}  // namespace hanim::pha::edit
