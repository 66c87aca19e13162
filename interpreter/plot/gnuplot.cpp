// The Gnuplot class: finding gnuplot, one run of it for a file or text, and
// one long-lived process for windows, which stay open and redraw on zoom.
// The script comes from gnuplot_script.hpp, the processes from child_process.hpp.
#include "interpreter/plot/gnuplot.hpp"

#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "interpreter/os/child_process.hpp"
#include "interpreter/plot/gnuplot_script.hpp"
#include "interpreter/os/temp_file.hpp"

namespace clyde::interp {
namespace {

using gnuplot_detail::build_script;
using gnuplot_detail::check;
using gnuplot_detail::Console;
using gnuplot_detail::data_text;
using gnuplot_detail::draws_characters;
using gnuplot_detail::file_or_text_terminal;
using gnuplot_detail::window_terminal;
using posix::Run;
using posix::TempFile;

constexpr const char* kMissing = "gnuplot is not installed (Debian package gnuplot-nox)";
constexpr auto kRunLimit = std::chrono::seconds(60);     // one render of a file or text
constexpr auto kWindowLimit = std::chrono::seconds(30);  // qt's first window starts slowly

// ---- devices -----------------------------------------------------------

// Asked at every render: the terminal may have been resized since.
Console console() {
  Console c;
  winsize ws{};
  if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0 && ws.ws_row > 1) {
    c.cols = ws.ws_col;
    c.rows = ws.ws_row - 1;  // the prompt that follows stays on screen
    if (ws.ws_xpixel > 0 && ws.ws_ypixel > 0) {
      c.cell_w = std::max(1, ws.ws_xpixel / ws.ws_col);
      c.cell_h = std::max(1, ws.ws_ypixel / ws.ws_row);
    }
  }
  c.is_terminal = isatty(STDOUT_FILENO) == 1;
  const char* s = std::getenv("CLYDE_SIXEL");
  c.sixel = s && std::string_view(s) == "1";
  return c;
}

bool display_available() {
#ifdef __APPLE__
  return true;
#else
  for (const char* v : {"DISPLAY", "WAYLAND_DISPLAY"})
    if (const char* s = std::getenv(v); s && *s) return true;
  return false;
#endif
}

// ---- files -------------------------------------------------------------

std::string write_file(const std::string& path, const std::string& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return "cannot write '" + path + "': " + std::strerror(errno);
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const int e = errno;
  if (std::fclose(f) != 0 || !written)
    return "cannot write '" + path + "': " + std::strerror(written ? errno : e);
  return "";
}

// Before drawing, so that a mistyped directory fails at once.
std::string check_writable(const std::string& path) {
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  if (::access(dir.c_str(), W_OK) != 0)
    return "cannot write '" + path + "': " + std::strerror(errno);
  return "";
}

// The data files for every series of `f` and the script reading them.
struct Job {
  std::vector<TempFile> files;  // data, then the script last
  std::string script_path;
};

std::string prepare(const Figure& f, const std::string& terminal, Job& job) {
  std::vector<std::string> paths;
  for (const Panel& p : f.panels)
    for (const Series& s : p.series) {
      TempFile t;
      if (auto e = t.create("plot", data_text(s)); !e.empty()) return e;
      paths.push_back(t.path());
      job.files.push_back(std::move(t));
    }
  TempFile script;
  if (auto e = script.create("plot", build_script(f, terminal, paths)); !e.empty()) return e;
  job.script_path = script.path();
  job.files.push_back(std::move(script));
  return "";
}

// ---- running gnuplot -----------------------------------------------------

// posix_spawn's errors for a program that is not there to start: the
// sentence then says how to install it.
std::string start_failure(const std::string& failure, int start_error) {
  if (start_error == ENOENT || start_error == EACCES || start_error == ENOTDIR) return kMissing;
  return failure;
}

Run run_once(const std::vector<std::string>& argv) {
  Run run = posix::run_to_end(argv, kRunLimit, "gnuplot");
  run.failure = start_failure(run.failure, run.start_error);
  return run;
}

// gnuplot reports `"file" line 7: message` after echoing the command; the
// last such line is the error that stopped it.
std::string error_sentence(const std::string& err, int status) {
  std::string located, last;
  size_t start = 0;
  while (start < err.size()) {
    size_t end = err.find('\n', start);
    if (end == std::string::npos) end = err.size();
    std::string_view line(err.data() + start, end - start);
    start = end + 1;
    if (const size_t at = line.rfind("\" line "); at != std::string_view::npos) {
      size_t i = at + 7;
      while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
      if (i > at + 7 && line.substr(i, 2) == ": ") {
        located = std::string(line.substr(i + 2));
        continue;
      }
    }
    const auto text = line.find_first_not_of(" \t^");
    if (text != std::string_view::npos) last = std::string(line.substr(text));
  }
  if (!located.empty()) return "gnuplot: " + located;
  if (!last.empty()) return "gnuplot: " + last;
  if (WIFSIGNALED(status))
    return "gnuplot was killed by signal " + std::to_string(WTERMSIG(status));
  return "gnuplot failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
}

}  // namespace

