// The whole-session fuzz harness (session_harness.hpp). What it bounds and
// why:
// - Time: a simulation or macro loop may legitimately run as long as the
//   user asked (`algor euler 1e-9` then `simu 0 100`); the user stops it with
//   Ctrl-C, which sets Session::interrupt_flag(). The watchdog does the same
//   once the input has used kCpuBudget of the fuzzing thread's CPU time, and
//   no further line is run. An input that then still does not return (a
//   loop that ignores the interrupt) is a hang libFuzzer reports.
// - Files: the session runs in a scratch directory reset for every input, so
//   that inputs are independent and reproducible; lines that could name a
//   file elsewhere are skipped (is_confined).
// - Work that cannot be interrupted: large spring beams are not loaded
//   (is_quick).
// - Processes: plotting is off and gnuplot cannot be found, so `hcopy` and
//   the plot commands exercise everything up to starting gnuplot; the
//   figure and its gnuplot script are then built by the harness itself.
#include "tests/fuzz/session_harness.hpp"

#include <pthread.h>
#include <time.h>

#include <array>
#include <cctype>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <ostream>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "blocks/registry.hpp"
#include "interpreter/plot/gnuplot.hpp"
#include "interpreter/session/session.hpp"
#include "lang/ast.hpp"
#include "lang/source.hpp"

