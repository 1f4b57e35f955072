// libFuzzer harness: the checkpoint reader (fuzz_entries.hpp says what is checked).
#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  flapsim::fuzz::checkpoint_input(data, size);
  return 0;
}
