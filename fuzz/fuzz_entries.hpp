// What the fuzzing harnesses feed the readers of user input, and what they check (make fuzz;
// fuzz/README.md). One function per reader; each takes any bytes and returns normally when the
// reader either accepts them or refuses them with an InputError (the project's bad-input
// path: a message naming the file and line or key, exit 2). Anything else is a bug:
//   - another exception escapes (libFuzzer reports it; the regression test fails with it);
//   - a property of an accepted input fails: bug() aborts with the property's name.
// The same functions run the kept regression inputs in `make test` (tests/fuzz/).
#pragma once

#include <cstddef>
#include <cstdint>

namespace flapsim::fuzz {

/// Scenario files: the bytes are TOML text, optionally followed by a line "%%" and then one
/// `--set` assignment ("key.path=value") per line. Accepted scenarios must survive the round
/// trip through their resolved TOML (parse(resolved(p)) resolves to the same text).
void scenario_input(const std::uint8_t* data, std::size_t size);

/// XFOIL polar files (polar/xfoil_file.hpp). An accepted polar has strictly increasing finite
/// alpha and finite coefficients; a TabulatedPolar built from it (when it accepts it) gives
/// finite coefficients at every finite angle and Reynolds number.
void polar_input(const std::uint8_t* data, std::size_t size);

/// Checkpoint files (io/checkpoint.hpp; coupling/checkpoint.hpp): the bytes as they are (the
/// checksum refuses nearly all), and again with their size field and checksum made right, so
/// that the block parser and what reads the blocks see the mutations. An accepted file's every
/// block reads back with its count; the readers of the coupled run's state (the output
/// records, the flow, the frozen wake, the small objects' value lists) accept or refuse each
/// block with an InputError.
void checkpoint_input(const std::uint8_t* data, std::size_t size);

/// Aborts with "fuzz property failed: <what>" (a finding, not an input error).
[[noreturn]] void bug(const char* what);

}  // namespace flapsim::fuzz
