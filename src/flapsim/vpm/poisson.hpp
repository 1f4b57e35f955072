// FFT Poisson solver of the vortex particle-mesh method (paper section 2.2, eq. 4).
//
// Solves lap(psi) = -omega on a Grid (grid.hpp) with, per axis, either
//   - Unbounded: free space, by Hockney-Eastwood domain doubling (the axis is zero-padded to
//     M >= 2n nodes and the source is convolved with the free-space Green's function);
//   - Periodic: period L = n*h, spectral along that axis.
// Mixed cases use, for each Fourier mode kappa of the periodic axes, the Green's function of
// (lap_u - kappa^2) in the remaining unbounded axes (3-D: erf/r type; 2-D: K0 for kappa > 0,
// log for kappa = 0; 1-D: exponential/erfc for kappa > 0, |z| for kappa = 0), all regularised.
//
// Green's functions: regularised (Hejlesen et al. 2013, 2015): G_eps = G * zeta_eps with the
// Gaussian-based smoothing of order m, zeta^(k) = exp(-k^2 eps^2/2) sum_{j<m/2} (k^2 eps^2/2)^j/j!,
// so the solution converges as (eps)^m, eps = eps_over_h * h. Order 2, 4, 6, 8 are offered.
//
// Velocity u = curl(psi) (no free stream; the caller adds it). Default (CurlMethod::GreenGradient):
// the curl is applied to the Green's function analytically, u = (grad G_eps) x omega, a
// convolution with the regularised Biot-Savart kernel done in Fourier space as one cross product
// per mode with the (imaginary, odd) spectrum of grad G_eps. That costs the same as the
// spectral ik x psi^ and avoids both the O(h^2) error of finite differences and the Gibbs error
// that ik produces on the doubled (non-periodic) domain; along periodic axes it is exactly ik.
// CurlMethod::Spectral (i k x psi^ on the padded domain) is kept for comparison.
//
// Padded length M of an unbounded axis (fft_length). The circular convolution of length M equals
// the linear one on the n output nodes as soon as M >= 2n - 1 (offsets i - j span -(n-1)..n-1
// and never wrap onto each other), whatever the kernel holds at the offsets n..M-n; the kernel
// is sampled there too (even extension, |offset| up to M/2). So M is free: by default the
// smallest even M >= 2n whose prime factors are 2, 3, 5, 7 (FFTW has codelets for them; 2n with
// a large prime factor, e.g. 74 = 2 * 37, runs FFTW's generic, much slower, loops). The
// result is the same linear convolution, to round-off; PoissonOptions::fft_friendly = false
// keeps M = 2n (the reference the tests compare with). CurlMethod::Spectral differentiates the
// M-periodic extension, whose answer depends on M: it always uses M = 2n. Periodic axes: M = n.
//
// Life cycle: the constructor plans the FFTs (FFTW) and builds the Green's spectra once;
// velocity/streamfunction/scalar then allocate nothing. Threads: OpenMP over z-planes (copy,
// x and y transforms) and over chunks of (kx, ky) columns (z transform, Green's multiply,
// inverse z), each running the same single-threaded FFTW plans (cache blocking), so with the
// Estimate planner results are bit-identical for any thread count. Fields must be
// sized grid.size() per component (grid.hpp). Not thread-safe: one solve at a time per object.
// Results are bit-identical for a given thread count and planner (PoissonOptions::planner).
#pragma once

#include <array>
#include <cstddef>
#include <memory>

#include "flapsim/vpm/grid.hpp"

namespace flapsim::vpm {

enum class Boundary { Unbounded, Periodic };

/// Regularised Green's kernels (Hejlesen et al.); HejM has convergence order M in eps.
enum class GreenKernel { Hej2, Hej4, Hej6, Hej8 };

enum class CurlMethod { GreenGradient, Spectral };

/// Estimate: deterministic plans (bit-identical across processes). Measure: FFTW_MEASURE,
/// faster, plans cached in-process (identical within one process and thread count).
enum class FftPlanner { Estimate, Measure };

struct PoissonOptions {
  std::array<Boundary, 3> bc{Boundary::Unbounded, Boundary::Unbounded, Boundary::Unbounded};
  GreenKernel kernel = GreenKernel::Hej6;
  double eps_over_h = 2.0;  // smoothing length eps = eps_over_h * h
  CurlMethod curl = CurlMethod::GreenGradient;
  FftPlanner planner = FftPlanner::Estimate;  // bit-identical across runs; Measure: faster
  int threads = 0;                            // FFT threads; 0 = omp_get_max_threads()
  bool fft_friendly = true;  // unbounded axes padded to fft_length(n) instead of exactly 2n
};

/// Padded FFT length of an unbounded axis of n nodes: the smallest even M >= 2n whose prime
/// factors are 2, 3, 5, 7 (header comment).
int fft_length(int n);

/// Convergence order of a kernel (2, 4, 6, 8).
int order(GreenKernel k);
/// Its name: "Hej2", "Hej4", "Hej6", "Hej8".
const char* to_string(GreenKernel k);

class PoissonSolver {
 public:
  PoissonSolver(const Grid& grid, const PoissonOptions& options);
  ~PoissonSolver();
  PoissonSolver(const PoissonSolver&) = delete;
  PoissonSolver& operator=(const PoissonSolver&) = delete;
  PoissonSolver(PoissonSolver&&) noexcept;
  PoissonSolver& operator=(PoissonSolver&&) noexcept;

  /// u = curl(psi), lap(psi) = -omega. omega [1/s], u [m/s], frame D; no free stream.
  void velocity(const VectorField& omega, VectorField& u);
  /// psi with lap(psi) = -omega [m^2/s]. Along a 2-D-unbounded/1-D-unbounded zero mode psi is
  /// defined up to a constant (the regularised log / |z| Green's function fixes one).
  void streamfunction(const VectorField& omega, VectorField& psi);
  /// phi with lap(phi) = f (used by reprojection). Fully periodic: the mean of f is ignored
  /// and phi has zero mean.
  void scalar(const ScalarField& f, ScalarField& phi);

  const Grid& grid() const;
  const PoissonOptions& options() const;
  /// Transform lengths M per axis: fft_length(n) or 2n on unbounded axes, n on periodic ones.
  std::array<int, 3> transform_lengths() const;
  /// Bytes the solver holds [B]: the FFT buffer (3 components of (M0/2+1) M1 n2 complex values,
  /// plane-padded, rounded up to 2 MiB pages; the padded z planes exist only in the z pass's
  /// per-thread scratch, counted too) and the folded Green's spectra (G and the three grad G,
  /// (M0/2+1)(M1/2+1)(M2/2+1) doubles each), plus index tables; FFTW's plans (a few KiB) are
  /// not counted. About 24 M0 M1 n2 + 4 M0 M1 M2 bytes: ~128 B per grid node when all three
  /// axes are doubled. Divide by grid().size() for bytes per node.
  std::size_t bytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flapsim::vpm
