// The studio's edits in PHA terms (pha/edit/program_edits.h), the timeline layout they are made
// on (program_layout.h) and the library they pick from (library.h), checked against numbers
// worked out by hand from pha-spec (R4.8, R6.1, R6.2, R9, R10.8) and against the linker.
#include "pha/edit/program_edits.h"

#include "core/atomic_file.h"
#include "pha/cli/program.h"
#include "pha/edit/body_parts.h"
#include "pha/edit/program_layout.h"
#include "pha/linker.h"
#include "pha/root_files.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

namespace hanim::pha::edit {
namespace {

namespace fs = std::filesystem;
const std::string kPrograms = std::string(HANIM_SOURCE_DIR) + "/samples/programs";

const std::string kEmpty = "<?xml version=\"1.0\"?>\n<pha tickLength=\"0.8\">\n  <procedure name=\"main\"/>\n</pha>\n";

LoadOptions clipLoading() {
  LoadOptions o;
  o.x3dClips = cli::x3dClipLoader(nullptr);
  return o;
}

const Library& samplesLibrary() {
  static const Library lib = scanLibrary(kPrograms, clipLoading());
  return lib;
}

const LibraryClip& clip(const std::string& qualified) {
  for (const LibraryClip& c : samplesLibrary().clips)
    if (c.qualified() == qualified) return c;
  throw std::runtime_error("no clip " + qualified);
}

/// Links the document's text as if it were saved at ROOT/Studio.pha (the disk's clip files, the
/// document from memory: a copy of the few files it needs is not made).
Timeline linkText(const std::string& text, Diagnostics& d) {
  const test::TempDir tmp;
  const std::string file = tmp.file("Studio.pha");
  writeFileAtomic(file, text, false);
  LoadOptions o = clipLoading();
  o.root = kPrograms;
  const Program p = loadProgram(file, o, d);
  LinkOptions l;
  std::optional<Timeline> t = link(p, l, d);
  return t ? std::move(*t) : Timeline{};
}

// The library lists every TimeSensor clip of every sample clip file with the cycleInterval the
// X3D file gives (read here with a regular expression, not the converter), and every procedure.
TEST(Library, ListsEverySampleClipWithItsLengthAndEveryProcedure) {
  const Library& lib = samplesLibrary();
  EXPECT_TRUE(lib.problems.items.empty()) << lib.problems.format();
  size_t sensors = 0, procedures = 0;
  const std::regex ts("<TimeSensor DEF='([a-z_]+)'[^>]*cycleInterval='([0-9.]+)'");
  for (const auto& f : fs::recursive_directory_iterator(kPrograms)) {
    if (!f.is_regular_file()) continue;
    const std::string text = readFile(f.path().string());
    if (f.path().extension() == ".pha") {
      for (size_t at = text.find("<procedure "); at != std::string::npos; at = text.find("<procedure ", at + 1))
        ++procedures;
      continue;
    }
    if (f.path().extension() != ".x3d") continue;
    std::string rel = fs::relative(f.path(), kPrograms).replace_extension("").string();
    std::replace(rel.begin(), rel.end(), '/', '.');
    for (std::sregex_iterator m(text.begin(), text.end(), ts), e; m != e; ++m, ++sensors) {
      const LibraryClip& c = clip(rel + "." + (*m)[1].str());
      EXPECT_NEAR(c.seconds, std::stod((*m)[2].str()), 1e-6) << c.qualified();
      EXPECT_FALSE(c.joints.empty()) << c.qualified();
    }
  }
  EXPECT_EQ(lib.clips.size(), sensors);
  EXPECT_EQ(lib.procedures.size(), procedures);
  // Steps.left_step, Cool_Steps.left_step and Turn_Steps.turn_left
  EXPECT_EQ(lib.findClips("steps left").size(), 3u);
  EXPECT_EQ(lib.findProcedures("WALKS normal").size(), 1u);
}

// The original's walk, built as the studio builds it: two steps from the library, then a
// parallel of the steps and the arm swings with equal branches.
TEST(ProgramEdits, TheWalkFromTwoStepsThenAParallelWithArmSwings) {
  ProgramDocument d("", kEmpty);
  const ElementPath main{0};
  const LibraryClip& left = clip("feet_movements1.Steps.left_step");
  addClipCall(d, main, 0, left, 0.8);
  addClipCall(d, {1}, 1, clip("feet_movements1.Steps.right_step"), 0.8);  // main moved down by the load
  // 0.55 s / 0.8 s per tick = 0.6875 ticks, snapped to 0.75 (R4.8 durations in ticks)
  EXPECT_EQ(d.text(),
            "<?xml version=\"1.0\"?>\n<pha tickLength=\"0.8\">\n  <load src=\"feet_movements1.Steps\"/>\n"
            "  <procedure name=\"main\">\n"
            "    <call name=\"feet_movements1.Steps.left_step\" duration=\"0.75\"/>\n"
            "    <call name=\"feet_movements1.Steps.right_step\" duration=\"0.75\"/>\n"
            "  </procedure>\n</pha>\n");
  // left step and left arm swing side by side, each on its body part
  const ElementPath par = makeParallel(d, {1}, 0, 1);
  addClipCall(d, par, 1, clip("arm_movements.Arms.right_arm_swing"), 0.8);
  const ElementPath parNow{2, 0};  // the load of Arms went in before the procedure
  setJoints(d, {2, 0, 0}, bodyParts()[0].joints);
  setJoints(d, {2, 0, 1}, "r_shoulder");
  setDuration(d, {2, 0, 1}, 1.1);  // snapped to 1
  const std::vector<ProcedureLayout> layout = layoutProcedures(d);
  ASSERT_EQ(layout.size(), 1u);
  const ProcedureLayout& p = layout[0];
  ASSERT_EQ(p.rows, 3);
  EXPECT_EQ(p.laneNames[1], "left foot");
  EXPECT_EQ(p.laneNames[2], "right arm");
  // the parallel lasts as long as its longest branch (R9): 1 tick; then the right step
  EXPECT_DOUBLE_EQ(p.blocks[0].length, 1.0);
  EXPECT_DOUBLE_EQ(p.length, 1.75);
  EXPECT_DOUBLE_EQ(equaliseBranches(d, parNow), 1.0);
  EXPECT_EQ(d.attribute(parNow, "duration"), "1");
  setTransition(d, {2, 1}, 0.3);  // snapped to 0.25
  EXPECT_EQ(d.attribute({2, 1}, "transition"), "0.25");
  setRepeat(d, {2, 1}, 3);
  const ProcedureLayout q = layoutProcedures(d)[0];
  EXPECT_DOUBLE_EQ(q.length, 1.0 + 3 * 0.75);
  // R9 with a duration: the left step branch (0.75 ticks) is stretched to 1 tick
  for (const LayoutBlock& b : q.blocks)
    if (b.path == ElementPath{2, 0, 0}) EXPECT_DOUBLE_EQ(b.length, 1.0);
  // the linker agrees: the right step plays three times, 0.75 ticks of 0.8 s each, after 1 tick
  Diagnostics diags;
  const Timeline t = linkText(d.text(), diags);
  ASSERT_FALSE(diags.hasErrors()) << diags.format() << d.text();
  EXPECT_NEAR(t.seconds, (1.0 + 2.25) * 0.8, 1e-9);
  // undo back to the two steps
  while (d.canUndo() && d.undoLabel() != "make parallel") d.undo();
  d.undo();
  EXPECT_EQ(layoutProcedures(d)[0].length, 1.5);
}

TEST(ProgramEdits, ProceduresFromOtherModulesAreIncludedAndQualified) {
  ProgramDocument d("", kEmpty);
  const LibraryProcedure* normal = samplesLibrary().findProcedures("Walks.normal_walk").at(0);
  const ElementPath c = addProcedureCall(d, {0}, 0, *normal, "Studio", 2);
  EXPECT_EQ(d.attribute(c, "name"), "Walks.normal_walk");
  EXPECT_EQ(d.attribute({0}, "src"), "Walks");
  EXPECT_EQ(d.element({0})->name, "include");
  // one undo removes the include and the call together
  EXPECT_EQ(d.undoLabel(), "add normal_walk");
  d.undo();
  EXPECT_EQ(d.text(), kEmpty);
}

TEST(ProgramEdits, LanguageTwoBlocksAndParams) {
  ProgramDocument d("", kEmpty);
  addClipCall(d, {0}, 0, clip("feet_movements1.Steps.left_step"), 0.8);
  const ElementPath rep = wrapInBlock(d, {1}, 0, 1, "repeat");
  d.setAttribute(rep, "count", "4");
  addParam(d, {1}, "steps", std::string("4"));
  // the param goes first (R10.1), the repeat shifts to the second place
  EXPECT_EQ(d.element({1, 0})->name, "param");
  const ProcedureLayout p = layoutProcedures(d)[0];
  // R10.8: four repetitions of a 0.75-tick call
  for (const LayoutBlock& b : p.blocks)
    if (b.kind == "repeat") EXPECT_DOUBLE_EQ(b.length, 3.0);
  EXPECT_DOUBLE_EQ(p.length, 3.0);
  d.setAttribute({1, 1}, "count", "{steps}");
  EXPECT_FALSE(layoutProcedures(d)[0].blocks[1].known);
  Diagnostics diags;
  const Timeline t = linkText(d.text(), diags);
  ASSERT_FALSE(diags.hasErrors()) << diags.format();
  EXPECT_NEAR(t.seconds, 4 * 0.75 * 0.8, 1e-9);
}

TEST(BodyParts, LaneNamesFollowThePresets) {
  EXPECT_EQ(laneName(""), "whole body");
  EXPECT_EQ(laneName("r_shoulder  l_shoulder"), "arms");
  EXPECT_EQ(laneName("skullbase"), "head");
  EXPECT_EQ(laneName("l_elbow"), "l_elbow");
}

}  // namespace
}  // namespace hanim::pha::edit
