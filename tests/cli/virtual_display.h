// One virtual X server for a test process: the window tests run a3 on it.
//
// Xvfb is started once, on the first use, on a display number it picks itself (-displayfd), so
// tests running side by side never race for one; it stops when the test process ends, and with
// the process if the process is killed. The window's exit status is then a3's own: no wrapper
// script's clean-up can replace it.

#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>

namespace a3::test {

class VirtualDisplay {
 public:
  /// "DISPLAY=:N", to put before a command; if Xvfb could not be started, a display that names
  /// the cause, so that the window's own error says it.
  static const std::string& assignment() {
    static VirtualDisplay display;
    return display.assignment_;
  }

  VirtualDisplay(const VirtualDisplay&) = delete;
  VirtualDisplay& operator=(const VirtualDisplay&) = delete;

  ~VirtualDisplay() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }

 private:
  VirtualDisplay() {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);  // never outlive the tests
      close(fds[0]);
      const int quiet = open("/dev/null", O_WRONLY);
      if (quiet >= 0) {
        dup2(quiet, STDOUT_FILENO);
        dup2(quiet, STDERR_FILENO);
      }
      const std::string fd = std::to_string(fds[1]);
      execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1024x768x24", "-nolisten",
             "tcp", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fds[1]);
    if (pid_ < 0) {
      close(fds[0]);
      return;
    }
    // The server writes its display number and a newline once it accepts connections.
    std::string number;
    char c;
    while (read(fds[0], &c, 1) == 1 && c != '\n') number += c;
    close(fds[0]);
    assignment_ = "DISPLAY=:" + (number.empty() ? std::string("Xvfb-did-not-start") : number);
  }

  pid_t pid_ = -1;
  std::string assignment_ = "DISPLAY=:Xvfb-did-not-start";
};

}  // namespace a3::test