// ---- the long-lived window process ---------------------------------------

struct Gnuplot::Window {
  posix::Child child;
  std::string pending;
  long renders = 0;
  std::vector<TempFile> files;  // the shown figure's, read again on zoom or resize

  ~Window() {
    if (child.pid < 0) return;
    child.in.reset();  // end of input: gnuplot exits, a persist window stays
    posix::stop(child.pid, std::chrono::seconds(2));
  }

  bool alive() const { return posix::running(child.pid); }

  std::string start(const std::string& exe) {
    // Its own process group: Ctrl-C at the prompt interrupts a simulation,
    // not the plot window.
    const std::string e = posix::start_child({exe, "-d"}, "gnuplot", true, child);
    return start_failure(e, child.start_error);
  }

  bool send(const std::string& text) { return posix::send_all(child.in.fd, text); }

  // Reads what is there; false at end of file.
  bool drain() { return posix::read_available(child.err.fd, pending); }

  // Waits for the line `marker <errno>`; the messages before it go to
  // `messages`. "" or why gnuplot did not answer.
  std::string await(const std::string& marker, int& error_number, std::string& messages) {
    const auto deadline = std::chrono::steady_clock::now() + kWindowLimit;
    for (;;) {
      const bool open = drain();
      for (size_t at = pending.find(marker); at != std::string::npos;
           at = pending.find(marker, at + 1)) {
        if (at != 0 && pending[at - 1] != '\n') continue;
        const size_t end = pending.find('\n', at);
        if (end == std::string::npos) break;
        error_number = std::atoi(pending.c_str() + at + marker.size());
        messages = pending.substr(0, at);
        pending.erase(0, end + 1);
        return "";
      }
      if (!open) {
        messages = pending;
        return "gnuplot stopped";
      }
      const auto left = posix::time_left(deadline);
      if (left.count() <= 0)
        return "gnuplot did not answer within " +
               std::to_string(std::chrono::seconds(kWindowLimit).count()) + " s";
      if (!posix::wait_readable(child.err.fd, left))
        return std::string("cannot read gnuplot's messages: ") + std::strerror(errno);
    }
  }
};

// ---- Gnuplot ---------------------------------------------------------------

Gnuplot::Gnuplot(std::string executable) : executable_(std::move(executable)) {}
Gnuplot::~Gnuplot() = default;

std::optional<std::string> Gnuplot::find() {
  const char* path = std::getenv("PATH");
  std::string_view dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  for (;;) {
    const size_t colon = dirs.find(':');
    std::string dir(dirs.substr(0, colon));
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/gnuplot";
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    if (colon == std::string_view::npos) return std::nullopt;
    dirs.remove_prefix(colon + 1);
  }
}

std::string Gnuplot::executable(std::string& error) {
  if (executable_.empty())
    if (auto found = find()) executable_ = *found;
  if (executable_.empty() || ::access(executable_.c_str(), X_OK) != 0) {
    error = kMissing;
    return "";
  }
  return executable_;
}

bool Gnuplot::has_terminal(const std::string& name) {
  if (!terminals_) {
    terminals_.emplace();
    std::string error;
    const std::string exe = executable(error);
    if (exe.empty()) return false;
    // `set terminal` pages its list; the variable does not.
    const Run run = run_once({exe, "-d", "-e", "print GPVAL_TERMINALS"});
    size_t i = 0;
    const std::string& s = run.err;
    while (i < s.size()) {
      while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
      size_t j = i;
      while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      if (j > i) terminals_->push_back(s.substr(i, j - i));
      i = j;
    }
  }
  return std::find(terminals_->begin(), terminals_->end(), name) != terminals_->end();
}

