// Rendering a Figure with gnuplot. User text reaches gnuplot only inside
// string literals that nothing expands, with enhanced text off; data goes
// through temporary files; gnuplot starts by posix_spawn, never a shell.
#include "interpreter/gnuplot.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace clyde::interp {
namespace {

constexpr const char* kMissing = "gnuplot is not installed (Debian package gnuplot-nox)";
constexpr int kFileWidth = 800, kFileHeight = 600;
constexpr auto kRunLimit = std::chrono::seconds(60);     // one render of a file or text
constexpr auto kWindowLimit = std::chrono::seconds(30);  // qt's first window starts slowly

// ---- text --------------------------------------------------------------

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Length of the valid UTF-8 sequence starting at text[i], or 0.
size_t utf8_length(std::string_view text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[i + k]); };
  const unsigned char c = byte(0);
  const size_t n = c >= 0xc2 && c <= 0xdf   ? 2
                   : c >= 0xe0 && c <= 0xef ? 3
                   : c >= 0xf0 && c <= 0xf4 ? 4
                                            : 0;
  if (n == 0 || i + n > text.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((byte(k) & 0xc0) != 0x80) return 0;
  // Overlong forms, UTF-16 surrogates and code points above U+10FFFF.
  if ((c == 0xe0 && byte(1) < 0xa0) || (c == 0xed && byte(1) >= 0xa0) ||
      (c == 0xf0 && byte(1) < 0x90) || (c == 0xf4 && byte(1) >= 0x90))
    return 0;
  return n;
}

// Text to be shown: gnuplot copies label bytes into its output as they are,
// and an SVG holding a control character or broken UTF-8 is not XML, so
// those become '?'. Line breaks and tabs stay; carriage returns go.
std::string printable(std::string_view text) {
  std::string out;
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if (c == '\n' || c == '\t' || (c >= 0x20 && c != 0x7f)) out += static_cast<char>(c);
      else if (c != '\r') out += '?';
      ++i;
    } else if (size_t n = utf8_length(text, i)) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      out += '?';
      ++i;
    }
  }
  return out;
}

std::string label(std::string_view text) { return gnuplot_quote(printable(text)); }

// Shortest text that reads back as the same double; locale-independent.
std::string number(double x) {
  if (!std::isfinite(x)) return "NaN";  // gnuplot skips the point
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string data_text(const Series& s) {
  std::string out;
  out.reserve(s.x.size() * 24);
  for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    out += number(s.x[i]);
    out += ' ';
    out += number(s.y[i]);
    out += '\n';
  }
  return out;
}

// ---- colours -----------------------------------------------------------

// Okabe-Ito's colour-blind-safe set without its yellow, plus a brown.
constexpr unsigned kPalette[] = {0x0072b2, 0xd55e00, 0x009e73, 0xcc79a7,
                                 0xe69f00, 0x56b4e9, 0x000000, 0x8c564b};
constexpr unsigned kFaded = 0xd0;  // the light grey earlier runs tend to

// Run `age` back: 40% of the way to light grey, then 64%, 78%, ...
std::string shade(int index, int age) {
  const unsigned base = kPalette[static_cast<unsigned>(index) % std::size(kPalette)];
  const double t = 1 - std::pow(0.6, std::max(age, 0));
  char buf[16];
  unsigned channel[3];
  for (int k = 0; k < 3; ++k) {
    const double c = (base >> (16 - 8 * k)) & 0xff;
    channel[k] = static_cast<unsigned>(std::lround(c + (kFaded - c) * t));
  }
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", channel[0], channel[1], channel[2]);
  return buf;
}

// ---- figure checks and axes ---------------------------------------------

bool has_finite_point(const Series& s) {
  for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) return true;
  return false;
}

std::string check_range(const std::optional<std::pair<double, double>>& r, const char* axis,
                        size_t panel) {
  if (!r) return "";
  if (!std::isfinite(r->first) || !std::isfinite(r->second) || r->first == r->second)
    return "panel " + std::to_string(panel + 1) + ": the " + axis + " axis range [" +
           number(r->first) + ", " + number(r->second) + "] is empty";
  return "";
}

