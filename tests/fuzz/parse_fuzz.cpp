// libFuzzer target over the parser and checker (parse_harness.hpp).
#include "tests/fuzz/parse_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  clyde::fuzz::run_parse_input(data, size);
  return 0;
}
