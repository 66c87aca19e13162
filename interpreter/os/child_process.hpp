// Starting a program without a shell and talking to it: posix_spawn with
// pipes or a socket, descriptors close-on-exec, signals as a fresh program
// expects them, and waits that end at a deadline. Nothing here is gnuplot's.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

namespace clyde::interp::posix {

// A descriptor, closed with the object.
struct Fd {
  int fd = -1;
  Fd() = default;
  explicit Fd(int f) : fd(f) {}
  Fd(Fd&& o) noexcept : fd(o.fd) { o.fd = -1; }
  Fd& operator=(Fd&& o) noexcept;
  ~Fd() { reset(); }
  void reset();
};

// Both ends close-on-exec; false with errno set.
bool make_pipe(Fd& read_end, Fd& write_end);

// Starts argv[0] (a path) with stdin, stdout and stderr taken from the
// given descriptors (-1: /dev/null), no other descriptor of ours, and
// SIGPIPE, SIGINT, SIGQUIT, SIGTERM and SIGHUP at their defaults and none
// blocked, whatever Clyde does with them; `own_group`: in a process group of
// its own, which the terminal's Ctrl-C does not reach. The pid, or -1 with
// `error` set to posix_spawn's error number.
pid_t spawn(const std::vector<std::string>& argv, int in, int out, int err, bool own_group,
            int& error);

// The status waitpid gives when `pid` has ended.
int wait_for(pid_t pid);
// Whether `pid` is still running; one that has ended is reaped.
bool running(pid_t pid);
// Waits up to `grace` for `pid` to end, then sends SIGTERM; reaps it.
void stop(pid_t pid, std::chrono::milliseconds grace);
// Exited with status 0.
bool succeeded(int status);

struct Run {
  std::string failure;  // could not start or did not finish
  int start_error = 0;  // posix_spawn's error number when it did not start
  int status = 0;
  std::string out, err;
};
// Runs argv to the end with stdin /dev/null, collecting its output; killed
// after `limit`. `name` is the program's name in `failure`.
Run run_to_end(const std::vector<std::string>& argv, std::chrono::seconds limit,
               std::string_view name);

// A program that is kept running and given input as it goes.
struct Child {
  pid_t pid = -1;
  Fd in;                // a socket, so that a dead reader gives EPIPE, not SIGPIPE
  Fd err;               // its standard error, non-blocking; stdout is /dev/null
  int start_error = 0;  // as in Run
};
// "" or why it did not start, `name` as in run_to_end.
std::string start_child(const std::vector<std::string>& argv, std::string_view name,
                        bool own_group, Child& child);

// Writes all of `text` to a socket; false once the reader is gone.
bool send_all(int socket, std::string_view text);
// Appends what a non-blocking descriptor holds to `into`; false at its end.
bool read_available(int fd, std::string& into);
// Until `deadline`, rounded down to milliseconds; zero or less: passed.
std::chrono::milliseconds time_left(std::chrono::steady_clock::time_point deadline);
// Waits until `fd` can be read or `timeout` passes; false (errno set) when
// poll fails other than by a signal.
bool wait_readable(int fd, std::chrono::milliseconds timeout);

}  // namespace clyde::interp::posix