std::string check(const Figure& f) {
  if (f.rows < 1 || f.cols < 1 || f.rows > 16 || f.cols > 16)
    return "a figure needs 1 to 16 rows and columns, not " + std::to_string(f.rows) + "x" +
           std::to_string(f.cols);
  const size_t room = static_cast<size_t>(f.rows * f.cols);
  if (f.panels.size() > room)
    return "the figure has " + std::to_string(f.panels.size()) + " panels, but a " +
           std::to_string(f.rows) + "x" + std::to_string(f.cols) + " layout has room for " +
           std::to_string(room);
  for (size_t p = 0; p < f.panels.size(); ++p) {
    for (const Series& s : f.panels[p].series)
      if (s.x.size() != s.y.size())
        return "series '" + s.label + "' has " + std::to_string(s.x.size()) + " x values but " +
               std::to_string(s.y.size()) + " y values";
    if (auto e = check_range(f.panels[p].xrange, "x", p); !e.empty()) return e;
    if (auto e = check_range(f.panels[p].yrange, "y", p); !e.empty()) return e;
  }
  return "";
}

using Range = std::optional<std::pair<double, double>>;

bool within(const Range& r, double v) {
  return !r || (v >= std::min(r->first, r->second) && v <= std::max(r->first, r->second));
}

// gnuplot refuses to autoscale an axis when no point at all is visible
// ("all points y value undefined!"), which an empty panel or AXES away from
// the data would cause; such an axis gets the data's extent, or [0, 1].
void fill_ranges(const Panel& panel, Range& xr, Range& yr) {
  xr = panel.xrange;
  yr = panel.yrange;
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (const Series& s : panel.series)
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      const double x = s.x[i], y = s.y[i];
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      if (within(xr, x) && within(yr, y)) return;
      x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
      y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
    }
  const auto extent = [](double lo, double hi) -> std::pair<double, double> {
    if (!(lo <= hi)) return {0, 1};
    if (lo == hi) return {lo - 1, hi + 1};
    return {lo, hi};
  };
  if (!xr) xr = extent(x_lo, x_hi);
  if (!yr) yr = extent(y_lo, y_hi);
}

std::string set_range(const char* axis, const Range& r) {
  if (!r) return std::string("set ") + axis + "range [*:*]\n";
  return std::string("set ") + axis + "range [" + number(r->first) + ":" + number(r->second) +
         "]\n";
}

// ---- devices -----------------------------------------------------------

struct TermSize {
  int cols = 79, rows = 24, cell_w = 8, cell_h = 16;
};

TermSize terminal_size() {
  TermSize t;
  winsize ws{};
  if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0 && ws.ws_row > 1) {
    t.cols = ws.ws_col;
    t.rows = ws.ws_row - 1;  // the prompt that follows stays on screen
    if (ws.ws_xpixel > 0 && ws.ws_ypixel > 0) {
      t.cell_w = std::max(1, ws.ws_xpixel / ws.ws_col);
      t.cell_h = std::max(1, ws.ws_ypixel / ws.ws_row);
    }
  }
  return t;
}

bool sixel_wanted() {
  const char* s = std::getenv("CLYDE_SIXEL");
  return s && std::string_view(s) == "1";
}

std::string size_option(int w, int h) {
  return " size " + std::to_string(w) + "," + std::to_string(h);
}

// The `set terminal` line for a text or file target; "" with `error` set
// for a file name whose extension names no format.
std::string file_or_text_terminal(const Target& t, std::string& error) {
  if (t.kind == Output::Terminal) {
    const TermSize ts = terminal_size();
    const int cols = t.width > 0 ? t.width : ts.cols, rows = t.height > 0 ? t.height : ts.rows;
    if (sixel_wanted())
      return "set terminal sixelgd" + size_option(cols * ts.cell_w, rows * ts.cell_h) +
             " noenhanced";
    const bool colour = t.colour ? *t.colour : isatty(STDOUT_FILENO) == 1;
    return "set terminal dumb" + size_option(cols, rows) + " nofeed noenhanced" +
           (colour ? " ansi" : " mono");
  }
  const int w = t.width > 0 ? t.width : kFileWidth, h = t.height > 0 ? t.height : kFileHeight;
  const std::string ext = lower(std::filesystem::path(t.path).extension().string());
  if (ext == ".svg")
    return "set terminal svg" + size_option(w, h) + " noenhanced background rgb 'white'";
  if (ext == ".png")
    return "set terminal pngcairo" + size_option(w, h) + " noenhanced background rgb 'white'";
  if (ext == ".pdf")  // a pixel is taken as a PostScript point, so text keeps its size
    return "set terminal pdfcairo size " + number(w / 72.0) + "in," + number(h / 72.0) +
           "in noenhanced";
  error = t.path.empty() ? std::string("no file name given for the plot")
                         : "cannot tell the format of '" + t.path +
                               "' from its extension: use .svg, .png or .pdf";
  return "";
}

