#include "flapsim/wake/frozen_wake.hpp"

#include <algorithm>
#include <cmath>

#include "flapsim/core/error.hpp"

namespace flapsim::wake {

FrozenWake::FrozenWake(const vpm::Grid& grid, double x_start_D, double width, double u0)
    : grid_(grid), u0_(u0) {
  FLAPSIM_CHECK(width > 0 && u0 > 0, "frozen wake: slab width and u0 must be > 0");
  i0_ = static_cast<int>(std::floor((x_start_D - grid.origin[0]) / grid.h + 1e-9));
  i1_ = static_cast<int>(std::ceil((x_start_D + width - grid.origin[0]) / grid.h - 1e-9));
  FLAPSIM_CHECK(i0_ >= 0 && i1_ < grid.n[0] && i1_ > i0_,
                "frozen wake: the slab must lie inside the grid and span at least one spacing");
}

void FrozenWake::add_snapshot(double t_s, const vpm::VectorField& omega) {
  FLAPSIM_CHECK(omega.c[0].size() == grid_.size(), "frozen wake: field does not match the grid");
  FLAPSIM_CHECK(snaps_.empty() || t_s > snaps_.back().t, "frozen wake: time must increase");
  const int nx = i1_ - i0_ + 1, ny = grid_.n[1], nz = grid_.n[2];
  Snapshot s{t_s, {}};
  for (auto& c : s.slab.c) c.resize(std::size_t(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (int c = 0; c < 3; ++c)
          s.slab.c[c][i + std::size_t(nx) * (j + std::size_t(ny) * k)] =
              omega.c[c][grid_.index(i0_ + i, j, k)];
  snaps_.push_back(std::move(s));
}

vpm::VectorField FrozenWake::assemble(double t_s) const {
  vpm::VectorField out = vpm::make_vector_field(grid_);
  FLAPSIM_CHECK(snaps_.empty() || t_s >= snaps_.back().t,
                "frozen wake: t before the last snapshot");
  const int nx = i1_ - i0_ + 1, ny = grid_.n[1], nz = grid_.n[2];
  for (int i = 0; i < grid_.n[0]; ++i) {
    // Most recent snapshot whose slab holds the upstream position of node i.
    for (auto it = snaps_.rbegin(); it != snaps_.rend(); ++it) {
      const double xi = i + u0_ * (t_s - it->t) / grid_.h - i0_;  // slab-local index (real)
      if (xi < -1e-9 || xi > nx - 1 + 1e-9) continue;
      int a = static_cast<int>(std::floor(xi + 1e-9));
      if (a >= nx - 1) a = nx - 2;
      const double f = std::max(0.0, std::min(1.0, xi - a));
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j) {
          const std::size_t qa = a + std::size_t(nx) * (j + std::size_t(ny) * k);
          const std::size_t q = grid_.index(i, j, k);
          for (int c = 0; c < 3; ++c)
            out.c[c][q] = (1 - f) * it->slab.c[c][qa] + f * it->slab.c[c][qa + 1];
        }
      break;
    }
  }
  return out;
}

std::size_t FrozenWake::slab_size() const {
  return std::size_t(i1_ - i0_ + 1) * std::size_t(grid_.n[1]) * std::size_t(grid_.n[2]);
}

void FrozenWake::restore(std::vector<Snapshot> snaps) {
  const std::size_t n = slab_size();
  for (const Snapshot& s : snaps)
    for (const auto& c : s.slab.c)
      if (c.size() != n) throw InputError("checkpoint", "frozen wake: slab of another size");
  snaps_ = std::move(snaps);
}

}  // namespace flapsim::wake
