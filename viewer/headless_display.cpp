#include "viewer/headless_display.h"

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace hanim::viewer {

namespace {
pid_t g_server = -1;

void stopServer() {
  if (g_server > 0) {
    ::kill(g_server, SIGTERM);
    int status = 0;
    ::waitpid(g_server, &status, 0);
    g_server = -1;
  }
}
}  // namespace

std::string ensureDisplay() {
  const char* d = std::getenv("DISPLAY");
  if (d && *d) return {};
  int fds[2];
  if (::pipe(fds) != 0) return std::string("cannot create a pipe: ") + std::strerror(errno);
  const pid_t pid = ::fork();
  if (pid < 0) return std::string("cannot fork: ") + std::strerror(errno);
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // never outlive the viewer, even when it crashes
    ::close(fds[0]);
    const int devnull = ::open("/dev/null", O_RDWR);
    if (devnull >= 0) {
      ::dup2(devnull, 0);
      ::dup2(devnull, 1);
      ::dup2(devnull, 2);
    }
    const std::string fd = std::to_string(fds[1]);
    ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x1024x24", "-nolisten", "tcp", "-noreset",
             static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  std::string number;
  pollfd p{fds[0], POLLIN, 0};
  // Xvfb writes "N\n" once it accepts connections (usually well under a second)
  for (int waited = 0; waited < 10000;) {
    if (::poll(&p, 1, 100) > 0) {
      char buf[32];
      const ssize_t n = ::read(fds[0], buf, sizeof buf);
      if (n <= 0) break;
      number.append(buf, size_t(n));
      if (number.find('\n') != std::string::npos) break;
    } else {
      waited += 100;
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) break;
    }
  }
  ::close(fds[0]);
  while (!number.empty() && (number.back() == '\n' || number.back() == '\r')) number.pop_back();
  if (number.empty()) {
    ::kill(pid, SIGTERM);
    ::waitpid(pid, nullptr, 0);
    return "no X display: DISPLAY is not set and Xvfb could not be started (install the xvfb package)";
  }
  g_server = pid;
  std::atexit(stopServer);
  ::setenv("DISPLAY", (":" + number).c_str(), 1);
  return {};
}

}  // namespace hanim::viewer
