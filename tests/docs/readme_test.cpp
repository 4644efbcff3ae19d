// The README as a test. Every command of its ```sh blocks runs as written, in README order, from
// the top of a folder that looks like the repository to a new user: each entry of the source tree
// linked in, `build/` the build being tested, `../shared` the shared reference folder (when it is
// there; commands that use it are skipped otherwise, as the corpus tests are). A command must exit
// 0; when the README shows its output (`# ...` lines right after it) that text must appear, and an
// `error:` shown there makes exit 1 the expected status. A `pha-view` or `pha-studio` without
// --offscreen, --screenshot, --frames, --bench or --resave opens a window: it runs under xvfb-run and must still be
// playing after four seconds. A `cmake` command runs in the repository itself (a build folder is
// keyed to its absolute path), when the build under test is the repository's build/. The two set-up commands and the
// "Build by hand" block are what scripts/test.sh runs (CI), so they are checked against it, not run inside the suite.
// Every relative link of README.md and docs/*.md names a file that exists.
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace hanim::test {
namespace {

namespace fs = std::filesystem;

const std::string kSource = HANIM_SOURCE_DIR;
const std::string kBinary = HANIM_BINARY_DIR;

struct Command {
  std::string section;   ///< the "## " heading it is under
  std::string text;      ///< as written (continuation lines joined)
  std::string expected;  ///< the `# ...` lines after it, without "# "
  int line = 0;          ///< README line
};

/// Removes a trailing "   # comment" (a '#' after whitespace, outside quotes).
std::string withoutComment(const std::string& s) {
  char quote = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '#' && i > 0 && (s[i - 1] == ' ' || s[i - 1] == '\t')) {
      std::string r = s.substr(0, i);
      while (!r.empty() && (r.back() == ' ' || r.back() == '\t')) r.pop_back();
      return r;
    }
  }
  return s;
}

std::vector<Command> readmeCommands() {
  std::ifstream in(kSource + "/README.md");
  std::vector<Command> out;
  std::string line, section;
  bool inBlock = false;
  int n = 0;
  std::string pending;
  int pendingLine = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("## ", 0) == 0) section = line.substr(3);
    if (line.rfind("```", 0) == 0) {
      inBlock = !inBlock && line == "```sh";
      continue;
    }
    if (!inBlock) continue;
    if (!pending.empty()) {
      pending += "\n" + line;
    } else if (line.rfind("# ", 0) == 0 && !out.empty()) {
      out.back().expected += (out.back().expected.empty() ? "" : "\n") + line.substr(2);
      continue;
    } else if (line.empty()) {
      continue;
    } else {
      pending = line;
      pendingLine = n;
    }
    if (!pending.empty() && pending.back() == '\\') {
      pending.pop_back();
      continue;
    }
    std::string joined;
    std::istringstream parts(pending);
    for (std::string part; std::getline(parts, part);) joined += withoutComment(part) + " ";
    while (!joined.empty() && joined.back() == ' ') joined.pop_back();
    out.push_back({section, joined, "", pendingLine});
    pending.clear();
  }
  return out;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// A folder laid out like the repository beside ../shared, for the commands to run in.
class Workspace {
 public:
  Workspace() {
    fs::create_directories(repo());
    for (const fs::directory_entry& e : fs::directory_iterator(kSource)) {
      const std::string name = e.path().filename().string();
      if (name == "build" || name == "out" || name.rfind("build-", 0) == 0) continue;
      fs::create_directory_symlink(e.path(), repo() + "/" + name);
    }
    fs::create_directory_symlink(kBinary, repo() + "/build");
    if (!sharedDir().empty()) fs::create_directory_symlink(fs::canonical(sharedDir()), dir_.file("shared"));
  }
  std::string repo() const { return dir_.file("repo"); }

 private:
  TempDir dir_;
};

bool opensAWindow(const std::string& command) {
  return (command.rfind("build/viewer/pha-view", 0) == 0 || command.rfind("build/viewer/pha-studio", 0) == 0) &&
         !contains(command, "--offscreen") && !contains(command, "--screenshot") && !contains(command, "--frames") &&
         !contains(command, "--bench") && !contains(command, "--resave");
}

