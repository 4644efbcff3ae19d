// Issue 9, "kill test": x3d2ogre killed with SIGKILL at any moment leaves each output either as it
// was (the old file) or complete (the new file), never truncated (core/atomic_file.h: temporary +
// fsync + rename). HANIM_TEST_WRITE_STALL_US slows the writing and the renames down (64 KiB pieces,
// a pause after each) so that kills land while the outputs are being written and committed.
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <thread>

using namespace hanim::test;

namespace {

const std::string kTool = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";
const std::string kInput = std::string(HANIM_SOURCE_DIR) + "/samples/humanoids/Mira.x3d";
constexpr const char* kStall = "3000";  // µs after each 64 KiB piece: Mira.mesh.xml (9 MB) takes ~0.4 s

// Starts x3d2ogre on Mira into `out` with --force and the stall hook; returns the pid.
pid_t startConversion(const std::string& out) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("HANIM_TEST_WRITE_STALL_US", kStall, 1);
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 2);
    ::execl(kTool.c_str(), kTool.c_str(), kInput.c_str(), "-o", out.c_str(), "--force", (char*)nullptr);
    ::_exit(127);
  }
  return pid;
}

bool isTemporary(const std::string& name) { return name.find(".tmp-") != std::string::npos; }

}  // namespace

TEST(X3d2ogreKill, EveryOutputIsTheOldFileOrTheWholeNewOneAfterSigkill) {
  TempDir tmp;
  const std::string ref = tmp.path() + "/ref", out = tmp.path() + "/out";
  // The reference outputs: one normal run.
  const RunResult r = run({kTool, kInput, "-o", ref});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::map<std::string, std::string> fresh;
  for (const std::string& name : listDir(ref)) fresh[name] = readText(ref + "/" + name);
  ASSERT_EQ(fresh.size(), 3u);  // Mira.mesh.xml, Mira.skeleton.xml, Mira.material

  auto resetOld = [&] {
    ::mkdir(out.c_str(), 0755);
    for (const std::string& name : listDir(out)) ::unlink((out + "/" + name).c_str());
    for (const auto& [name, bytes] : fresh) writeText(out + "/" + name, "old " + name + "\n");
  };

  // A whole stalled run, timed, gives the same bytes (the hook changes timing only).
  resetOld();
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  ASSERT_EQ(::waitpid(startConversion(out), &status, 0) > 0, true);
  const double whole = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  for (const auto& [name, bytes] : fresh) EXPECT_EQ(readText(out + "/" + name) == bytes, true) << name;

  // Kills spread over the run. Count what each left behind.
  int killedWhileWriting = 0, killedBetweenRenames = 0, killedBefore = 0, finished = 0;
  const int kills = 10;
  for (int k = 1; k <= kills; ++k) {
    SCOPED_TRACE("kill " + std::to_string(k) + " at " + std::to_string(whole * k / (kills + 1)) + " s");
    resetOld();
    const pid_t pid = startConversion(out);
    std::this_thread::sleep_for(std::chrono::duration<double>(whole * k / (kills + 1)));
    ::kill(pid, SIGKILL);
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    int temporaries = 0, renewed = 0;
    for (const std::string& name : listDir(out)) {
      if (isTemporary(name)) {
        ++temporaries;  // an unfinished temporary: never under an output's own name
        continue;
      }
      ASSERT_TRUE(fresh.count(name)) << "unexpected file " << name;
      const std::string bytes = readText(out + "/" + name);
      const bool old = bytes == "old " + name + "\n", whole = bytes == fresh.at(name);
      EXPECT_TRUE(old || whole) << name << " is neither the old file nor the new one (" << bytes.size() << " bytes)";
      renewed += whole;
    }
    EXPECT_EQ(listDir(out).size() - temporaries, fresh.size());  // no output was removed
    if (WIFEXITED(status))
      ++finished;
    else if (temporaries > 0 && renewed == 0)
      ++killedWhileWriting;
    else if (renewed > 0 && renewed < int(fresh.size()))
      ++killedBetweenRenames;
    else if (renewed == 0)
      ++killedBefore;
  }
  // The test is only meaningful if some kills landed while the outputs were being written.
  EXPECT_GT(killedWhileWriting, 0) << "before " << killedBefore << ", between renames " << killedBetweenRenames
                                   << ", finished " << finished;
  std::printf("kills: %d before writing, %d while writing, %d between renames, %d after the end (run %.2f s)\n",
              killedBefore, killedWhileWriting, killedBetweenRenames, finished, whole);
}
