#include "flapsim/core/error.hpp"

namespace flapsim {

InputError::InputError(std::string where, const std::string& what)
    : std::runtime_error(where.empty() ? what : where + ": " + what),
      where_(std::move(where)),
      problem_(what) {}

RunError::RunError(long step, const std::string& quantity, const std::string& what)
    : std::runtime_error((step >= 0 ? "step " + std::to_string(step) + ": " : std::string()) +
                         quantity + ": " + what),
      step_(step),
      quantity_(quantity) {}

void check_failed(const char* expr, const std::string& msg, const char* file, int line) {
  throw std::invalid_argument(std::string(file) + ":" + std::to_string(line) + ": check (" + expr +
                              ") failed: " + msg);
}

}  // namespace flapsim