std::string window_terminal(const std::string& name, const Target& t) {
  std::string line = "set terminal " + name + " 0 persist noenhanced title 'Clyde'";
  if (t.width > 0 && t.height > 0) line += size_option(t.width, t.height);
  return line;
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

// ---- the script ----------------------------------------------------------

std::string text_setting(const char* what, const std::string& text) {
  if (text.empty()) return std::string("unset ") + what + "\n";
  return std::string("set ") + what + " " + label(text) + "\n";
}

std::string build_script(const Figure& f, const std::string& terminal,
                         const std::vector<std::string>& data_files) {
  size_t total = 0;
  for (const Panel& p : f.panels) total += p.series.size();
  if (data_files.size() < total)
    throw std::invalid_argument("gnuplot script: " + std::to_string(total) + " series but " +
                                std::to_string(data_files.size()) + " data files");

  // A previous failed render may have left the window process in multiplot.
  std::string s = "# Clyde figure\nunset multiplot\nreset\nset encoding utf8\n";
  s += terminal + "\n";
  // Enhanced text would read @ ^ _ { } & \ in labels as markup.
  s += "set termoption noenhanced\n";
  s += "set multiplot layout " + std::to_string(f.rows) + "," + std::to_string(f.cols);
  if (!f.title.empty()) s += " title " + label(f.title);
  s += "\n";

  const bool dumb = terminal.rfind("set terminal dumb", 0) == 0;
  size_t file = 0;
  const Panel empty;
  for (size_t p = 0; p < static_cast<size_t>(f.rows * f.cols); ++p) {
    const Panel& panel = p < f.panels.size() ? f.panels[p] : empty;
    s += "# panel " + std::to_string(p + 1) + "\n";
    s += text_setting("title", panel.title) + text_setting("xlabel", panel.xlabel) +
         text_setting("ylabel", panel.ylabel);
    Range xr, yr;
    fill_ranges(panel, xr, yr);
    s += set_range("x", xr) + set_range("y", yr);
    // In characters a grid is a field of dots that hides the curves.
    s += dumb ? "unset grid\n" : "set grid lc rgb '#dddddd'\n";
    const bool any_label = std::any_of(panel.series.begin(), panel.series.end(),
                                       [](const Series& x) { return !x.label.empty(); });
    s += any_label ? "set key top right noautotitle\n" : "unset key\n";

    // Colours by position among series of the same age; earlier runs are
    // drawn first so that the latest lies on top.
    struct Item {
      const Series* series;
      std::string file, colour;
    };
    std::vector<Item> items;
    std::vector<int> next_of_age;
    for (const Series& x : panel.series) {
      const size_t age = static_cast<size_t>(std::max(x.age, 0));
      if (next_of_age.size() <= age) next_of_age.resize(age + 1, 0);
      const int index = x.colour >= 0 ? x.colour : next_of_age[age]++;
      items.push_back({&x, data_files[file++], shade(index, x.age)});
    }
    std::stable_sort(items.begin(), items.end(),
                     [](const Item& a, const Item& b) { return a.series->age > b.series->age; });

    std::vector<std::string> clauses;
    // Something drawn must come first: gnuplot 5.4 fails an assertion on a
    // plot of key entries alone.
    if (std::none_of(items.begin(), items.end(),
                     [](const Item& i) { return has_finite_point(*i.series); }))
      clauses.push_back("NaN notitle");  // axes only
    for (const Item& item : items) {
      const Series& x = *item.series;
      const std::string style = " with lines lw " + std::string(x.age > 0 ? "1" : "2") +
                                " lc rgb '" + item.colour + "'";
      const std::string title =
          x.label.empty() ? " notitle" : " title " + label(x.label) + " noenhanced";
      if (has_finite_point(x))
        clauses.push_back(gnuplot_quote(item.file) + " using 1:2" + style + title);
      else if (!x.label.empty())  // nothing to draw, but the legend still names it
        clauses.push_back("keyentry" + style + title);
    }
    s += "plot ";
    for (size_t i = 0; i < clauses.size(); ++i) s += (i ? ", \\\n     " : "") + clauses[i];
    s += "\n";
  }
  s += "unset multiplot\n";
  return s;
}

// ---- files -------------------------------------------------------------

std::string temp_dir() {
  const char* t = std::getenv("TMPDIR");
  std::error_code ec;
  auto dir = std::filesystem::absolute(t && *t ? t : "/tmp", ec);
  return ec ? std::string("/tmp") : dir.string();
}

// A temporary file removed with the object.
class TempFile {
 public:
  TempFile() = default;
  TempFile(TempFile&& o) noexcept : path_(std::move(o.path_)) { o.path_.clear(); }
  TempFile& operator=(TempFile&& o) noexcept {
    if (this != &o) {
      remove();
      path_ = std::move(o.path_);
      o.path_.clear();
    }
    return *this;
  }
  ~TempFile() { remove(); }

  // Creates a fresh file holding `content`; "" or why not.
  std::string create(std::string_view stem, std::string_view content) {
    const std::string dir = temp_dir();
    std::string name = dir + "/clyde-" + std::string(stem) + "-XXXXXX";
    int fd = mkostemp(name.data(), O_CLOEXEC);
    if (fd < 0)
      return "cannot create a temporary file in '" + dir + "': " + std::strerror(errno);
    path_ = name;
    for (size_t done = 0; done < content.size();) {
      ssize_t n = ::write(fd, content.data() + done, content.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int e = errno;
        ::close(fd);
        return "cannot write the temporary file '" + path_ + "': " + std::strerror(e);
      }
      done += static_cast<size_t>(n);
    }
    if (::close(fd) != 0)
      return "cannot write the temporary file '" + path_ + "': " + std::strerror(errno);
    return "";
  }
  const std::string& path() const { return path_; }

 private:
  void remove() {
    if (!path_.empty()) ::unlink(path_.c_str());
    path_.clear();
  }
  std::string path_;
};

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

// ---- processes -----------------------------------------------------------

struct Fd {
  int fd = -1;
  Fd() = default;
  explicit Fd(int f) : fd(f) {}
  Fd(Fd&& o) noexcept : fd(o.fd) { o.fd = -1; }
  Fd& operator=(Fd&& o) noexcept {
    if (this != &o) {
      reset();
      fd = o.fd;
      o.fd = -1;
    }
    return *this;
  }
  ~Fd() { reset(); }
  void reset() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
};

bool make_pipe(Fd& read_end, Fd& write_end) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return false;
  read_end = Fd(fds[0]);
  write_end = Fd(fds[1]);
  return true;
}

