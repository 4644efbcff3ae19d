// Golden digests of what the tools write for every file of ../shared/corpus and every sample:
// x3d2ogre's outputs (with --gltf), its diagnostics, the clip libraries (--clips-only) and pha bake's
// three formats on both sample humanoids. A change to any output byte fails here, so outputs change
// only deliberately: after checking a change is meant, rewrite the digests with
//   HANIM_UPDATE_GOLDEN=1 build/tests/golden/golden_tests
// and say in the commit what changed and why. Corpus entries are compared only when the corpus
// folder is there.
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <sstream>

using namespace hanim::test;

namespace {

const std::string kSource = HANIM_SOURCE_DIR;
const std::string kDigests = kSource + "/tests/golden/outputs.sha256";
const std::string kX3d2ogre = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";
const std::string kPha = std::string(HANIM_BINARY_DIR) + "/pha/pha";

std::string sha256(const std::string& path) {
  const RunResult r = run({"sha256sum", path});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return r.out.substr(0, r.out.find(' '));
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = 0; !from.empty() && (p = s.find(from, p)) != std::string::npos; p += to.size())
    s.replace(p, from.size(), to);
  return s;
}

/// Digests of every file in `dir` under the name prefix/FILE.
void digestFolder(const std::string& dir, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (const std::string& f : listDir(dir)) out[prefix + "/" + f] = sha256(dir + "/" + f);
}

/// The tool's diagnostics with the temporary and input folders written as <out> and <in>.
void digestText(const TempDir& dir, const std::string& name, std::string text, const std::string& inFolder,
                std::map<std::string, std::string>& out) {
  text = replaceAll(replaceAll(text, dir.path(), "<out>"), inFolder, "<in>");
  writeText(dir.file("text.tmp"), text);
  out[name] = sha256(dir.file("text.tmp"));
}

std::map<std::string, std::string> readDigests() {
  std::map<std::string, std::string> m;
  if (!fileExists(kDigests)) return m;
  std::istringstream in(readText(kDigests));
  for (std::string digest, name; in >> digest >> name;) m[name] = digest;
  return m;
}

}  // namespace

TEST(Golden, OutputsOfTheCorpusAndTheSamplesAreUnchanged) {
  const bool corpus = !corpusFile("x3d/JinLOA4.x3d").empty();
  std::map<std::string, std::string> now;
  TempDir dir;
  std::vector<std::pair<std::string, std::string>> humanoids;  // input, folder
  if (corpus)
    for (const std::string& f : listDir(corpusFile("x3d")))
      if (f.size() > 4 && f.compare(f.size() - 4, 4, ".x3d") == 0)
        humanoids.push_back({corpusFile("x3d/" + f), "corpus"});
  for (const char* f : {"Mira", "Tomas"})
    humanoids.push_back({kSource + "/samples/humanoids/" + f + ".x3d", "samples"});
  for (const auto& [input, kind] : humanoids) {
    const std::string stem = input.substr(input.rfind('/') + 1, input.size() - input.rfind('/') - 5);
    const std::string out = dir.file(kind + "-" + stem);
    const RunResult r = run({kX3d2ogre, input, "-o", out, "--gltf"});
    digestText(dir, kind + "/" + stem + ".diagnostics", std::to_string(r.exitCode) + "\n" + r.err,
               input.substr(0, input.rfind('/')), now);
    digestFolder(out, kind + "/" + stem, now);
  }
  // The clip libraries of the sample programs, as pha loads them.
  const std::string programs = kSource + "/samples/programs";
  for (const std::string& folder : listDir(programs))
    for (const std::string& f : listDir(programs + "/" + folder))
      if (f.size() > 4 && f.compare(f.size() - 4, 4, ".x3d") == 0) {
        const std::string out = dir.file("clips");
        const RunResult r = run({kX3d2ogre, programs + "/" + folder + "/" + f, "--clips-only", "--name",
                                 folder + "." + f.substr(0, f.size() - 4), "-o", out});
        EXPECT_EQ(r.exitCode, 0) << f << r.err;
      }
  digestFolder(dir.file("clips"), "clips", now);
  // pha bake of the sample programs on both sample humanoids, in every format.
  for (const char* model : {"Mira", "Tomas"})
    for (const char* program : {"Walks", "morning/Exercise", "dance/Dance"}) {
      const std::string name = std::string(program).substr(std::string(program).rfind('/') + 1);
      for (const auto& [format, ext, input] : std::vector<std::tuple<std::string, std::string, std::string>>{
               {"ogre", "skeleton.xml", "skeleton.xml"}, {"x3d", "x3d", "skeleton.xml"}, {"gltf", "glb", "mesh.xml"}}) {
        const std::string out = dir.file(std::string("bake-") + model + "-" + name + "." + ext);
        const RunResult r =
            run({kPha, "bake", programs + "/" + program + ".pha", "--root", programs, "--model",
                 dir.file(std::string("samples-") + model + "/" + model + "." + input), "-o", out, "--format", format});
        EXPECT_EQ(r.exitCode, 0) << model << " " << program << " " << format << "\n" << r.err;
        if (fileExists(out)) now[std::string("bake/") + model + "-" + name + "." + ext] = sha256(out);
      }
    }

  if (std::getenv("HANIM_UPDATE_GOLDEN") && std::string(std::getenv("HANIM_UPDATE_GOLDEN")) == "1") {
    ASSERT_TRUE(corpus) << "the digests are rewritten only with the corpus present";
    std::string text;
    for (const auto& [name, digest] : now) text += digest + "  " + name + "\n";
    writeText(kDigests, text);
    GTEST_SKIP() << "rewrote " << kDigests;
  }
  const std::map<std::string, std::string> golden = readDigests();
  ASSERT_FALSE(golden.empty()) << kDigests << " is missing";
  for (const auto& [name, digest] : golden) {
    if (name.rfind("corpus/", 0) == 0 && !corpus) continue;
    auto it = now.find(name);
    if (it == now.end())
      ADD_FAILURE() << name << " is not written any more";
    else
      EXPECT_EQ(it->second, digest) << name << " changed (see the comment at the top of " << __FILE__ << ")";
  }
  for (const auto& [name, digest] : now)
    EXPECT_TRUE(golden.count(name)) << name << " is new: rewrite the digests deliberately";
}
