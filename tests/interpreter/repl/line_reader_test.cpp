// LineReader typed at through a pseudo-terminal (line_reader_demo, and the
// clyde binary's prompt), plus its completion helpers called directly. Each
// test has its own directory, history file and $HOME.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <termios.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "interpreter/repl/line_reader.hpp"
#include "tests/e2e/pty_runner.hpp"

namespace clyde::test {
namespace {

namespace fs = std::filesystem;
using clyde::interp::complete_file_names;
using clyde::interp::completion_word_start;
using clyde::interp::default_history_path;

constexpr const char* kPrompt = "demo> ";
constexpr const char* kUp = "\x1b[A";
constexpr const char* kCtrlC = "\x03";
constexpr const char* kCtrlD = "\x04";

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/clyde_repl_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  void touch(const fs::path& relative) { std::ofstream(dir_ / relative) << "x\n"; }

  fs::path dir_;
};

class LineReaderPty : public TempDir {
 protected:
  fs::path history() const { return dir_ / "history"; }

  // The demo on a fresh terminal, at its first prompt.
  std::unique_ptr<PtyProcess> start(const std::string& binary = LINE_READER_DEMO,
                                    const char* prompt = kPrompt) {
    PtyOptions options;
    options.cwd = dir_;
    options.env = {{"TERM", "xterm"},     {"HOME", dir_.string()},
                   {"LC_ALL", "C.UTF-8"}, {"CLYDE_HISTORY", history().string()},
                   {"EDITRC", std::nullopt}, {"CLYDE_PATH", std::nullopt}};
    auto p = std::make_unique<PtyProcess>(std::vector<std::string>{binary}, options);
    expect(*p, prompt);
    return p;
  }

  void expect(PtyProcess& p, const std::string& text) {
    EXPECT_TRUE(p.expect(text)) << "waiting for \"" << text << "\"; output:\n"
                                << p.printable_output();
  }

  // Types a line at the prompt and waits for the demo's echo of it and the
  // next prompt.
  void enter(PtyProcess& p, const std::string& keys, const std::string& echoed) {
    p.type(keys + "\r");
    expect(p, "got: " + echoed + "\r\n");
    expect(p, kPrompt);
  }

