// PoissonSolver::Impl (poisson.hpp): the FFT buffer, the per-thread scratch, the FFTW plans and
// the folded Green's spectra of the solver, and the passes of a solve. Defined in poisson.cpp
// (set-up, plans, the x, y and z passes, the solves) and poisson_green.cpp (the spectra).
// Private to the vpm_poisson library.
#pragma once

#include <fftw3.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <mutex>
#include <vector>

#include "flapsim/vpm/poisson.hpp"

namespace flapsim::vpm {

/// Serialises FFTW planner calls (the planner is not re-entrant).
std::mutex& fftw_mutex();

struct Plans {
  // x pass (r2c/c2r), one line: from the thread's line scratch (M0 reals) into the buffer and
  // back.
  fftw_plan fx = nullptr, bx = nullptr;
  // y pass, per plane and component on blocks of kZChunk kx columns (and the remainder) copied
  // into the thread's scratch (column l at l * D1, contiguous), transformed into the block
  // after it (at kZChunk * D1).
  fftw_plan fy = nullptr, by = nullptr, fy_rem = nullptr, by_rem = nullptr;
  // z pass, done per chunk of kZChunk consecutive (kx, ky) columns (and the remainder) on a
  // per-thread scratch (column c of component q at q * kZChunk * D + c * D, contiguous) with
  // single-threaded plans, so that forward z, the multiply and backward z stay in cache; out of
  // place, forward into the second chunk, backward into the third (Estimate's out-of-place
  // plans are 1.5x faster at M2 = 96 or 256, as fast at 64).
  fftw_plan zf = nullptr, zb = nullptr, zf_rem = nullptr, zb_rem = nullptr;
};

// Columns per z chunk: 3 x 3 x 16 x 260 x 16 B = 600 KB of scratch per thread at n = 128 (L2).
constexpr int kZChunk = 16;

struct PoissonSolver::Impl {
  Grid grid;
  PoissonOptions opt;
  int nthreads = 1;
  std::array<int, 3> n{}, M{}, F{};
  std::array<bool, 3> unb{};
  std::size_t X = 0, ncplx = 0;  // complex length along x; complex values per component
  std::size_t P = 0;   // stride between z-planes (complex values): X * M1 + padding (see ctor)
  std::size_t D = 0;   // stride between the scratch columns of the z pass: M2 + padding
  std::size_t D1 = 0;  // stride between the scratch columns of the y pass: M1 + padding
  fftw_complex* buf = nullptr;         // 3 * ncplx
  std::vector<fftw_complex*> scratch;  // per thread, scratch_size() complex values
  // Folded spectra for the z pass, z fastest: G at zidx(f0, f1, f2), the three grad G spectra
  // interleaved at 3 * zidx + d, so that a (kx, ky) column reads them as one stream.
  std::vector<double> Gz, Sz;
  std::array<std::vector<int>, 3> fold;  // spectral index -> folded index, per axis
  std::array<std::vector<double>, 3>
      sgn;       // spectral index -> sign of the wavenumber (0 at 0/Nyquist)
  Plans p3, p1;  // for 3 components and for 1

  Impl(const Grid& g, const PoissonOptions& o);
  ~Impl();
  void build_green();
  void make_plans(Plans& p, int ncomp, unsigned flags);
  void forward(const std::vector<double>* const* in, int ncomp, const Plans& p);
  void backward(std::vector<double>* const* out, int ncomp, const Plans& p);
  template <class Mul>
  void z_pass(int ncomp, const Plans& p, const Mul& mul);
  void y_pass(fftw_complex* b, fftw_complex* t, const Plans& p, bool forward) const;
  void multiply_green(int ncomp, double factor);  // w^ *= factor * G, ncomp components
  // Per-thread scratch (complex values): three z chunks (input, spectrum, output) or two y
  // blocks (input, output), then the x line (M0 reals), apart so that each pass's zero padding
  // stays zero through the pass.
  std::size_t line_offset() const { return std::max(3 * 3 * kZChunk * D, 2 * kZChunk * D1); }
  std::size_t scratch_size() const { return line_offset() + std::size_t(M[0] + 1) / 2; }
  double* line_scratch(fftw_complex* t) const {
    return reinterpret_cast<double*>(t + line_offset());
  }
  std::size_t zidx(int f0, int f1, int f2) const {
    return std::size_t(f2) + std::size_t(F[2]) * (std::size_t(f0) + std::size_t(F[0]) * f1);
  }
  std::size_t gidx(int f0, int f1, int f2) const {
    return std::size_t(f0) + std::size_t(F[0]) * (std::size_t(f1) + std::size_t(F[1]) * f2);
  }
};

}  // namespace flapsim::vpm
