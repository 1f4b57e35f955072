// Uniform node-centred grid in the domain frame D and the fields that live on it.
//
// Layout (the contract every vpm file relies on): node (i, j, k), 0 <= i < n[0] etc., sits at
// origin + h * (i, j, k) [m, frame D]; a field stores its values at index(i, j, k) =
// i + n0 * (j + n1 * k), x fastest. A VectorField keeps its three components in separate
// contiguous arrays (c[0] = x component, ...), each of size grid.size().
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "flapsim/core/types.hpp"

namespace flapsim::vpm {

struct Grid {
  Vec3 origin = Vec3::Zero();     // m, frame D: position of node (0, 0, 0)
  double h = 1.0;                 // m, node spacing (same on all axes)
  std::array<int, 3> n{0, 0, 0};  // node counts along x, y, z

  std::size_t size() const { return std::size_t(n[0]) * std::size_t(n[1]) * std::size_t(n[2]); }
  std::size_t index(int i, int j, int k) const {
    return std::size_t(i) +
           std::size_t(n[0]) * (std::size_t(j) + std::size_t(n[1]) * std::size_t(k));
  }
  /// Position of node (i, j, k) [m, frame D].
  Vec3 node(int i, int j, int k) const { return origin + h * Vec3(i, j, k); }
  /// Physical extent n*h along each axis [m] (the period of a periodic axis).
  Vec3 length() const { return h * Vec3(n[0], n[1], n[2]); }
};

struct ScalarField {
  std::vector<double> v;  // size grid.size(), x fastest
};

struct VectorField {
  std::array<std::vector<double>, 3> c;  // three components, each size grid.size(), x fastest
};

/// A zero scalar / vector field sized for the grid.
inline ScalarField make_scalar_field(const Grid& g) {
  return ScalarField{std::vector<double>(g.size(), 0.0)};
}
inline VectorField make_vector_field(const Grid& g) {
  VectorField f;
  for (auto& c : f.c) c.assign(g.size(), 0.0);
  return f;
}

}  // namespace flapsim::vpm
