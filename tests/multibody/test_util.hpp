// Small functions shared by the multibody tests.
#pragma once

#include <cstdio>
#include <random>
#include <string>

#include "flapsim/multibody/multibody.hpp"
#include "flapsim/multibody/samples.hpp"

namespace flapsim::multibody::samples {

/// A number in scientific notation with 4 significant digits (for RecordProperty).
inline std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

/// A vector of n uniform random numbers in [-scale, scale].
inline VecX random_vec(int n, unsigned seed, double scale) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> U(-scale, scale);
  VecX v(n);
  for (int i = 0; i < n; ++i) v[i] = U(g);
  return v;
}

}  // namespace flapsim::multibody::samples