  // At the prompt: a Ctrl-D typed ahead while the terminal is still in its
  // ordinary mode is the kernel's end-of-file, which reaches libedit as a
  // NUL once the editing mode is on.
  void end_with_ctrl_d(PtyProcess& p) {
    p.type(kCtrlD);
    EXPECT_EQ(p.wait_exit(), std::optional<int>(0)) << p.printable_output();
  }
};

TEST_F(LineReaderPty, EnterReturnsTheLine) {
  auto p = start();
  enter(*p, "hello world", "hello world");
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, TabCompletesAUniqueWordAndAddsASpace) {
  auto p = start();
  enter(*p, "sim\t", "simu ");
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, TabInsertsTheCommonPrefix) {
  auto p = start();
  enter(*p, "the\t", "theta");
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, SecondTabListsTheCandidates) {
  auto p = start();
  p->type("the\t\t");
  expect(*p, "thetadot1");
  // One row of the list, in columns: the words, separated by blanks only.
  const std::string& out = p->output();
  const size_t row = out.find("\ntheta1");
  ASSERT_NE(row, std::string::npos) << p->printable_output();
  std::istringstream words(out.substr(row + 1, out.find("\r\n", row) - row - 1));
  EXPECT_EQ(std::vector<std::string>(std::istream_iterator<std::string>(words), {}),
            (std::vector<std::string>{"theta1", "theta2", "thetadot1"}))
      << p->printable_output();
  // The prompt and the line come back under the list, and editing goes on.
  expect(*p, std::string(kPrompt) + "theta");
  enter(*p, "2", "theta2");
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, FileNamesComplete) {
  touch("data file.csv");
  fs::create_directory(dir_ / "subdir");
  touch("subdir/inner.t");
  auto p = start();
  enter(*p, "export da\t", "export \"data file.csv\" ");
  // A directory gets its '/' and no space, so that completion can go on.
  enter(*p, "export sub\t", "export subdir/");
  enter(*p, "export sub\tin\t", "export subdir/inner.t ");
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, ManyCandidatesAskBeforeListing) {
  for (int i = 0; i < 120; ++i) touch("f" + std::to_string(1000 + i));
  auto p = start();
  p->type("f1\t\t");
  expect(*p, "Display all 120 possibilities? (y or n) ");
  p->type("n");
  expect(*p, std::string(kPrompt) + "f1");
  EXPECT_EQ(p->output().find("f1119"), std::string::npos) << p->printable_output();
  p->type("\t");
  expect(*p, "Display all 120 possibilities? (y or n) ");
  p->type("y");
  expect(*p, "f1119");
  expect(*p, std::string(kPrompt) + "f1");
  enter(*p, "05", "f105");
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, HistoryComesBackInTheNextSession) {
  {
    auto p = start();
    enter(*p, "par k: 3", "par k: 3");
    enter(*p, "", "");           // empty: not kept
    enter(*p, "par k: 3", "par k: 3");  // a repeat: not kept twice
    end_with_ctrl_d(*p);
  }
  EXPECT_EQ(read_file(history()), "par k: 3\n");
  auto p = start();
  enter(*p, kUp, "par k: 3");
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, UpAndDownWalkTheHistory) {
  auto p = start();
  enter(*p, "one", "one");
  enter(*p, "two", "two");
  enter(*p, std::string(kUp) + kUp, "one");
  enter(*p, std::string(kUp) + kUp + "\x1b[B", "one");  // "one" is now newest
  // Application-mode arrows (ESC O A) too.
  enter(*p, "\x1bOA\x1bOA", "two");
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, CtrlRSearchesTheHistory) {
  auto p = start();
  enter(*p, "alpha one", "alpha one");
  enter(*p, "beta", "beta");
  enter(*p, "\x12" "alp", "alpha one");
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, HistoryFileKeepsTheNewest1000Lines) {
  {
    std::ofstream out(history());
    for (int i = 0; i < 1500; ++i) out << "line " << i << "\n";
  }
  auto p = start();
  enter(*p, kUp, "line 1499");
  end_with_ctrl_d(*p);
  std::ifstream in(history());
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 1000u);
  EXPECT_EQ(lines.front(), "line 500");
  EXPECT_EQ(lines.back(), "line 1499");
}

TEST_F(LineReaderPty, CtrlCDiscardsTheLineAndPromptsAgain) {
  auto p = start();
  p->type("abc");
  expect(*p, "abc");
  p->type(kCtrlC);
  expect(*p, "^C\r\n");
  expect(*p, kPrompt);
  enter(*p, "def", "def");
  end_with_ctrl_d(*p);
  EXPECT_EQ(p->output().find("got: abc"), std::string::npos) << p->printable_output();
  EXPECT_EQ(p->output().find("program handler"), std::string::npos) << p->printable_output();
}

TEST_F(LineReaderPty, CtrlCInTheMiddleOfTheLine) {
  auto p = start();
  p->type("abcdef\x1b[D\x1b[D\x1b[D");
  expect(*p, "abcdef");
  p->type(kCtrlC);
  expect(*p, "^C\r\n");
  expect(*p, kPrompt);
  enter(*p, "x", "x");
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, OutsideReadCtrlCReachesTheProgramsHandler) {
  auto p = start();
  p->type("!wait\r");
  expect(*p, "waiting\r\n");
  p->type(kCtrlC);
  expect(*p, "program handler");
  expect(*p, kPrompt);
  enter(*p, "still here", "still here");
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, CtrlDAtAnEmptyPromptEndsWithStatus0) {
  auto p = start();
  p->type(kCtrlD);
  EXPECT_EQ(p->wait_exit(), std::optional<int>(0));
  EXPECT_NE(p->output().find("bye"), std::string::npos) << p->printable_output();
}