// Starts argv[0] (a path) with stdin, stdout and stderr taken from the
// given descriptors (-1: /dev/null); the pid, or -1 with `error` set.
pid_t spawn(const std::vector<std::string>& argv, int in, int out, int err, bool own_group,
            int& error) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const int fds[3] = {in, out, err};
  for (int i = 0; i < 3; ++i) {
    if (fds[i] >= 0) posix_spawn_file_actions_adddup2(&actions, fds[i], i);
    else posix_spawn_file_actions_addopen(&actions, i, "/dev/null", i ? O_WRONLY : O_RDONLY, 0);
  }
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 34))
  // Descriptors the rest of Clyde opened without O_CLOEXEC stay ours.
  posix_spawn_file_actions_addclosefrom_np(&actions, 3);
#endif
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults, none;
  sigemptyset(&defaults);
  for (int sig : {SIGPIPE, SIGINT, SIGQUIT, SIGTERM, SIGHUP}) sigaddset(&defaults, sig);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setsigmask(&attr, &none);
  short flags = POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK;
  if (own_group) {
    // Ctrl-C at the prompt interrupts a simulation, not the plot window.
    flags |= POSIX_SPAWN_SETPGROUP;
    posix_spawnattr_setpgroup(&attr, 0);
  }
  posix_spawnattr_setflags(&attr, flags);

  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  error = posix_spawn(&pid, argv[0].c_str(), &actions, &attr, args.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  return error == 0 ? pid : -1;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

std::string start_failure(const std::string& exe, int error) {
  if (error == ENOENT || error == EACCES || error == ENOTDIR) return kMissing;
  return "cannot start gnuplot (" + exe + "): " + std::strerror(error);
}

struct Run {
  std::string failure;  // could not start or did not finish
  int status = 0;
  std::string out, err;
};

// Runs argv to the end, collecting its output; stdin is /dev/null.
Run run_once(const std::vector<std::string>& argv) {
  Run run;
  Fd out_r, out_w, err_r, err_w;
  if (!make_pipe(out_r, out_w) || !make_pipe(err_r, err_w)) {
    run.failure = std::string("cannot create a pipe: ") + std::strerror(errno);
    return run;
  }
  int error = 0;
  const pid_t pid = spawn(argv, -1, out_w.fd, err_w.fd, false, error);
  out_w.reset();
  err_w.reset();
  if (pid < 0) {
    run.failure = start_failure(argv[0], error);
    return run;
  }
  pollfd fds[2] = {{out_r.fd, POLLIN, 0}, {err_r.fd, POLLIN, 0}};
  std::string* sinks[2] = {&run.out, &run.err};
  const auto deadline = std::chrono::steady_clock::now() + kRunLimit;
  char buf[65536];
  while (fds[0].fd >= 0 || fds[1].fd >= 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      ::kill(pid, SIGKILL);
      run.failure = "gnuplot did not finish within " +
                    std::to_string(std::chrono::seconds(kRunLimit).count()) + " s";
      break;
    }
    if (poll(fds, 2, static_cast<int>(left.count())) < 0) {
      if (errno == EINTR) continue;
      ::kill(pid, SIGKILL);
      run.failure = std::string("cannot read gnuplot's output: ") + std::strerror(errno);
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = ::read(fds[i].fd, buf, sizeof buf);
      if (n > 0) sinks[i]->append(buf, static_cast<size_t>(n));
      else if (n == 0 || errno != EINTR) fds[i].fd = -1;
    }
  }
  run.status = wait_for(pid);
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

bool succeeded(int status) { return WIFEXITED(status) && WEXITSTATUS(status) == 0; }

}  // namespace

