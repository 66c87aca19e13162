// The parser fuzz harness, shared by the libFuzzer target (parse_fuzz.cpp)
// and the regression replay test (replay_test.cpp): any bytes, read as a
// system file, as command lines and as each argument form, must produce a
// syntax tree or diagnostics -- never a crash, a hang or a leak. Systems
// that check cleanly are also assembled and compiled.
#pragma once

#include <cstddef>
#include <cstdint>

namespace clyde::fuzz {

void run_parse_input(const uint8_t* data, size_t size);

}  // namespace clyde::fuzz