TEST_F(LineReaderPty, CtrlDOnALineDoesNotEnd) {
  auto p = start();
  enter(*p, "ab\x04", "ab");
  enter(*p, "ab\x01\x04", "b");  // at the start of the line: deletes a character
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, EditingKeys) {
  auto p = start();
  enter(*p, "world\x01hello \x05!", "hello world!");  // Ctrl-A, Ctrl-E
  enter(*p, "one two\x17three", "one three");          // Ctrl-W
  enter(*p, "junk\x15kept", "kept");                  // Ctrl-U
  enter(*p, "abc\x1b[D\x1b[D\x1b[3~", "ac");          // Left, Delete
  enter(*p, "bc\x1b[1~a\x1b[4~d", "abcd");             // Home, End (console form)
  enter(*p, "x y\x1b[1;5Dz", "x zy");                 // Ctrl-Left
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, NonAsciiInput) {
  auto p = start();
  enter(*p, "th\xc3\xa9ta \xe2\x86\x92 1", "th\xc3\xa9ta \xe2\x86\x92 1");
  enter(*p, "\xc3\xa9\x7f" "e", "e");  // Backspace removes the whole character
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, ContinuationPrompt) {
  auto p = start();
  p->type("abc\\\r");
  expect(*p, std::string(clyde::interp::LineReader::continuation_prompt));
  enter(*p, "def", "abcdef");
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, TerminalIsInEditingModeOnlyWhileReading) {
  auto p = start();
  struct termios modes {};
  ASSERT_EQ(tcgetattr(p->master(), &modes), 0);
  EXPECT_EQ(modes.c_lflag & (ICANON | ECHO), 0u);
  p->type("!wait\r");
  expect(*p, "waiting\r\n");
  ASSERT_EQ(tcgetattr(p->master(), &modes), 0);
  EXPECT_EQ(modes.c_lflag & (ICANON | ECHO), static_cast<tcflag_t>(ICANON | ECHO));
  p->type(kCtrlC);
  expect(*p, kPrompt);
  end_with_ctrl_d(*p);
}

// The test's pty is the demo's whole session, an orphaned process group in
// which the kernel does not stop anyone; Ctrl-Z still runs LineReader's
// handler, which must leave the line as it was.
TEST_F(LineReaderPty, CtrlZKeepsTheLine) {
  auto p = start();
  p->type("ab");
  expect(*p, "ab");
  p->type("\x1a");
  enter(*p, "c", "abc");
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, AWindowResizeKeepsTheLine) {
  auto p = start();
  p->type("ab");
  expect(*p, "ab");
  p->resize(30, 100);
  enter(*p, "c", "abc");
  end_with_ctrl_d(*p);
}

TEST_F(LineReaderPty, NoHistoryFileWhenThePathIsEmpty) {
  PtyOptions options;
  options.cwd = dir_;
  options.env = {{"TERM", "xterm"}, {"HOME", dir_.string()}, {"CLYDE_HISTORY", ""}};
  PtyProcess p({LINE_READER_DEMO}, options);
  expect(p, kPrompt);
  enter(p, "x", "x");
  end_with_ctrl_d(p);
  EXPECT_FALSE(fs::exists(dir_ / ".clyde_history"));
  EXPECT_FALSE(fs::exists(history()));
}

// The real prompt on a terminal: it runs a command and ends at `stop`.
TEST_F(LineReaderPty, ClydePromptOnATerminal) {
  auto p = start(CLYDE_BINARY, "> ");
  p->type("stop\r");
  EXPECT_EQ(p->wait_exit(), std::optional<int>(0)) << p->printable_output();
}

// ---- The helpers, called directly -------------------------------------------

TEST(CompletionWordStart, AfterBlanksAndPunctuation) {
  EXPECT_EQ(completion_word_start("", 0), 0u);
  EXPECT_EQ(completion_word_start("sim", 3), 0u);
  EXPECT_EQ(completion_word_start("disp the", 8), 5u);
  EXPECT_EQ(completion_word_start("par k: th", 9), 7u);
  EXPECT_EQ(completion_word_start("par k[arm", 9), 6u);
  EXPECT_EQ(completion_word_start("disp the", 6), 5u);  // the cursor ends the word
  EXPECT_EQ(completion_word_start("export out/a-b.csv", 18), 7u);
}