TEST(Readme, EveryCommandRunsAsWritten) {
  const std::vector<Command> commands = readmeCommands();
  ASSERT_GE(commands.size(), 15u);
  Workspace w;
  const std::string testScript = readText(kSource + "/scripts/test.sh");
  size_t ran = 0;
  for (const Command& c : commands) {
    SCOPED_TRACE("README.md:" + std::to_string(c.line) + ": " + c.text);
    if (c.section == "The two commands") {
      // exactly the two set-up scripts, and CI runs the second
      EXPECT_TRUE(c.text == "scripts/main-job.sh" || c.text == "scripts/test.sh");
      continue;
    }
    if (c.section == "Build by hand") {
      // what scripts/test.sh does step by step (it runs inside CI, not inside the suite it runs)
      bool known = false;
      for (const auto& [command, step] :
           std::vector<std::pair<std::string, std::string>>{{"scripts/install-deps.sh", "scripts/install-deps.sh"},
                                                            {"ctest", "ctest "},
                                                            {"-B build-asan", "-DHANIM_SANITIZE=ON"},
                                                            {"cmake -S . -B build ", "cmake -S . -B"},
                                                            {"cmake --build build", "cmake --build"}})
        if (contains(c.text, command)) {
          known = true;
          EXPECT_TRUE(contains(testScript, step)) << step;
        }
      EXPECT_TRUE(known) << "a set-up command scripts/test.sh does not run";
      continue;
    }
    if (contains(c.text, "../shared") && sharedDir().empty()) {
      std::cout << "skipped (no ../shared): " << c.text << "\n";
      continue;
    }
    std::vector<std::string> argv;
    if (opensAWindow(c.text))
      argv = {"xvfb-run", "-a", "-s", "-screen 0 1280x1024x24", "timeout", "4", "bash", "-c", c.text};
    else
      argv = {"bash", "-c", c.text};
    // CMake keys a build folder to its absolute path: `cmake ... build` runs in the repository
    // itself (on its build/, when there is one), not through the workspace's link to it.
    // It is run when the build under test is the repository's build/ (CI's Release run); the
    // commands reading its graph are skipped with it otherwise (the sanitizer build elsewhere).
    std::string cwd = w.repo();
    std::error_code ec;
    const bool ownBuild = fs::equivalent(kBinary, kSource + "/build", ec);
    if (c.text.rfind("cmake ", 0) == 0 || contains(c.text, "build/graph/")) {
      if (!ownBuild) {
        std::cout << "skipped (the build under test is not the repository's build/): " << c.text << "\n";
        continue;
      }
      if (c.text.rfind("cmake ", 0) == 0) cwd = kSource;
    }
    const RunResult r = run(argv, cwd);
    ++ran;
    const bool showsError = contains(c.expected, "error:");
    const int want = opensAWindow(c.text) ? 124 : showsError ? 1 : 0;  // 124: still playing when stopped
    EXPECT_EQ(r.exitCode, want) << r.out << r.err;
    std::istringstream shown(c.expected);
    for (std::string l; std::getline(shown, l);) {
      // the shown line with the place as the command names the file
      const std::string tail = l.substr(l.find(':') == std::string::npos ? 0 : l.find(':'));
      EXPECT_TRUE(contains(r.out + r.err, tail)) << "README shows: " << l << "\n" << r.out << r.err;
    }
  }
  EXPECT_GE(ran, 12u);
  // what the README says the commands leave behind
  for (const char* f : {"out/Mira.mesh.xml", "out/Mira.skeleton.xml", "out/Mira.material", "out/Mira.mesh"})
    EXPECT_TRUE(fileExists(w.repo() + "/" + f)) << f;
}

TEST(Readme, EveryRelativeLinkResolves) {
  std::vector<std::string> pages{kSource + "/README.md"};
  for (const fs::directory_entry& e : fs::directory_iterator(kSource + "/docs"))
    if (e.path().extension() == ".md") pages.push_back(e.path().string());
  for (const char* p : {"/bench/README.md", "/samples/README.md"})
    if (fileExists(kSource + p)) pages.push_back(kSource + p);
  const std::regex link(R"(\]\(([^)\s]+)\))");
  size_t checked = 0;
  for (const std::string& page : pages) {
    const std::string text = readText(page);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), link); it != std::sregex_iterator(); ++it) {
      std::string target = (*it)[1].str();
      if (target.rfind("http", 0) == 0 || target.rfind("mailto:", 0) == 0 || target[0] == '#') continue;
      target = target.substr(0, target.find('#'));
      const fs::path resolved = fs::path(page).parent_path() / target;
      if (contains(target, "../shared") || contains(resolved.lexically_normal().string(), "/shared/")) {
        if (sharedDir().empty()) continue;
      }
      EXPECT_TRUE(fs::exists(resolved)) << page << ": link (" << (*it)[1].str() << ") names no file";
      ++checked;
    }
  }
  EXPECT_GE(checked, 20u);
}

}  // namespace
}  // namespace hanim::test
