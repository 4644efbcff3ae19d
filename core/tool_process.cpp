#include "core/tool_process.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <climits>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <thread>

extern char** environ;

namespace hanim {

namespace {

using Clock = std::chrono::steady_clock;

/// Closes the descriptors it holds when it goes out of scope.
struct Fds {
  int fd[4] = {-1, -1, -1, -1};  // stdout read, stdout write, stderr read, stderr write
  ~Fds() {
    for (int& f : fd) closeOne(f);
  }
  static void closeOne(int& f) {
    if (f >= 0) ::close(f);
    f = -1;
  }
};

/// Milliseconds left until `deadline` for poll(): -1 = no deadline, 0 = passed.
int msLeft(bool hasDeadline, Clock::time_point deadline) {
  if (!hasDeadline) return -1;
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  if (left <= 0) return 0;
  return left > INT_MAX ? INT_MAX : int(left);
}

/// "123" -> 123; anything else (empty, a sign, other characters, too long) -> -1.
int wholeNumber(std::string_view s) {
  if (s.empty() || s.size() > 9) return -1;
  int v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return -1;
    v = v * 10 + (c - '0');
  }
  return v;
}

}  // namespace

ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         const ProcessOptions& options) {
  ProcessResult r;
  Fds fds;
  if (options.captureOutput && (::pipe2(fds.fd, O_CLOEXEC) != 0 || ::pipe2(fds.fd + 2, O_CLOEXEC) != 0)) {
    r.error = std::string("cannot make a pipe: ") + std::strerror(errno);
    return r;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  if (options.captureOutput) {
    posix_spawn_file_actions_adddup2(&actions, fds.fd[1], 1);
    posix_spawn_file_actions_adddup2(&actions, fds.fd[3], 2);
  } else {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  }
  if (!options.workingDirectory.empty())
    posix_spawn_file_actions_addchdir_np(&actions, options.workingDirectory.c_str());
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = program.find('/') == std::string::npos
                     ? posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ)
                     : posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    r.error = program + ": " + std::strerror(rc);
    return r;
  }
  r.started = true;
  Fds::closeOne(fds.fd[1]);  // the child's ends; EOF arrives when the child (and its children) close theirs
  Fds::closeOne(fds.fd[3]);

  const bool hasDeadline = options.timeoutSeconds > 0.0;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(hasDeadline ? std::min(options.timeoutSeconds, 1e9) : 0.0));
  auto killChild = [&] {
    ::kill(pid, SIGKILL);
    r.timedOut = true;
  };

  // 1. Read both streams until both are closed (or the time is up).
  std::string* sinks[2] = {&r.out, &r.err};
  char buffer[65536];
  while (fds.fd[0] >= 0 || fds.fd[2] >= 0) {
    pollfd p[2] = {{fds.fd[0], POLLIN, 0}, {fds.fd[2], POLLIN, 0}};
    const int ready = ::poll(p, 2, msLeft(hasDeadline, deadline));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) break;
    if (ready == 0) {
      killChild();
      break;
    }
    for (int s = 0; s < 2; ++s) {
      if (p[s].fd < 0 || !(p[s].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = ::read(p[s].fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        Fds::closeOne(fds.fd[2 * s]);
        continue;
      }
      std::string& sink = *sinks[s];
      const size_t keep = std::min(size_t(n), options.maxOutputBytes - std::min(options.maxOutputBytes, sink.size()));
      sink.append(buffer, keep);
      if (keep < size_t(n)) r.truncated = true;
    }
  }
  Fds::closeOne(fds.fd[0]);
  Fds::closeOne(fds.fd[2]);

  // 2. Wait for the child; with a deadline, poll its state and kill it when the time is up.
  int status = 0;
  for (auto nap = std::chrono::microseconds(200);;) {
    const pid_t w = ::waitpid(pid, &status, hasDeadline && !r.timedOut ? WNOHANG : 0);
    if (w == pid) break;
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) {  // cannot happen for our own child; report it as ended by no signal
      r.error = std::string("waitpid: ") + std::strerror(errno);
      return r;
    }
    if (msLeft(hasDeadline, deadline) == 0) {
      killChild();
      continue;
    }
    std::this_thread::sleep_for(nap);
    nap = std::min(nap * 2, std::chrono::microseconds(20000));
  }
  if (WIFEXITED(status)) {
    r.exitStatus = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
  }
  if (r.timedOut && r.signal == 0) r.timedOut = false;  // it exited by itself just before the kill
  return r;
}

std::string findOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path || name.empty() || name.find('/') != std::string::npos) return {};
  const std::string p = path;
  for (size_t b = 0; b <= p.size();) {
    size_t e = p.find(':', b);
    if (e == std::string::npos) e = p.size();
    const std::string dir = e == b ? "." : p.substr(b, e - b);
    const std::string file = dir + "/" + name;
    struct stat st;
    if (::stat(file.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(file.c_str(), X_OK) == 0) return file;
    b = e + 1;
  }
  return {};
}

std::optional<Diagnostic> parseDiagnosticLine(std::string_view text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
  Diagnostic d;
  size_t at = std::string_view::npos, skip = 0;
  for (Severity s : {Severity::Error, Severity::Warning, Severity::Note}) {
    const std::string name = severityName(s);
    if (text.substr(0, name.size() + 2) == name + ": ") {  // no place
      at = 0, skip = name.size() + 2, d.severity = s;
      break;
    }
    const size_t p = text.find(": " + name + ": ");
    if (p != std::string_view::npos && p < at) at = p, skip = name.size() + 4, d.severity = s;
  }
  if (at == std::string_view::npos) return std::nullopt;
  std::string_view place = text.substr(0, at), message = text.substr(at + skip);
  // file[:line[:column]]
  int numbers[2] = {-1, -1};
  for (int k = 0; k < 2; ++k) {
    const size_t colon = place.rfind(':');
    if (colon == std::string_view::npos) break;
    const int n = wholeNumber(place.substr(colon + 1));
    if (n < 0) break;
    numbers[k] = n;
    place = place.substr(0, colon);
  }
  if (numbers[1] >= 0) {
    d.line = numbers[1], d.column = numbers[0];
  } else if (numbers[0] >= 0) {
    d.line = numbers[0];
  }
  d.file = std::string(place);
  const size_t open = message.rfind(" [");
  if (open != std::string_view::npos && message.back() == ']' &&
      message.substr(open + 2, message.size() - open - 3).find(' ') == std::string_view::npos &&
      message.size() > open + 3) {
    d.rule = std::string(message.substr(open + 2, message.size() - open - 3));
    message = message.substr(0, open);
  }
  d.message = std::string(message);
  return d;
}

std::string runningExecutable() {
  std::string buf(PATH_MAX, '\0');
  const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size());
  if (n <= 0 || size_t(n) >= buf.size()) return {};
  buf.resize(size_t(n));
  return buf;
}

}  // namespace hanim