namespace clyde::fuzz {
namespace {

namespace fs = std::filesystem;

constexpr std::chrono::nanoseconds kCpuBudget = std::chrono::milliseconds(500);

// The fixed files of the scratch directory: small systems of every kind the
// commands can meet (continuous with a state and parameters, discrete with
// TSAMP, connecting, with switching for events, an arm table for the native
// arm), command files defining macros or running commands (one running
// itself), data for `import` and a parameter file for `get`.
struct FixedFile {
  const char* name;
  const char* text;
};
constexpr std::array kFixedFiles = {
    FixedFile{"decay.t",
              "\" x' = -k x\n"
              "CONTINUOUS SYSTEM decay\nSTATE x\nDER dx\nOUTPUT x\nTIME t\n"
              "dx = -k*x\nk: 2\nx: 1\nEND\n"},
    FixedFile{"lag.t",
              "CONTINUOUS SYSTEM lag\nINPUT u\nOUTPUT y\nSTATE x\nDER dx\nTIME t\n"
              "dx = (k*u - x)/tau\ny = x\nk: 1\ntau: 2\nx: 0\nu: 1\nEND\n"},
    FixedFile{"feed.t", "CONNECTING SYSTEM feed\nu[lag] = gain*x[decay]\ngain: 0.5\nEND\n"},
    FixedFile{"pi.t",
              "CONTINUOUS SYSTEM proc\nINPUT u\nOUTPUT y\nSTATE x\nDER dx\n"
              "dx = (u - x)/2\ny = x\nEND\n\n"
              "DISCRETE SYSTEM pi\nINPUT yr y\nOUTPUT u\nSTATE i\nNEW ni\nTIME t\nTSAMP ts\n"
              "INITIAL\nki = k*h/ti\nSORT\ne = yr - y\nv = k*e + i\n"
              "u = IF v < -ulim THEN -ulim ELSE IF v > ulim THEN ulim ELSE v\n"
              "ni = i + ki*e\nts = t + h\nk: 1\nti: 5\nh: 0.2\nulim: 2\nyr: 1\nEND\n\n"
              "CONNECTING SYSTEM loop\nu[proc] = u[pi]\ny[pi] = y[proc]\nEND\n"},
    FixedFile{"bounce.t",
              "\" a ball on a floor: switching, so roots and events\n"
              "CONTINUOUS SYSTEM bounce\nSTATE h v\nDER dh dv\nOUTPUT h\n"
              "dh = v\ndv = IF h > 0 THEN -g ELSE -g - c*h - d*v\n"
              "g: 9.81\nc: 1e4\nd: 10\nh: 1\nv: 0\nEND\n"},
    FixedFile{"two.dh",
              "\" a planar two-link arm\ngravity 0 -9.8 0\n"
              "R   0.5  0     0 0     1    -0.25  0  0  0   1*0.5^2/12   1*0.5^2/12\n"
              "R   0.4  0     0 0     0.5  -0.2   0  0  0   0.5*0.4^2/12 0.5*0.4^2/12\n"},
    FixedFile{"pd.t",
              "CONNECTING SYSTEM pd\ntau1[arm] = kp*(ref1 - q1[arm]) - kd*qd1[arm]\n"
              "tau2[arm] = kp*(ref2 - q2[arm]) - kd*qd2[arm]\n"
              "kp: 200\nkd: 20\nref1: 0.5\nref2: -0.5\nEND\n"},
    FixedFile{"run_decay.t",
              "MACRO run_decay rate file\nsyst decay\npar k: rate\nsimu 0 1 0.25\n"
              "export file\ndisp k x\nEND\n"},
    FixedFile{"macros.t",
              "MACRO sweep\nsyst decay\nfor k = 1 to 3\npar k: k\nsimu 0 1 0.5\n"
              "write 'k =' k 'x(1) =' x\nnext k\nEND\n"
              "MACRO halve tf: 8\nsyst decay\nlet t = tf\nlabel again\nlet t = t/2\nsimu 0 t\n"
              "if x < 0.1 goto again\nwrite 'x(' t ') =' x\nEND\n"
              "MACRO twice name: decay\nsyst $name\nsimu 0 1\nsimu cont 2\ndisp runs\nEND\n"},
    FixedFile{"script.t", "syst decay lag feed\nstore x y\nsimu 0 2 0.1\ndisp x y\n"},
    FixedFile{"again.t", "\" a command file that runs itself\nwrite 'again'\nagain\n"},
    FixedFile{"measured.csv", "t,x\n0,1\n0.5,0.6\n1,0.37\n1.5,0.22\n2,0.14\n"},
    FixedFile{"k.par", "par k[decay]: 3\ninit x[decay]: 0.5\n"},
};

// Commands that read or write no file: a '/' in them is division or text.
// Any other line (syst, get, save, export, import, hcopy, list, a macro
// call or definition, whose arguments may reach such commands) is skipped
// when it holds a '/'.
bool is_confined(std::string_view line) {
  if (line.find('/') == std::string_view::npos) return true;
  size_t b = line.find_first_not_of(" \t");
  if (b == std::string_view::npos) return true;
  size_t e = b;
  while (e < line.size() && (std::isalnum(static_cast<unsigned char>(line[e])) || line[e] == '_')) ++e;
  const std::string verb = ast::lower(std::string(line.substr(b, e - b)));
  static constexpr std::array<std::string_view, 22> kNoFiles = {
      "par",  "init", "store", "simu", "algor", "error", "disp", "plot", "show", "ashow", "axes",
      "split", "text", "freq", "let",  "write", "for",   "next", "if",   "goto", "label", "help"};
  for (std::string_view v : kNoFiles)
    if (verb == v) return true;
  return false;
}

// The spring beams' set-up (springbeam, beam_springs) factors dense
// matrices of their mode count (O(n^3): `syst springbeam(4096)` takes 9 s
// in Release, far more under the sanitizers) and is not interruptible, as
// a load is not; lines that could ask for more than kMaxBeamModes modes,
// or for a count through `$`, are skipped so that inputs stay quick.
constexpr unsigned long kMaxBeamModes = 256;

bool is_quick(std::string_view line) {
  const std::string l = ast::lower(std::string(line));
  if (l.find("springbeam") == std::string::npos && l.find("beam_springs") == std::string::npos)
    return true;
  if (l.find('$') != std::string::npos) return false;
  // The block reads its count with strtod: "2e3" and "0x1000" count too.
  for (size_t i = 0; i < l.size(); ++i)
    if (std::isdigit(static_cast<unsigned char>(l[i])) && !(std::strtod(l.c_str() + i, nullptr) <= kMaxBeamModes))
      return false;
  return true;
}

// Output nobody reads: the formatting runs, the bytes go nowhere.
class NullBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return c == traits_type::eof() ? 0 : c; }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

// Interrupts the running session, as Ctrl-C would, once the fuzzing
// thread has used its CPU budget for the current input.
class Watchdog {
 public:
  Watchdog() : thread_([this] { watch(); }) { thread_.detach(); }