std::string Gnuplot::script(const Figure& figure, const Target& target,
                            const std::vector<std::string>& data_files) const {
  std::string error, terminal;
  if (target.kind == Output::Window) {
    const bool qt = !terminals_ || std::find(terminals_->begin(), terminals_->end(), "qt") !=
                                       terminals_->end();
    terminal = window_terminal(qt ? "qt" : "x11", target);
  } else {
    terminal = file_or_text_terminal(target, console(), error);
    if (terminal.empty()) throw std::invalid_argument(error);
  }
  return build_script(figure, terminal, data_files);
}

std::string Gnuplot::render_text(const Figure& figure, const Target& target, std::string& text) {
  text.clear();
  if (auto e = check(figure); !e.empty()) return e;
  std::string error;
  Target t = target;
  t.kind = target.kind == Output::File ? Output::File : Output::Terminal;
  const std::string terminal = file_or_text_terminal(t, console(), error);
  if (terminal.empty()) return error;
  const std::string exe = executable(error);
  if (exe.empty()) return error;
  Job job;
  if (auto e = prepare(figure, terminal, job); !e.empty()) return e;
  Run run = run_once({exe, "-d", job.script_path});
  if (!run.failure.empty()) return run.failure;
  if (!posix::succeeded(run.status)) return error_sentence(run.err, run.status);
  text = std::move(run.out);
  if (draws_characters(terminal)) {
    // Multiplot sends a form feed even with `nofeed`, and the last line
    // comes without its line break.
    std::erase(text, '\f');
    if (!text.empty() && text.back() != '\n') text += '\n';
  }
  return "";
}

std::string Gnuplot::render(const Figure& figure, const Target& target, std::ostream& text_out) {
  switch (target.kind) {
    case Output::File: {
      if (auto e = check_writable(target.path); !e.empty()) return e;
      std::string bytes;
      if (auto e = render_text(figure, target, bytes); !e.empty()) return e;
      // Written here rather than by gnuplot: nothing half-drawn is left
      // behind, and a failure says why in our words.
      return write_file(target.path, bytes);
    }
    case Output::Terminal: {
      std::string text;
      if (auto e = render_text(figure, target, text); !e.empty()) return e;
      text_out << text << std::flush;
      return "";
    }
    case Output::Window: break;
  }
  if (auto e = check(figure); !e.empty()) return e;
  std::string error;
  if (executable(error).empty()) return error;
  for (const char* name : {"qt", "x11"})
    if (display_available() && has_terminal(name))
      return render_window(figure, window_terminal(name, target));
  Target text_target;
  text_target.kind = Output::Terminal;
  return render(figure, text_target, text_out);
}

std::string Gnuplot::render_window(const Figure& figure, const std::string& terminal) {
  std::string error;
  const std::string exe = executable(error);
  if (exe.empty()) return error;
  Job job;
  if (auto e = prepare(figure, terminal, job); !e.empty()) return e;

  std::string messages;
  int error_number = 0;
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (!window_ || !window_->alive()) {
      window_ = std::make_unique<Window>();
      if (auto e = window_->start(exe); !e.empty()) {
        window_.reset();
        return e;
      }
    }
    window_->drain();
    window_->pending.clear();  // messages since the last render are stale
    const std::string marker = "clyde-done " + std::to_string(++window_->renders) + " ";
    // An error inside `load` abandons the rest of the file only, and
    // GPVAL_ERRNO says whether one happened.
    const std::string commands = "reset errors\nload " + gnuplot_quote(job.script_path) +
                                 "\nprint sprintf('" + marker + "%d', GPVAL_ERRNO)\n";
    if (!window_->send(commands)) {
      window_.reset();  // it died since alive(); start another once
      continue;
    }
    if (auto e = window_->await(marker, error_number, messages); !e.empty()) {
      window_.reset();
      if (messages.empty()) return e;
      return error_sentence(messages, 0);
    }
    // The window keeps reading the data to redraw; the previous ones go.
    window_->files = std::move(job.files);
    if (error_number != 0) return error_sentence(messages, 0);
    return "";
  }
  return "gnuplot stopped before reading the plot";
}

}  // namespace clyde::interp
