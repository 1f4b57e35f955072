#include "flapsim/vpm/memory.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "flapsim/core/error.hpp"
#include "flapsim/vpm/poisson.hpp"

namespace flapsim::vpm {

MemoryEstimate estimate_memory(const VpmOptions& o, bool checkpoints) {
  MemoryEstimate e;
  double M[3], n[3];
  for (int a = 0; a < 3; ++a) {
    n[a] = double(o.grid.n[a]);
    const bool unbounded = o.bc[a] == Boundary::Unbounded;
    // fft_length(n) <= 2n * 1.07 for every n of interest; beyond the int range use 2n.
    M[a] = !unbounded ? n[a] : n[a] < 1e8 ? double(fft_length(int(n[a]))) : 2 * n[a];
  }
  e.nodes = n[0] * n[1] * n[2];
  e.poisson_bytes = 24 * M[0] * M[1] * n[2] + 4 * M[0] * M[1] * M[2];
  e.field_bytes = 31 * 8 * e.nodes;
  e.particle_bytes = (19 * 8 + 21) * e.nodes;
  e.program_bytes = 64.0 * 1024 * 1024;
  if (checkpoints) e.checkpoint_bytes = 2 * 14 * 8 * e.nodes;
  return e;
}

namespace {

/// The first number on the line of `file` that starts with `key` (nothing if absent).
std::optional<double> read_number(const std::string& file, const std::string& key) {
  std::ifstream f(file);
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind(key, 0) != 0) continue;
    std::istringstream is(line.substr(key.size()));
    double v = 0;
    if (is >> v) return v;
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> available_memory_bytes() {
  std::optional<double> avail;
  if (auto kb = read_number("/proc/meminfo", "MemAvailable:")) avail = *kb * 1024.0;
  // cgroup v2: memory.max is "max" (no limit) or bytes.
  std::ifstream lim("/sys/fs/cgroup/memory.max");
  std::string s;
  if (lim >> s && s != "max") {
    const double limit = std::strtod(s.c_str(), nullptr);
    const double used = read_number("/sys/fs/cgroup/memory.current", "").value_or(0.0);
    if (limit > 0 && (!avail || limit - used < *avail)) avail = std::max(0.0, limit - used);
  }
  return avail;
}

std::string format_bytes(double b) {
  const char* unit[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (b >= 1024 && u < 6) {
    b /= 1024;
    ++u;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g %s", b, unit[u]);
  return buf;
}

void check_memory(const VpmOptions& o, const std::string& where, const std::string& advice,
                  bool checkpoints) {
  const MemoryEstimate e = estimate_memory(o, checkpoints);
  const auto avail = available_memory_bytes();
  const bool too_many_nodes = e.nodes > 4e9;  // beyond the grid's int indices
  if (!too_many_nodes && (!avail || e.total() <= *avail)) return;
  std::ostringstream os;
  os.precision(4);
  os << "the flow grid of " << o.grid.n[0] << " x " << o.grid.n[1] << " x " << o.grid.n[2] << " = "
     << e.nodes << " nodes (h = " << o.grid.h << " m) needs about " << format_bytes(e.total())
     << " of memory";
  if (checkpoints) os << " (" << format_bytes(e.checkpoint_bytes) << " of it for checkpoints)";
  if (avail) os << ", and " << format_bytes(*avail) << " are available";
  if (too_many_nodes) os << "; more than 4e9 nodes cannot be indexed";
  os << ": " << advice;
  throw InputError(where, os.str());
}

}  // namespace flapsim::vpm
