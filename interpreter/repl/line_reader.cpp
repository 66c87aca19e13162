// LineReader on libedit's native API (<histedit.h>). libedit reads keys
// through our own function so that Ctrl-C, window size changes and Ctrl-Z
// are seen race-free while waiting for a key, and the history file is ours.
#include "interpreter/repl/line_reader.hpp"

#include <fcntl.h>
#include <histedit.h>
#include <langinfo.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <clocale>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cwchar>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <utility>

namespace clyde::interp {

namespace {

// ---- Signals, handled only inside LineReader::read --------------------------

volatile sig_atomic_t g_sigint = 0;
volatile sig_atomic_t g_sigwinch = 0;
volatile sig_atomic_t g_sigcont = 0;
// For the SIGTSTP handler: the terminal and its modes before editing began.
int g_tty_fd = -1;
struct termios g_cooked_modes;
bool g_have_cooked_modes = false;
struct sigaction g_tstp_action;

void on_sigint(int) { g_sigint = 1; }
void on_sigwinch(int) { g_sigwinch = 1; }

// Ctrl-Z while editing: give the shell back the terminal modes it expects,
// stop, and on SIGCONT put the editing modes back and have the line redrawn.
// Only async-signal-safe calls.
void on_sigtstp(int) {
  const int saved_errno = errno;
  struct termios editing_modes;
  const bool have_editing = g_tty_fd >= 0 && tcgetattr(g_tty_fd, &editing_modes) == 0;
  if (have_editing && g_have_cooked_modes) tcsetattr(g_tty_fd, TCSADRAIN, &g_cooked_modes);
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  sigaction(SIGTSTP, &default_action, nullptr);
  sigset_t tstp;
  sigemptyset(&tstp);
  sigaddset(&tstp, SIGTSTP);
  raise(SIGTSTP);                          // pending: blocked inside its handler
  sigprocmask(SIG_UNBLOCK, &tstp, nullptr);  // stops here until SIGCONT
  sigprocmask(SIG_BLOCK, &tstp, nullptr);
  sigaction(SIGTSTP, &g_tstp_action, nullptr);
  if (have_editing) tcsetattr(g_tty_fd, TCSADRAIN, &editing_modes);
  g_sigcont = 1;
  errno = saved_errno;
}

// Installs the handlers for one read() and restores the caller's on exit.
// The signals stay blocked except inside ppoll() in read_key, so a handler
// never runs in the middle of libedit's own work (or of a Completer).
class SignalScope {
 public:
  explicit SignalScope(int tty_fd) {
    sigset_t block;
    sigemptyset(&block);
    for (int sig : {SIGINT, SIGWINCH, SIGTSTP}) sigaddset(&block, sig);
    sigprocmask(SIG_BLOCK, &block, &wait_mask_);
    g_sigint = 0;
    g_sigwinch = 0;
    g_sigcont = 0;
    g_tty_fd = tty_fd;
    g_have_cooked_modes = tty_fd >= 0 && tcgetattr(tty_fd, &g_cooked_modes) == 0;

    // An ignored SIGINT stays ignored; a SIGTSTP that is ignored or caught
    // by the program is left alone.
    int_ = install(SIGINT, on_sigint, old_int_, [](const struct sigaction& old) {
      return (old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_IGN;
    });
    winch_ = install(SIGWINCH, on_sigwinch, old_winch_,
                     [](const struct sigaction&) { return true; });
    tstp_ = install(SIGTSTP, on_sigtstp, old_tstp_, [](const struct sigaction& old) {
      return !(old.sa_flags & SA_SIGINFO) && old.sa_handler == SIG_DFL;
    });
    if (tstp_) sigaction(SIGTSTP, nullptr, &g_tstp_action);
  }
  ~SignalScope() {
    if (tstp_) sigaction(SIGTSTP, &old_tstp_, nullptr);
    if (winch_) sigaction(SIGWINCH, &old_winch_, nullptr);
    if (int_) sigaction(SIGINT, &old_int_, nullptr);
    g_tty_fd = -1;
    // A Ctrl-C still pending now came after the line ended: it goes to the
    // caller's handler.
    sigprocmask(SIG_SETMASK, &wait_mask_, nullptr);
  }
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;

  // The caller's mask: what ppoll() waits with.
  const sigset_t& wait_mask() const { return wait_mask_; }

 private:
  template <class Wanted>
  static bool install(int sig, void (*handler)(int), struct sigaction& old, Wanted wanted) {
    if (sigaction(sig, nullptr, &old) != 0 || !wanted(old)) return false;
    struct sigaction ours {};
    ours.sa_handler = handler;
    sigemptyset(&ours.sa_mask);
    for (int s : {SIGINT, SIGWINCH, SIGTSTP}) sigaddset(&ours.sa_mask, s);
    return sigaction(sig, &ours, nullptr) == 0;
  }

  sigset_t wait_mask_;
  struct sigaction old_int_ {}, old_winch_ {}, old_tstp_ {};
  bool int_ = false, winch_ = false, tstp_ = false;
};

// ---- Text helpers -----------------------------------------------------------

// Characters (not bytes) in `s` in the current locale; an undecodable byte
// counts as one, as libedit treats it.
size_t char_count(std::string_view s) {
  size_t count = 0;
  std::mbstate_t state{};
  for (size_t i = 0; i < s.size(); ++count) {
    const size_t k = std::mbrlen(s.data() + i, s.size() - i, &state);
    if (k == 0 || k == static_cast<size_t>(-1) || k == static_cast<size_t>(-2)) {
      state = std::mbstate_t{};
      ++i;
    } else {
      i += k;
    }
  }
  return count;
}

std::string common_prefix(const std::vector<std::string>& words) {
  std::string prefix = words.front();
  for (const std::string& w : words) {
    size_t n = 0;
    while (n < prefix.size() && n < w.size() && prefix[n] == w[n]) ++n;
    prefix.resize(n);
  }
  // Never end inside a UTF-8 sequence.
  while (!prefix.empty() && (static_cast<unsigned char>(prefix.back()) & 0xC0) == 0x80) {
    size_t lead = prefix.size() - 1;
    while (lead > 0 && (static_cast<unsigned char>(prefix[lead]) & 0xC0) == 0x80) --lead;
    std::mbstate_t state{};
    const size_t k = std::mbrlen(prefix.data() + lead, prefix.size() - lead, &state);
    if (k == prefix.size() - lead) break;
    prefix.resize(lead);
  }
  return prefix;
}

// How a candidate is shown in a listing: without quotes, and for a path only
// its last component (with a directory's '/'), as bash does.
std::string display_name(std::string s) {
  if (!s.empty() && (s.front() == '"' || s.front() == '\'')) {
    const char quote = s.front();
    s.erase(0, 1);
    if (!s.empty() && s.back() == quote) s.pop_back();
  }
  const size_t end = !s.empty() && s.back() == '/' ? s.size() - 1 : s.size();
  if (end == 0) return s;
  const size_t slash = s.rfind('/', end - 1);
  return slash == std::string::npos ? s : s.substr(slash + 1);
}

std::vector<std::string> read_lines(const std::string& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) lines.push_back(line);
  return lines;
}

// libedit decodes multibyte input with the C library's LC_CTYPE; a program
// that never called setlocale() is in "C", where every non-ASCII byte would
// be dropped. Only a UTF-8 environment is taken up: in it the <cctype>
// classification of single bytes is the same as in "C".
void use_environment_utf8_ctype() {
  const char* current = std::setlocale(LC_CTYPE, nullptr);
  if (!current || (std::strcmp(current, "C") != 0 && std::strcmp(current, "POSIX") != 0)) return;
  const std::string saved = current;
  if (!std::setlocale(LC_CTYPE, "")) return;
  if (std::strcmp(nl_langinfo(CODESET), "UTF-8") != 0) std::setlocale(LC_CTYPE, saved.c_str());
}

}  // namespace

// ---- Free functions ---------------------------------------------------------

size_t completion_word_start(const std::string& line, size_t cursor) {
  cursor = std::min(cursor, line.size());
  size_t start = 0;
  char quote = 0;
  size_t quote_at = 0;
  for (size_t i = 0; i < cursor; ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
      quote_at = i;
    } else if (std::strchr(" \t:=,;()[]", c)) {
      start = i + 1;
    }
  }
  return quote ? quote_at : start;
}

