// core/tool_process.h: a child process run from an argument vector, its output, status and limits.
#include "core/tool_process.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>

using namespace hanim;

TEST(ToolProcess, CapturesBothStreamsAndTheExitStatus) {
  const ProcessResult r = runProcess("sh", {"-c", "echo out; echo err >&2; exit 3"});
  ASSERT_TRUE(r.started) << r.error;
  EXPECT_EQ(r.exitStatus, 3);
  EXPECT_EQ(r.signal, 0);
  EXPECT_FALSE(r.timedOut);
  EXPECT_FALSE(r.succeeded());
  EXPECT_EQ(r.out, "out\n");
  EXPECT_EQ(r.err, "err\n");
}

TEST(ToolProcess, ArgumentsReachTheProgramAsTheyAreWithoutAShell) {
  // printf prints each argument on its own line; a shell would split "a b" and expand $HOME
  const ProcessResult r = runProcess("printf", {"%s\\n", "a b", "'q'", "$HOME", "*", ""});
  ASSERT_TRUE(r.succeeded()) << r.error << r.err;
  EXPECT_EQ(r.out, "a b\n'q'\n$HOME\n*\n\n");
}

TEST(ToolProcess, AProgramThatIsNotThereIsNotStarted) {
  const ProcessResult r = runProcess("hanim-no-such-program", {});
  EXPECT_FALSE(r.started);
  EXPECT_NE(r.error.find("hanim-no-such-program"), std::string::npos) << r.error;
  EXPECT_FALSE(runProcess("/nonexistent/tool", {}).started);
  ProcessOptions nowhere;
  nowhere.workingDirectory = "/nonexistent-folder";
  EXPECT_FALSE(runProcess("sh", {"-c", "true"}, nowhere).started);
}

TEST(ToolProcess, ATimeoutKillsTheChild) {
  ProcessOptions o;
  o.timeoutSeconds = 0.2;
  const auto t0 = std::chrono::steady_clock::now();
  const ProcessResult r = runProcess("sleep", {"30"}, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(r.started);
  EXPECT_TRUE(r.timedOut);
  EXPECT_EQ(r.signal, SIGKILL);
  EXPECT_EQ(r.exitStatus, -1);
  EXPECT_LT(seconds, 10.0);
  // a child that closes its output and keeps running is killed as well
  const ProcessResult quiet = runProcess("sh", {"-c", "exec >/dev/null 2>&1; exec sleep 30"}, o);
  EXPECT_TRUE(quiet.timedOut);
  // one that ends in time is not
  EXPECT_FALSE(runProcess("true", {}, o).timedOut);
}

TEST(ToolProcess, OutputBeyondTheLimitIsDroppedAndSaid) {
  ProcessOptions o;
  o.maxOutputBytes = 1000;
  const ProcessResult r = runProcess("head", {"-c", "300000", "/dev/zero"}, o);
  ASSERT_TRUE(r.succeeded()) << r.error;
  EXPECT_EQ(r.out.size(), 1000u);
  EXPECT_TRUE(r.truncated);
}

TEST(ToolProcess, UncapturedOutputAndWorkingDirectory) {
  ProcessOptions o;
  o.captureOutput = false;
  const ProcessResult quiet = runProcess("sh", {"-c", "echo lost; exit 0"}, o);
  EXPECT_TRUE(quiet.succeeded());
  EXPECT_EQ(quiet.out, "");
  ProcessOptions in;
  in.workingDirectory = "/";
  EXPECT_EQ(runProcess("pwd", {}, in).out, "/\n");
  // stdin is /dev/null: `cat` ends at once
  EXPECT_EQ(runProcess("cat", {}).out, "");
}

TEST(ToolProcess, FindsProgramsOnPathAndItself) {
  const std::string sh = findOnPath("sh");
  ASSERT_FALSE(sh.empty());
  EXPECT_EQ(sh.back(), 'h');
  EXPECT_EQ(findOnPath("hanim-no-such-program"), "");
  EXPECT_EQ(findOnPath("bin/sh"), "");  // a bare name only
  const std::string self = runningExecutable();
  ASSERT_FALSE(self.empty());
  EXPECT_EQ(self.front(), '/');
  EXPECT_NE(self.find("core_tests"), std::string::npos) << self;
}

TEST(ToolProcess, DiagnosticLinesReadBackAsTheyWereWritten) {
  Diagnostic full{Severity::Warning, "dir/a b.x3d", 12, 5, "'x' is odd: see [1]", "name.alias", {}, {}};
  Diagnostic noColumn{Severity::Error, "m.pha", 3, 0, "unknown name 'walk'", "R4.11", {}, {}};
  Diagnostic noLine{Severity::Note, "c/K.x3d", 0, 0, "read from 'c/K.x3d'", "", {}, {}};
  Diagnostic noPlace{Severity::Error, "", 0, 0, "out of memory", "", {}, {}};
  for (const Diagnostic& d : {full, noColumn, noLine, noPlace}) {
    const std::optional<Diagnostic> back = parseDiagnosticLine(d.format() + "\n");
    ASSERT_TRUE(back) << d.format();
    EXPECT_EQ(back->format(), d.format());
    EXPECT_EQ(back->file, d.file);
    EXPECT_EQ(back->line, d.line);
    EXPECT_EQ(back->column, d.column);
    EXPECT_EQ(back->severity, d.severity);
    EXPECT_EQ(back->message, d.message);
    EXPECT_EQ(back->rule, d.rule);
  }
  EXPECT_FALSE(parseDiagnosticLine("wrote out/Mira.mesh.xml"));
  EXPECT_FALSE(parseDiagnosticLine(""));
  EXPECT_EQ(parseDiagnosticLine("a.x3d: error: bad [two words]")->rule, "");  // not a rule id
}