std::string gnuplot_quote(std::string_view text) {
  std::string out = "'";
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\'') {
      // Doubling fails where a literal starts with a quote or quotes run
      // together (gnuplot 5.4 reads '''' as two empty strings), so each
      // quote comes from a double-quoted piece.
      out += "'.\"'\".'";
    } else if (c == 0) {
      // No path or C string holds one; gnuplot would end the string there.
    } else if (c < 0x20 || c == 0x7f) {
      // A raw line break would end the command; "\ooo" is only read in
      // double quotes, where nothing else of ours ever goes.
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\%03o", c);
      out += "'.\"";
      out += buf;
      out += "\".'";
    } else if (c == '\\' && i + 1 < text.size() && (text[i + 1] == 'U' || text[i + 1] == 'u')) {
      // gnuplot 6 reads \U+hhhh even in single quotes; apart, they stay text.
      out += "\\'.'";
    } else {
      out += static_cast<char>(c);
    }
  }
  out += "'";
  return out;
}

// ---- the long-lived window process ---------------------------------------

struct Gnuplot::Window {
  pid_t pid = -1;
  Fd in;   // commands (a socket, so that a dead reader gives EPIPE, not SIGPIPE)
  Fd err;  // its messages, non-blocking
  std::string pending;
  long renders = 0;
  std::vector<TempFile> files;  // the shown figure's, read again on zoom or resize

  ~Window() {
    if (pid < 0) return;
    in.reset();  // end of input: gnuplot exits, a persist window stays
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (waitpid(pid, nullptr, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid, SIGTERM);
        wait_for(pid);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  bool alive() const { return pid > 0 && waitpid(pid, nullptr, WNOHANG) == 0; }

  std::string start(const std::string& exe) {
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
      return std::string("cannot create a socket: ") + std::strerror(errno);
    in = Fd(sv[0]);
    Fd child_in(sv[1]), err_w;
    if (!make_pipe(err, err_w)) return std::string("cannot create a pipe: ") + std::strerror(errno);
    int error = 0;
    pid = spawn({exe, "-d"}, child_in.fd, -1, err_w.fd, true, error);
    if (pid < 0) return start_failure(exe, error);
    fcntl(err.fd, F_SETFL, fcntl(err.fd, F_GETFL) | O_NONBLOCK);
    return "";
  }

  bool send(const std::string& text) {
    for (size_t done = 0; done < text.size();) {
      const ssize_t n = ::send(in.fd, text.data() + done, text.size() - done, MSG_NOSIGNAL);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      done += static_cast<size_t>(n);
    }
    return true;
  }

  // Reads what is there; false at end of file.
  bool drain() {
    char buf[4096];
    for (;;) {
      const ssize_t n = ::read(err.fd, buf, sizeof buf);
      if (n > 0) pending.append(buf, static_cast<size_t>(n));
      else if (n == 0) return false;
      else return errno == EAGAIN || errno == EINTR;
    }
  }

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
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0)
        return "gnuplot did not answer within " +
               std::to_string(std::chrono::seconds(kWindowLimit).count()) + " s";
      pollfd p{err.fd, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left.count())) < 0 && errno != EINTR)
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
    terminal = file_or_text_terminal(target, error);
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
  const std::string terminal = file_or_text_terminal(t, error);
  if (terminal.empty()) return error;
  const std::string exe = executable(error);
  if (exe.empty()) return error;
  Job job;
  if (auto e = prepare(figure, terminal, job); !e.empty()) return e;
  Run run = run_once({exe, "-d", job.script_path});
  if (!run.failure.empty()) return run.failure;
  if (!succeeded(run.status)) return error_sentence(run.err, run.status);
  text = std::move(run.out);
  if (terminal.rfind("set terminal dumb", 0) == 0) {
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