std::vector<std::string> complete_file_names(const std::string& prefix) {
  namespace fs = std::filesystem;
  const size_t slash = prefix.rfind('/');
  const std::string dir_part = slash == std::string::npos ? "" : prefix.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? prefix : prefix.substr(slash + 1);
  std::string dir = dir_part.empty() ? "." : dir_part;
  if (dir.starts_with("~/")) {
    const char* home = std::getenv("HOME");
    if (!home || !*home) return {};
    dir = std::string(home) + dir.substr(1);
  }
  std::vector<std::string> names;
  std::error_code ec;
  fs::directory_iterator it(dir, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!name.starts_with(base)) continue;
    if (name.starts_with('.') && !base.starts_with('.')) continue;
    std::error_code type_ec;
    const bool directory = it->is_directory(type_ec);  // follows symbolic links
    names.push_back(dir_part + name + (directory ? "/" : ""));
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string default_history_path() {
  if (const char* path = std::getenv("CLYDE_HISTORY")) return path;
  const char* home = std::getenv("HOME");
  if (!home || !*home) return "";
  return std::string(home) + "/.clyde_history";
}

// ---- LineReader -------------------------------------------------------------

struct LineReader::Impl {
  std::string program;
  std::string history_path;
  Completer completer;
  EditLine* el = nullptr;
  History* history = nullptr;
  int fd = STDIN_FILENO;
  bool tty = false;
  // Where read_key reads from: on a terminal, a second, non-blocking open
  // of it. Ctrl-C makes the kernel flush the terminal's input, so a key that
  // ppoll() reported may be gone by the read(), which must not then block
  // (with SIGINT blocked, until the next key). O_NONBLOCK on stdin itself
  // would be shared with the shell.
  int read_fd = STDIN_FILENO;

  std::string prompt;
  // Set by Ctrl-C; read_key then fails so that el_gets() returns.
  bool interrupted = false;
  // The mask to wait for keys with (the caller's), while read() runs.
  const sigset_t* wait_mask = nullptr;
  // The line and cursor a Tab left with several candidates: a Tab finding
  // them unchanged is the second one in a row and lists the candidates.
  std::optional<std::pair<std::string, size_t>> after_tab;

  std::string last_entry;  // the newest history entry
  size_t file_lines = 0;   // lines in the history file, as far as we know

  ~Impl() {
    if (el) el_end(el);
    if (history) history_end(history);
    if (read_fd != fd) ::close(read_fd);
    try {
      trim_history_file();
    } catch (...) {
      // A history file that cannot be trimmed only grows; nothing is lost.
    }
  }

  static Impl& of(EditLine* el) {
    void* data = nullptr;
    el_get(el, EL_CLIENTDATA, &data);
    return *static_cast<Impl*>(data);
  }

  void load_history() {
    history_fn(H_SETSIZE, static_cast<int>(history_limit));
    history_fn(H_SETUNIQUE, 1);
    if (history_path.empty()) return;
    const std::vector<std::string> lines = read_lines(history_path);
    file_lines = lines.size();
    const size_t first = lines.size() > history_limit ? lines.size() - history_limit : 0;
    for (size_t i = first; i < lines.size(); ++i) history_fn(H_ENTER, lines[i].c_str());
    if (!lines.empty()) last_entry = lines.back();
  }

  template <class... Args>
  void history_fn(int op, Args... args) {
    HistEvent ev;
    ::history(history, &ev, op, args...);
  }

  void remember(const std::string& line) {
    if (line.find_first_not_of(" \t") == std::string::npos || line == last_entry) return;
    history_fn(H_ENTER, line.c_str());
    last_entry = line;
    // A line with a quoted newline (Ctrl-V Ctrl-J) would come back as two.
    if (history_path.empty() || line.find_first_of("\r\n") != std::string::npos) return;
    // Appended at once so that a crash loses nothing, and so that sessions
    // running side by side do not overwrite each other's lines.
    const int out = ::open(history_path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0600);
    if (out < 0) return;
    const std::string record = line + '\n';
    const bool ok = ::write(out, record.data(), record.size()) == static_cast<ssize_t>(record.size());
    ::close(out);
    if (ok && ++file_lines > 2 * history_limit) trim_history_file();
  }

  // Keeps the newest history_limit lines; written aside and renamed, so a
  // crash leaves the old file or the new one, never half of one.
  void trim_history_file() {
    if (history_path.empty()) return;
    std::vector<std::string> lines = read_lines(history_path);
    file_lines = lines.size();
    if (lines.size() <= history_limit) return;
    const std::string temp = history_path + ".tmp" + std::to_string(::getpid());
    const int out = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (out < 0) return;
    std::string text;
    for (size_t i = lines.size() - history_limit; i < lines.size(); ++i) text += lines[i] + '\n';
    const bool ok = ::write(out, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    if (::close(out) == 0 && ok && std::rename(temp.c_str(), history_path.c_str()) == 0) {
      file_lines = history_limit;
    } else {
      std::remove(temp.c_str());
    }
  }

  // Tab: see the header.
  unsigned char complete() {
    const LineInfo* info = el_line(el);
    const std::string line(info->buffer, static_cast<size_t>(info->lastchar - info->buffer));
    const size_t cursor = static_cast<size_t>(info->cursor - info->buffer);
    const size_t start = completion_word_start(line, cursor);
    const std::string word = line.substr(start, cursor - start);

    std::vector<std::string> candidates = completer ? completer(line, cursor) : std::vector<std::string>{};
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    if (candidates.empty()) {
      after_tab.reset();
      return CC_REFRESH_BEEP;
    }
    std::string insert = candidates.size() == 1 ? candidates.front() : common_prefix(candidates);
    if (candidates.size() == 1 && !insert.ends_with('/')) insert += ' ';
    if (candidates.size() == 1 || (insert != word && insert.size() >= word.size())) {
      el_deletestr(el, static_cast<int>(char_count(word)));
      if (!insert.empty()) el_insertstr(el, insert.c_str());
      if (candidates.size() == 1) {
        after_tab.reset();
      } else {
        const LineInfo* now = el_line(el);
        after_tab.emplace(std::string(now->buffer, static_cast<size_t>(now->lastchar - now->buffer)),
                          static_cast<size_t>(now->cursor - now->buffer));
      }
      return CC_REFRESH;
    }
    if (after_tab && after_tab->first == line && after_tab->second == cursor) return list(candidates);
    after_tab.emplace(line, cursor);
    return CC_REFRESH_BEEP;
  }

  // Prints the candidates in columns below the line (column by column, as
  // bash does), asking first when there are many; libedit then redraws the
  // prompt and the line under them.
  unsigned char list(const std::vector<std::string>& candidates) {
    constexpr size_t ask_above = 100;
    std::vector<std::string> names;
    size_t width = 0;
    for (const std::string& c : candidates) {
      names.push_back(display_name(c));
      width = std::max(width, char_count(names.back()));
    }
    int columns = 0;
    if (el_get(el, EL_GETTC, "co", &columns, nullptr) != 0 || columns <= 0) columns = 80;
    std::FILE* out = stdout;
    if (names.size() > ask_above) {
      std::fprintf(out, "\nDisplay all %zu possibilities? (y or n) ", names.size());
      std::fflush(out);
      wchar_t answer = 0;
      if (el_wgetc(el, &answer) != 1 || (answer != L'y' && answer != L'Y')) {
        std::fputs("\n", out);
        return CC_REDISPLAY;
      }
    }
    const size_t column = width + 2;
    const size_t per_row = std::max<size_t>(1, (static_cast<size_t>(columns) + 2) / column);
    const size_t rows = (names.size() + per_row - 1) / per_row;
    std::string text = "\n";
    for (size_t r = 0; r < rows; ++r) {
      for (size_t c = 0; c < per_row; ++c) {
        const size_t i = c * rows + r;
        if (i >= names.size()) break;
        text += names[i];
        if (i + rows < names.size()) text.append(column - char_count(names[i]), ' ');
      }
      text += '\n';
    }
    std::fputs(text.c_str(), out);
    std::fflush(out);
    return CC_REDISPLAY;
  }

  static char* prompt_of(EditLine* el) { return of(el).prompt.data(); }

  static unsigned char on_complete_key(EditLine* el, int) {
    try {
      return of(el).complete();
    } catch (...) {
      // An exception must not cross libedit's C frames; the Tab just fails.
      return CC_ERROR;
    }
  }

  // Ctrl-C (read_key returns it on SIGINT): move to the end of the line so
  // that "^C" is printed after it; the next read_key fails and ends el_gets().
  static unsigned char on_interrupt_key(EditLine* el, int) {
    of(el).interrupted = true;
    const LineInfoW* info = el_wline(el);
    el_cursor(el, static_cast<int>(info->lastchar - info->cursor));
    return CC_CURSOR;
  }

  // libedit's key reader, replaced. libedit's own either gives up the line
  // on any interrupted read() (a window resize would end it) or, with
  // EL_SIGNAL, hooks the signals itself, passes each on with kill(0, sig) to
  // the whole process group and unhooks after the first; and a Ctrl-C just
  // before its read() would wait for the next key. This one waits with the
  // signals unblocked only inside ppoll(). Decodes multibyte characters as
  // libedit's does.
  static int read_key(EditLine* el, wchar_t* out) {
    Impl& m = of(el);
    *out = L'\0';
    char bytes[MB_LEN_MAX];
    size_t used = 0;
    for (;;) {
      if (m.interrupted) {
        errno = EINTR;
        return -1;
      }
      if (g_sigint) {
        g_sigint = 0;
        m.interrupted = true;
        *out = L'\x03';
        return 1;
      }
      if (g_sigwinch) {
        g_sigwinch = 0;
        el_resize(el);
      }
      if (g_sigcont) {
        g_sigcont = 0;
        el_set(el, EL_REFRESH);
      }
      struct pollfd wait_for {m.read_fd, POLLIN, 0};
      if (ppoll(&wait_for, 1, nullptr, m.wait_mask) < 0) {
        if (errno == EINTR) continue;
        return -1;
      }
      const ssize_t n = ::read(m.read_fd, bytes + used, 1);
      if (n < 0) {
        if (errno == EINTR) continue;
        if (errno == EAGAIN || errno == EWOULDBLOCK) {
          // Flushed by a Ctrl-C: wait again; but a terminal gone away must
          // not make this spin.
          if (wait_for.revents & (POLLHUP | POLLERR | POLLNVAL)) return 0;
          continue;
        }
        return -1;
      }
      if (n == 0) return 0;
      ++used;
      for (;;) {
        std::mbstate_t state{};
        wchar_t wc = 0;
        const size_t k = std::mbrtowc(&wc, bytes, used, &state);
        if (k == static_cast<size_t>(-2)) {  // incomplete: read on
          if (used >= sizeof bytes) used = 0;
          break;
        }
        if (k == static_cast<size_t>(-1)) {
          // Invalid: dropped, but its last byte may begin the next character.
          if (used > 1) {
            bytes[0] = bytes[used - 1];
            used = 1;
            continue;
          }
          used = 0;
          break;
        }
        *out = wc;
        return 1;
      }
    }
  }
};

LineReader::LineReader(std::string program_name, std::string history_path, Completer completer)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.program = std::move(program_name);
  m.history_path = std::move(history_path);
  m.completer = std::move(completer);
  use_environment_utf8_ctype();  // before el_init, which looks at it
  m.fd = fileno(stdin);
  m.tty = isatty(m.fd) == 1;
  if (m.tty) {
    char name[256];
    if (ttyname_r(m.fd, name, sizeof name) == 0) {
      const int private_fd = ::open(name, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
      if (private_fd >= 0) m.read_fd = private_fd;
    }
  }

  m.history = history_init();
  if (!m.history) throw std::runtime_error("cannot initialise the line editor's history");
  m.load_history();

  m.el = el_init(m.program.c_str(), stdin, stdout, stderr);
  if (!m.el) throw std::runtime_error("cannot initialise the line editor");
  el_set(m.el, EL_CLIENTDATA, &m);
  el_set(m.el, EL_EDITOR, "emacs");
  el_set(m.el, EL_PROMPT, &Impl::prompt_of);
  el_set(m.el, EL_HIST, ::history, m.history);
  el_set(m.el, EL_GETCFN, &Impl::read_key);
  // The wide el_wset keeps these names as given; the narrow el_set copies
  // them and never frees the copies.
  el_wset(m.el, EL_ADDFN, L"clyde-complete", L"Complete the word before the cursor",
          &Impl::on_complete_key);
  el_wset(m.el, EL_ADDFN, L"clyde-interrupt", L"Discard the line", &Impl::on_interrupt_key);
  // Beyond libedit's emacs map (which has ^R incremental search, ^W, both
  // forms of the arrows, Home and End): Tab and Ctrl-C are ours; ^U kills
  // back to the start of the line as in bash (libedit's kills the whole
  // line); and keys some terminals send that libedit binds only when the
  // terminfo entry names them.
  static const char* const bindings[][2] = {
      {"^I", "clyde-complete"},
      {"^C", "clyde-interrupt"},
      {"^U", "vi-kill-line-prev"},
      {"\033[3~", "ed-delete-next-char"},
      {"\033[1~", "ed-move-to-beg"},
      {"\033[4~", "ed-move-to-end"},
      {"\033[1;5C", "em-next-word"},
      {"\033[1;5D", "ed-prev-word"},
      {"\033[1;3C", "em-next-word"},
      {"\033[1;3D", "ed-prev-word"},
  };
  for (const auto& [key, function] : bindings) el_set(m.el, EL_BIND, key, function, nullptr);
}

LineReader::~LineReader() = default;

std::optional<std::string> LineReader::read(const std::string& prompt) {
  Impl& m = *impl_;
  // The program may write through std::cout unsynchronised with stdio.
  std::cout.flush();
  std::fflush(stdout);
  m.prompt = prompt;
  SignalScope signals(m.tty ? m.fd : -1);
  m.wait_mask = &signals.wait_mask();
  struct ClearMask {
    Impl& m;
    ~ClearMask() { m.wait_mask = nullptr; }
  } clear_mask{m};
  for (;;) {
    m.interrupted = false;
    m.after_tab.reset();
    // Editing modes before the prompt appears, not at the first key, so
    // that keys typed just after it are never echoed by the terminal too.
    if (m.tty) el_set(m.el, EL_PREP_TERM, 1);
    int count = 0;
    const char* text = el_gets(m.el, &count);
    if (m.interrupted) {
      std::fputs("^C\n", stdout);
      std::fflush(stdout);
      continue;
    }
    if (!text || count <= 0) {
      // Ctrl-D leaves the cursor after libedit's "^D"; the caller's next
      // output starts on a line of its own.
      if (m.tty) {
        std::fputs("\n", stdout);
        std::fflush(stdout);
      }
      return std::nullopt;
    }
    std::string line(text, static_cast<size_t>(count));
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    m.remember(line);
    return line;
  }
}

}  // namespace clyde::interp