TEST(CompletionWordStart, AnOpenQuoteStartsTheWord) {
  EXPECT_EQ(completion_word_start("export \"my fi", 13), 7u);
  EXPECT_EQ(completion_word_start("export \"a b\" c", 14), 13u);
  EXPECT_EQ(completion_word_start("x 'a b", 6), 2u);
}

class FileNames : public TempDir {
 protected:
  void SetUp() override {
    TempDir::SetUp();
    touch("data file.csv");
    touch("data2.csv");
    touch(".hidden");
    fs::create_directory(dir_ / "dir");
    touch("dir/in.t");
    fs::create_symlink(dir_ / "dir", dir_ / "link");
  }
};

TEST_F(FileNames, MatchByPrefixWithTheDirectoryAsTyped) {
  const std::string d = dir_.string() + "/";
  EXPECT_EQ(complete_file_names(d + "da"),
            (std::vector<std::string>{d + "data file.csv", d + "data2.csv"}));
  EXPECT_EQ(complete_file_names(d + "dir/"), (std::vector<std::string>{d + "dir/in.t"}));
  EXPECT_EQ(complete_file_names(d + "nothing"), std::vector<std::string>{});
  EXPECT_EQ(complete_file_names(d + "nosuchdir/x"), std::vector<std::string>{});
}

TEST_F(FileNames, DirectoriesAndLinksToThemEndInASlash) {
  const std::string d = dir_.string() + "/";
  EXPECT_EQ(complete_file_names(d + "di"), std::vector<std::string>{d + "dir/"});
  EXPECT_EQ(complete_file_names(d + "li"), std::vector<std::string>{d + "link/"});
}

TEST_F(FileNames, HiddenOnlyWhenAsked) {
  const std::string d = dir_.string() + "/";
  const auto all = complete_file_names(d);
  EXPECT_EQ(std::count(all.begin(), all.end(), d + ".hidden"), 0);
  EXPECT_EQ(complete_file_names(d + ".h"), std::vector<std::string>{d + ".hidden"});
}

TEST_F(FileNames, RelativeAndHome) {
  const fs::path old = fs::current_path();
  fs::current_path(dir_);
  EXPECT_EQ(complete_file_names("data2"), std::vector<std::string>{"data2.csv"});
  EXPECT_EQ(complete_file_names("./dir/"), std::vector<std::string>{"./dir/in.t"});
  fs::current_path(old);
  const char* home = getenv("HOME");
  const std::string saved = home ? home : "";
  setenv("HOME", dir_.c_str(), 1);
  EXPECT_EQ(complete_file_names("~/dir/i"), std::vector<std::string>{"~/dir/in.t"});
  if (home)
    setenv("HOME", saved.c_str(), 1);
  else
    unsetenv("HOME");
}

TEST(DefaultHistoryPath, EnvironmentDecides) {
  const char* h = getenv("HOME");
  const char* c = getenv("CLYDE_HISTORY");
  const std::optional<std::string> home = h ? std::optional<std::string>(h) : std::nullopt;
  const std::optional<std::string> clyde = c ? std::optional<std::string>(c) : std::nullopt;
  setenv("HOME", "/home/someone", 1);
  unsetenv("CLYDE_HISTORY");
  EXPECT_EQ(default_history_path(), "/home/someone/.clyde_history");
  setenv("CLYDE_HISTORY", "/tmp/h", 1);
  EXPECT_EQ(default_history_path(), "/tmp/h");
  setenv("CLYDE_HISTORY", "", 1);
  EXPECT_EQ(default_history_path(), "");
  unsetenv("CLYDE_HISTORY");
  unsetenv("HOME");
  EXPECT_EQ(default_history_path(), "");
  if (home) setenv("HOME", home->c_str(), 1);
  if (clyde) setenv("CLYDE_HISTORY", clyde->c_str(), 1);
}

}  // namespace
}  // namespace clyde::test
