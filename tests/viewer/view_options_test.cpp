// viewer/view_options: command line, pha.config.xml and resources.cfg (R11.4: options win).
#include "viewer/view_options.h"

#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace hanim::viewer {
namespace {

using hanim::test::TempDir;
using hanim::test::writeText;

CommandLine parse(std::vector<const char*> args) {
  args.insert(args.begin(), "pha-view");
  return parseCommandLine(int(args.size()), args.data());
}

TEST(ViewOptions, ArchitectureCommandLine) {
  const CommandLine c = parse({"pha.config.xml", "main.pha", "--model", "a.mesh.xml", "--model", "b.mesh.xml", "--root",
                               "anim", "--offscreen", "--time", "2.5", "--screenshot", "out.png"});
  EXPECT_EQ(c.config, "pha.config.xml");
  EXPECT_EQ(c.program.value_or(""), "main.pha");
  EXPECT_EQ(c.models, (std::vector<std::string>{"a.mesh.xml", "b.mesh.xml"}));
  EXPECT_EQ(c.choice.root, "anim");
  EXPECT_TRUE(c.offscreen);
  EXPECT_EQ(c.time.value_or(-1), 2.5);
  EXPECT_EQ(c.screenshot, "out.png");
  const CommandLine f = parse({"--frames", "dir", "--fps", "12", "--from", "1", "--to", "3"});
  EXPECT_TRUE(f.offscreen);  // --frames implies off-screen
  EXPECT_EQ(f.fps, 12.0);
  EXPECT_EQ(f.from.value_or(-1), 1.0);
  EXPECT_EQ(f.to.value_or(-1), 3.0);
}

TEST(ViewOptions, SkinningDefaultsToGpu) {
  EXPECT_EQ(parse({}).skinning, SkinningMode::Gpu);
  EXPECT_EQ(parse({"--skinning", "cpu"}).skinning, SkinningMode::Cpu);
  EXPECT_EQ(parse({"--skinning", "gpu"}).skinning, SkinningMode::Gpu);
  EXPECT_EQ(parse({}).shading, Shading::Vertex);
  EXPECT_EQ(parse({"--shading", "fragment"}).shading, Shading::Fragment);
  EXPECT_EQ(parse({"--shading", "vertex"}).shading, Shading::Vertex);
}

TEST(ViewOptions, UsageErrors) {
  EXPECT_THROW(parse({"--bogus"}), UsageError);
  EXPECT_THROW(parse({"--model"}), UsageError);
  EXPECT_THROW(parse({"--mode", "4"}), UsageError);
  EXPECT_THROW(parse({"--transition", "2"}), UsageError);    // one spelling: --mode
  EXPECT_THROW(parse({"--rotation", "slerp"}), UsageError);  // --slerp
  EXPECT_THROW(parse({"--weight", "square"}), UsageError);
  EXPECT_THROW(parse({"--fps", "0"}), UsageError);
  EXPECT_THROW(parse({"--from", "2", "--to", "1"}), UsageError);
  EXPECT_THROW(parse({"--time", "1"}), UsageError);  // needs --screenshot
  EXPECT_THROW(parse({"--screenshot", "a.png", "--frames", "d"}), UsageError);
  EXPECT_THROW(parse({"--size", "10x10"}), UsageError);
  EXPECT_THROW(parse({"a.pha", "b.pha"}), UsageError);
  EXPECT_THROW(parse({"--skinning", "shader"}), UsageError);
  EXPECT_THROW(parse({"--skinning"}), UsageError);
  EXPECT_THROW(parse({"--shading", "phong"}), UsageError);
  EXPECT_THROW(parse({"--shading"}), UsageError);
}

TEST(ViewOptions, ConfigAndResourcesWithOptionsWinning) {
  TempDir dir;
  std::filesystem::create_directories(dir.file("models/jin"));
  std::filesystem::create_directories(dir.file("anim/programs"));
  writeText(dir.file("models/jin/Jin.mesh.xml"), "<mesh/>");
  writeText(dir.file("anim/programs/Walks.pha"), "<pha/>");
  writeText(dir.file("anim/Other.pha"), "<pha/>");
  writeText(dir.file("pha.config.xml"), R"(<?xml version="1.0"?>
<phaConfig>
  <rootDir value="anim"/>
  <model value="Jin.mesh.xml"/>
  <material value="Jin/skin"/>
  <transition value="1"/>
  <file value="programs/Walks.pha"/>
  <colour value="red"/>
</phaConfig>
)");
  writeText(dir.file("resources.cfg"), "# model folders\n[General]\nFileSystem=models/jin\nZip=packs/a.zip\n");
  Diagnostics d;
  const pha::Config cfg = pha::readConfig(dir.file("pha.config.xml"), d);
  ASSERT_EQ(d.items.size(), 2u) << d.format();  // <colour> unknown, Zip= unsupported
  EXPECT_EQ(cfg.transition, 1);
  ASSERT_EQ(cfg.resourceDirs.size(), 1u);

  const ViewSettings s = mergeSettings(parse({}), &cfg);
  EXPECT_EQ(s.program, dir.file("anim/programs/Walks.pha"));
  EXPECT_EQ(s.root, dir.file("anim"));
  ASSERT_EQ(s.models.size(), 1u);
  EXPECT_EQ(s.models[0], dir.file("models/jin/Jin.mesh.xml"));
  EXPECT_EQ(s.material, "Jin/skin");
  EXPECT_EQ(s.play.blendMode, 1);

  // every setting as an option wins; a relative PHA file that does not exist here is looked up in ROOT
  const std::string other = "Other.pha";
  const CommandLine c = parse({other.c_str(), "--mode", "2", "--material", "X", "--no-transitions"});
  const ViewSettings o = mergeSettings(c, &cfg);
  EXPECT_EQ(o.program, dir.file("anim/Other.pha"));
  EXPECT_EQ(o.material, "X");
  EXPECT_EQ(o.play.blendMode, 2);
  EXPECT_FALSE(o.play.transitions);

  const CommandLine missing = parse({"--model", "Nobody.mesh.xml"});
  EXPECT_THROW(mergeSettings(missing, &cfg), UsageError);
}

TEST(ViewOptions, TheBlendingOptionsOfPhaReachThePlayer) {
  const CommandLine c = parse({"--weight", "cubic", "--slerp", "--spline", "--pair-only", "--speed-floor", "45",
                               "--root-motion", "absolute", "--mode=3", "--max-clips", "50"});
  const ViewSettings s = mergeSettings(c, nullptr);
  EXPECT_EQ(s.play.blendMode, 3);
  EXPECT_TRUE(s.play.interpolation.slerp);
  EXPECT_TRUE(s.play.interpolation.spline);
  EXPECT_EQ(s.play.blend.weight, pha::WeightFunction::Cubic);
  EXPECT_TRUE(s.play.blend.transition.pairOnly);
  EXPECT_NEAR(s.play.blend.transition.speedFloor, 45.0 * 3.14159265358979323846 / 180.0, 1e-12);
  EXPECT_EQ(s.play.blend.rootMotion, pha::RootMotion::Absolute);
  EXPECT_EQ(c.choice.limits.maxClipInstances, 50u);
}

TEST(ViewOptions, TheConfigurationIsFoundAboveTheProgram) {
  TempDir dir;
  std::filesystem::create_directories(dir.file("dance/figures"));
  writeText(dir.file("pha.config.xml"), "<phaConfig><rootDir value=\".\"/><model value=\"M.mesh\"/></phaConfig>\n");
  writeText(dir.file("dance/figures/Dance.pha"), "<pha/>");
  const std::string program = dir.file("dance/figures/Dance.pha");
  EXPECT_EQ(configFor(parse({program.c_str()})), dir.file("pha.config.xml"));
  EXPECT_EQ(configFor(parse({program.c_str(), "--config", "other.xml"})), "other.xml");
}

TEST(ViewOptions, HelpListsExactlyTheAcceptedOptions) {
  CommandLine scratch;
  const std::string help = usageText();
  for (const std::string& o : viewOptions(scratch).spellings()) EXPECT_NE(help.find(o), std::string::npos) << o;
  for (const char* shared : {"--weight", "--slerp", "--spline", "--pair-only", "--root-motion", "--mode",
                             "--no-transitions", "--diagnostics", "--max-depth"})
    EXPECT_NE(help.find(shared), std::string::npos) << shared;
}

}  // namespace
}  // namespace hanim::viewer
