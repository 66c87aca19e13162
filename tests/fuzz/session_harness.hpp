// The whole-session fuzz harness, shared by the libFuzzer target
// (session_fuzz.cpp) and the regression replay test (replay_test.cpp): the
// input's lines run one by one as commands typed at the prompt of a fresh
// Session, in a scratch directory holding a few small fixed systems, macros
// and data files. The session must survive every line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace clyde::fuzz {

// Once per process: registers the native blocks, makes the scratch
// directory (removed at exit), points CLYDE_PATH at it, turns plotting off
// (CLYDE_PLOT=none) and hides gnuplot (PATH empty) so that no process is
// ever started, and starts the watchdog that interrupts a session which
// has spent its CPU budget. Returns the scratch directory.
const std::filesystem::path& prepare_session_fixture();

// One input: the scratch directory is put back to its fixed files and
// made the current directory (the caller's is restored after), then each
// line runs through Session::run_commands as the REPL runs it, until
// the session stops, the budget is spent, or the lines end. Lines naming a
// path ('/') with a command that reads or writes files are skipped, so the
// fuzzer cannot touch files outside the scratch directory. Returns whether
// the input ended within its budget (false: the watchdog interrupted it).
bool run_session_input(const uint8_t* data, size_t size);

}  // namespace clyde::fuzz
