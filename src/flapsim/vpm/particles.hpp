// Vortex particles (paper section 2.2, eq. 2-3), stored as a structure of arrays.
//
// Particle p has a position x_p in the domain frame D (m), a vector strength
// alpha_p = integral of omega over its volume (m^3/s, eq. 2-3) and a material volume V_p (m^3;
// h^3 after remeshing). The arrays always have the same length.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace flapsim::vpm {

struct Particles {
  std::array<std::vector<double>, 3> x;      ///< positions x_D, m (x[0] = X components, ...)
  std::array<std::vector<double>, 3> alpha;  ///< strengths alpha_p, m^3/s
  std::vector<double> vol;                   ///< volumes V_p, m^3

  std::size_t size() const { return vol.size(); }
  void clear() {
    for (int a = 0; a < 3; ++a) {
      x[a].clear();
      alpha[a].clear();
    }
    vol.clear();
  }
  void reserve(std::size_t n) {
    for (int a = 0; a < 3; ++a) {
      x[a].reserve(n);
      alpha[a].reserve(n);
    }
    vol.reserve(n);
  }
  /// Appends one particle: position (m, frame D), strength (m^3/s), volume (m^3).
  void push(const std::array<double, 3>& xp, const std::array<double, 3>& ap, double v) {
    for (int a = 0; a < 3; ++a) {
      x[a].push_back(xp[a]);
      alpha[a].push_back(ap[a]);
    }
    vol.push_back(v);
  }
  /// Resizes all arrays (new entries zero).
  void resize(std::size_t n) {
    for (int a = 0; a < 3; ++a) {
      x[a].resize(n, 0.0);
      alpha[a].resize(n, 0.0);
    }
    vol.resize(n, 0.0);
  }
};

}  // namespace flapsim::vpm
