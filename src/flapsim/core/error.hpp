// Error types and checks (one convention for the whole program).
//
// - InputError: bad input (scenario key, value out of range, malformed data file). `where` names
//   the file and line (or the --set argument); the CLI prints
//   "flapsim: error: <where>: <what>" and exits 2.
// - RunError: a failure during a run (NaN, blow-up, I/O). It names the step and the quantity;
//   the CLI exits 1 and summary.json records "status": "failed".
// - FLAPSIM_CHECK(cond, msg): always on (release builds too), for argument sizes and
//   preconditions; throws std::invalid_argument. FLAPSIM_ASSERT is debug-only, for internal
//   invariants. Never use FLAPSIM_ASSERT on user input.
#pragma once

#include <cassert>
#include <stdexcept>
#include <string>

namespace flapsim {

class InputError : public std::runtime_error {
 public:
  /// where: "file:line" or "--set key=value" or a file path; what: the problem.
  InputError(std::string where, const std::string& what);
  const std::string& where() const { return where_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string where_;
  std::string problem_;
};

class RunError : public std::runtime_error {
 public:
  /// step: the time step at which it failed (-1 if not in a time loop); quantity: what failed.
  RunError(long step, const std::string& quantity, const std::string& what);
  long step() const { return step_; }
  const std::string& quantity() const { return quantity_; }

 private:
  long step_;
  std::string quantity_;
};

[[noreturn]] void check_failed(const char* expr, const std::string& msg, const char* file,
                               int line);

}  // namespace flapsim

#define FLAPSIM_CHECK(cond, msg)                                            \
  do {                                                                      \
    if (!(cond)) ::flapsim::check_failed(#cond, (msg), __FILE__, __LINE__); \
  } while (0)

#define FLAPSIM_ASSERT(cond) assert(cond)
