#include "tests/pha/support/pha_fixture.h"

#include <glm/gtc/quaternion.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace hanim::pha::test {

namespace fs = std::filesystem;

Skeleton legSkeleton() {
  Skeleton s;
  auto bone = [&](const char* name, int parent, glm::vec3 at) {
    Bone b;
    b.name = name;
    b.parent = parent;
    b.bind.translation = at;
    s.bones.push_back(b);
  };
  bone("humanoid_root", -1, {0, 0.95f, 0});
  bone("sacroiliac", 0, {0, 0, 0});
  bone("l_hip", 1, {0.09f, -0.05f, 0});
  bone("l_knee", 2, {0, -0.42f, 0});
  bone("l_talocrural", 3, {0, -0.42f, 0});
  bone("r_hip", 1, {-0.09f, -0.05f, 0});
  bone("r_knee", 5, {0, -0.42f, 0});
  bone("r_talocrural", 6, {0, -0.42f, 0});
  return s;
}

Clip swingClip(const std::string& name, float length, const std::string& bone, float degrees) {
  const Skeleton sk = legSkeleton();
  Clip c;
  c.name = name;
  c.length = length;
  Track t;
  t.bone = bone;
  const Bone& b = sk.bones[size_t(sk.find(bone))];
  const float angles[] = {0.0f, degrees, 0.0f};
  for (int i = 0; i < 3; ++i) {
    Key k;
    k.time = length * float(i) / 2.0f;
    k.pose = b.bind;
    k.pose.rotation = glm::angleAxis(glm::radians(angles[i]), glm::vec3(1, 0, 0));
    t.keys.push_back(k);
  }
  c.tracks.push_back(t);
  return c;
}

namespace {
void writeFile(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
}
}  // namespace

void writeSampleClipFiles(const std::string& root) {
  const Skeleton sk = legSkeleton();
  writeFile(
      root + "/feet_movements1/Steps.skeleton.xml",
      writeSkeletonXml(sk, {swingClip("left_step", 0.9f, "l_hip", -25), swingClip("right_step", 0.9f, "r_hip", -25)}));
  writeFile(
      root + "/feet_movements2/Cool_Steps.skeleton.xml",
      writeSkeletonXml(sk, {swingClip("left_step", 1.2f, "l_hip", -35), swingClip("right_step", 1.2f, "r_hip", -35)}));
  writeFile(root + "/basic_movements/turn_clips.skeleton.xml",
            writeSkeletonXml(sk, {swingClip("turn_left_half", 1.0f, "sacroiliac", 10),
                                  swingClip("turn_right_half", 1.0f, "sacroiliac", -10)}));
}

std::string sampleProgramsDir() { return std::string(HANIM_SOURCE_DIR) + "/samples/programs"; }
std::string phaBinary() { return std::string(HANIM_BINARY_DIR) + "/pha/pha"; }

Root::Root() = default;

std::string Root::write(const std::string& relative, const std::string& text) const {
  const std::string p = path() + "/" + relative;
  writeFile(p, text);
  return p;
}

std::string Root::writeClips(const std::string& relative, const std::vector<Clip>& clips) const {
  return write(relative, writeSkeletonXml(legSkeleton(), clips));
}

void Root::installSamples() const {
  for (const char* f : {"Walks.pha", "basic_movements/Turns.pha", "basic_movements/More_Turns.pha"})
    write(f, hanim::test::readText(sampleProgramsDir() + "/" + f));
  writeSampleClipFiles(path());
}

std::optional<Timeline> Root::link(const std::string& entry, Diagnostics& diags, LinkOptions options) const {
  LoadOptions lo;
  lo.root = path();
  try {
    Program p = loadProgram(path() + "/" + entry, lo, diags);
    return pha::link(p, options, diags);
  } catch (const UnreadableInput& e) {
    diags.error(entry, 0, 0, e.what(), "io");
    return std::nullopt;
  }
}

std::string Root::errors(const std::string& entry, LinkOptions options) const {
  Diagnostics d;
  auto tl = link(entry, d, options);
  std::string r = d.format();
  if (tl) r += "(linked)\n";
  return r;
}

std::string module(const std::string& body, double tickLength) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", tickLength);
  return std::string("<?xml version=\"1.0\"?>\n<pha tickLength=\"") + buf + "\">\n" + body + "\n</pha>\n";
}

}  // namespace hanim::pha::test