  void begin(interp::Session& s) {
    std::lock_guard lock(mutex_);
    if (pthread_getcpuclockid(pthread_self(), &clock_) != 0)
      throw std::runtime_error("no CPU clock for the fuzzing thread");
    deadline_ = cpu_time() + kCpuBudget;
    session_ = &s;
    spent_ = false;
  }
  void end() {
    std::lock_guard lock(mutex_);
    session_ = nullptr;
  }
  bool spent() const { return spent_.load(); }

 private:
  std::chrono::nanoseconds cpu_time() const {
    timespec ts{};
    clock_gettime(clock_, &ts);
    return std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec);
  }
  [[noreturn]] void watch() {
    for (;;) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      std::lock_guard lock(mutex_);
      if (!session_ || cpu_time() < deadline_) continue;
      // Set again and again: a new simulation clears the flag when it starts.
      spent_ = true;
      session_->interrupt_flag() = true;
    }
  }

  std::mutex mutex_;
  interp::Session* session_ = nullptr;
  clockid_t clock_{};
  std::chrono::nanoseconds deadline_{};
  std::atomic<bool> spent_{false};
  std::thread thread_;
};

struct Fixture {
  fs::path dir;
  Watchdog* watchdog = nullptr;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void write_fixed_files(const fs::path& dir) {
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) fs::remove_all(e.path());
  for (const FixedFile& f : kFixedFiles) {
    std::ofstream out(dir / f.name, std::ios::binary);
    out << f.text;
    if (!out) throw std::runtime_error("cannot write " + (dir / f.name).string());
  }
}

}  // namespace

const fs::path& prepare_session_fixture() {
  Fixture& f = fixture();
  if (!f.dir.empty()) return f.dir;
  blocks::register_all();
  std::string tmpl = (fs::temp_directory_path() / "clyde-session-fuzz-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot make a scratch directory");
  f.dir = tmpl;
  write_fixed_files(f.dir);
  std::atexit([] {
    std::error_code ec;
    fs::remove_all(fixture().dir, ec);
  });
  setenv("CLYDE_PATH", f.dir.c_str(), 1);
  setenv("CLYDE_PLOT", "none", 1);
  setenv("PATH", "", 1);  // no gnuplot to start
  f.watchdog = new Watchdog;  // lives as long as the process (its thread is detached)
  return f.dir;
}

bool run_session_input(const uint8_t* data, size_t size) {
  Fixture& f = fixture();
  prepare_session_fixture();
  write_fixed_files(f.dir);
  // Inside the scratch directory only while the input runs: the fuzzer's
  // own paths (corpus, inputs to replay, artifacts) stay relative to where
  // it was started.
  const fs::path caller_dir = fs::current_path();
  fs::current_path(f.dir);
  // CLYDE_FUZZ_ECHO=1 shows each line and what the session said (to see
  // what a regression input does); otherwise the output goes nowhere.
  const bool echo = std::getenv("CLYDE_FUZZ_ECHO") != nullptr;
  NullBuffer sink;
  std::ostream out(echo ? std::cerr.rdbuf() : &sink), err(echo ? std::cerr.rdbuf() : &sink);
  interp::Session session(out, err);
  f.watchdog->begin(session);
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  int number = 0;
  for (size_t pos = 0; pos <= text.size() && !session.stopped() && !f.watchdog->spent();) {
    size_t end = text.find_first_of("\r\n", pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++number;
    if (!is_confined(line) || !is_quick(line)) {
      if (echo) std::cerr << "(skipped: a path or a large beam) " << line << '\n';
      continue;
    }
    if (echo) std::cerr << "> " << line << '\n';
    session.run_commands(std::make_shared<const Source>("<fuzz>", std::string(line), number), true);
  }
  // What hcopy would hand gnuplot, short of starting it: the figure of the
  // plot state over the kept runs (some of its curves' runs may be gone)
  // and its script.
  if (!f.watchdog->spent() && !session.plot().empty()) {
    const interp::Figure figure = session.plot().figure(session.runs());
    std::vector<std::string> data;
    for (const interp::Panel& p : figure.panels)
      for (size_t i = 0; i < p.series.size(); ++i) data.push_back("series" + std::to_string(data.size()));
    interp::Target target;
    target.kind = interp::Output::File;
    target.path = "figure.svg";
    (void)interp::Gnuplot().script(figure, target, data);
  }
  f.watchdog->end();
  fs::current_path(caller_dir);
  return !f.watchdog->spent();
}

}  // namespace clyde::fuzz
