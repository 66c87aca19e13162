// Runs a program on a pseudo-terminal for tests: types keys at it and waits
// for text in its output. Every wait has a timeout, and the child is killed
// and reaped when the PtyProcess goes, so a test can neither hang nor leak.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

extern char** environ;

namespace clyde::test {

struct PtyOptions {
  std::filesystem::path cwd;  // empty: the test's own
  // Environment changes over the test's environment: a value sets the
  // variable, nullopt removes it.
  std::map<std::string, std::optional<std::string>> env;
  unsigned short rows = 24;
  unsigned short columns = 80;
};

class PtyProcess {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds default_timeout{5000};

  explicit PtyProcess(std::vector<std::string> argv, const PtyOptions& options = {}) {
    // Everything the child needs is built before fork(): after it, only
    // async-signal-safe calls.
    std::vector<std::string> env_strings;
    for (char** e = environ; *e; ++e) {
      const std::string entry = *e;
      const std::string name = entry.substr(0, entry.find('='));
      if (!options.env.contains(name)) env_strings.push_back(entry);
    }
    for (const auto& [name, value] : options.env)
      if (value) env_strings.push_back(name + '=' + *value);
    std::vector<char*> envp, args;
    for (auto& s : env_strings) envp.push_back(s.data());
    envp.push_back(nullptr);
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    const std::string cwd = options.cwd.string();

    struct winsize size {};
    size.ws_row = options.rows;
    size.ws_col = options.columns;
    pid_ = forkpty(&master_, nullptr, nullptr, &size);
    if (pid_ < 0) throw std::runtime_error(std::string("forkpty: ") + std::strerror(errno));
    if (pid_ == 0) {
      // The test runner's signal dispositions and mask must not leak into
      // the program under test.
      sigset_t none;
      sigemptyset(&none);
      sigprocmask(SIG_SETMASK, &none, nullptr);
      for (int sig : {SIGINT, SIGQUIT, SIGTSTP, SIGTTIN, SIGTTOU, SIGPIPE, SIGWINCH, SIGCHLD})
        signal(sig, SIG_DFL);
      if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(127);
      execve(args[0], args.data(), envp.data());
      _exit(127);
    }
    // Not inherited by the children of later PtyProcesses, which would keep
    // this terminal open.
    fcntl(master_, F_SETFD, FD_CLOEXEC);
  }

  ~PtyProcess() {
    if (!reaped_) {
      kill(pid_, SIGKILL);
      int status = 0;
      while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
    }
    if (master_ >= 0) close(master_);
  }
  PtyProcess(const PtyProcess&) = delete;
  PtyProcess& operator=(const PtyProcess&) = delete;

  pid_t pid() const { return pid_; }
  // The terminal's master side: tcgetattr() on it shows the modes the
  // program set.
  int master() const { return master_; }

  // Changes the terminal's size, as a window resize does (the program gets
  // SIGWINCH).
  void resize(unsigned short rows, unsigned short columns) {
    struct winsize size {};
    size.ws_row = rows;
    size.ws_col = columns;
    ioctl(master_, TIOCSWINSZ, &size);
  }

  // Sends keys as typed ("\r" is Enter, "\x03" Ctrl-C, "\x1b[A" Up...).
  void type(std::string_view keys) {
    while (!keys.empty()) {
      const ssize_t n = write(master_, keys.data(), keys.size());
      if (n < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(std::string("writing to the pty: ") + std::strerror(errno));
      }
      keys.remove_prefix(static_cast<size_t>(n));
    }
  }

  // Waits until `text` appears in the output after the previous match;
  // false if the program ends or the time runs out first.
  bool expect(std::string_view text, std::chrono::milliseconds timeout = default_timeout) {
    const auto deadline = Clock::now() + timeout;
    for (;;) {
      const size_t at = output_.find(text, mark_);
      if (at != std::string::npos) {
        mark_ = at + text.size();
        return true;
      }
      if (!pump(deadline)) return false;
    }
  }

  // Reads what arrives in the next `time` (for checking that something does
  // not appear).
  void drain(std::chrono::milliseconds time) {
    const auto deadline = Clock::now() + time;
    while (pump(deadline)) {
    }
  }

  // Everything the program wrote, and what came after the last match.
  const std::string& output() const { return output_; }
  std::string unmatched() const { return output_.substr(mark_); }

  // The exit status once the program has ended (128 + signal number if a
  // signal ended it), or nullopt if it is still running at the timeout.
  std::optional<int> wait_exit(std::chrono::milliseconds timeout = default_timeout) {
    const auto deadline = Clock::now() + timeout;
    for (;;) {
      if (!reaped_) {
        int status = 0;
        const pid_t r = waitpid(pid_, &status, WNOHANG);
        if (r == pid_) {
          reaped_ = true;
          status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        }
      }
      if (reaped_) {
        drain(std::chrono::milliseconds(0));
        return status_;
      }
      if (Clock::now() >= deadline) return std::nullopt;
      // Keep reading, so that a program blocked on a full terminal can end.
      pump(std::min(deadline, Clock::now() + std::chrono::milliseconds(10)));
    }
  }

  // The output so far, with control characters made visible, for messages.
  std::string printable_output() const {
    std::string s;
    for (const unsigned char c : output_) {
      if (c == '\n') {
        s += "\\n\n";
      } else if (c == '\r') {
        s += "\\r";
      } else if (c == 0x1b) {
        s += "\\e";
      } else if (c < 0x20 || c == 0x7f) {
        s += '^';
        s += static_cast<char>(c ^ 0x40);
      } else {
        s += static_cast<char>(c);
      }
    }
    return s;
  }

 private:
  // Reads what is available, waiting at most until `deadline`; false at the
  // deadline or when the terminal is closed.
  bool pump(Clock::time_point deadline) {
    if (eof_) return false;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    struct pollfd p {master_, POLLIN, 0};
    const int r = poll(&p, 1, static_cast<int>(std::max<long long>(0, left.count())));
    if (r < 0) return errno == EINTR;
    if (r == 0) return false;
    char buffer[4096];
    const ssize_t n = read(master_, buffer, sizeof buffer);
    if (n <= 0) {
      // EIO: every process holding the terminal's other side has ended.
      if (n == 0 || errno != EINTR) eof_ = true;
      return !eof_;
    }
    output_.append(buffer, static_cast<size_t>(n));
    return true;
  }

  pid_t pid_ = -1;
  int master_ = -1;
  bool reaped_ = false;
  bool eof_ = false;
  int status_ = -1;
  std::string output_;
  size_t mark_ = 0;
};

}  // namespace clyde::test
