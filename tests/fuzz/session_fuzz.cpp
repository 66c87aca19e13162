// libFuzzer target over whole sessions (session_harness.hpp): each input is
// a sequence of command lines run against small fixed systems.
#include "tests/fuzz/session_harness.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  clyde::fuzz::prepare_session_fixture();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)clyde::fuzz::run_session_input(data, size);  // a long input is no failure
  return 0;
}
