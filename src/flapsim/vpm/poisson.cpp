// FFT Poisson solver (poisson.hpp): domain doubling along unbounded axes, spectral along periodic
// ones, regularised Green's functions (green.hpp), batched axis-by-axis FFTW transforms that skip
// the lines known to be zero (the padded half of the source, the padded half of the output).
//
// Spectral layout (per component, x fastest): X = M0/2+1 complex values along x (r2c), M1 along
// y, n2 planes along z, where M >= 2n (even) on an unbounded axis and n on a periodic one
// (poisson.hpp, "Padded length"). Every transform runs out of place through the thread's
// scratch (Estimate's out-of-place plans are the fast ones): the x line from a zero-padded copy
// into the buffer; the y and z transforms at stride 1 on a contiguous copy of a block of columns
// (FFTW's Estimate plans on strided data copy through small buffers), the padding zeroed there
// once per pass, so the buffer never holds the padded z planes, and only the lines needed next
// are copied back. The Green's spectra
// are even (G) or odd along one axis (grad G) in every index, so they are stored "folded":
// F_d = M_d/2+1 real values per axis, looked up at min(m, M-m) with the sign of m for the odd ones.
#include "flapsim/vpm/poisson.hpp"

#include <fftw3.h>
#include <omp.h>
#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "flapsim/core/error.hpp"
#include "flapsim/vpm/poisson_impl.hpp"

namespace flapsim::vpm {

std::mutex& fftw_mutex() {  // the FFTW planner is not re-entrant
  static std::mutex m;
  return m;
}

namespace {

void init_fftw_threads() {
  static std::once_flag once;
  std::call_once(once, [] {
    fftw_init_threads();
    fftw_make_planner_thread_safe();
  });
}

// Pads a stride of m complex values off a multiple of 4 KiB (cache-set aliasing, see the ctor).
std::size_t unaliased(std::size_t m) { return (m * sizeof(fftw_complex)) % 4096 < 256 ? m + 4 : m; }

// True when a plan contains a buffered sub-plan (FFTW's "...-buffered-..." solvers).
bool uses_buffers(const fftw_plan p) {
  char* s = fftw_sprint_plan(p);
  const bool b = s != nullptr && std::strstr(s, "buffered") != nullptr;
  std::free(s);
  return b;
}

// The FFT buffer: 2 MiB aligned and advised as transparent huge pages (Linux), then zeroed by
// the solver's threads. Touching every page here moves the page faults of the first solve (one
// per 4 KiB page, ~1e5 for a 128^3 velocity buffer, more than the solve itself on a virtual
// machine) into the set-up; huge pages cut their number 512-fold and the TLB misses of the z
// transforms, whose consecutive elements lie a plane (~0.5 MiB at 128^3) apart.
constexpr std::size_t kHugePage = std::size_t(1) << 21;

std::size_t buffer_bytes(std::size_t count) {  // rounded up to whole huge pages
  return (count * sizeof(fftw_complex) + kHugePage - 1) / kHugePage * kHugePage;
}

fftw_complex* alloc_buffer(std::size_t count, int nthreads) {
  const std::size_t bytes = buffer_bytes(count);
  void* p = std::aligned_alloc(kHugePage, bytes);
  FLAPSIM_CHECK(p != nullptr, "PoissonSolver: out of memory for the FFT buffer");
#ifdef MADV_HUGEPAGE
  madvise(p, bytes, MADV_HUGEPAGE);  // advice only: without THP the buffer uses small pages
#endif
  char* c = static_cast<char*>(p);
  const long pages = long(bytes / kHugePage);
#pragma omp parallel for schedule(static) num_threads(nthreads)
  for (long q = 0; q < pages; ++q) std::memset(c + q * kHugePage, 0, kHugePage);
  return static_cast<fftw_complex*>(p);
}

bool is_7_smooth(int m) {
  for (int p : {2, 3, 5, 7})
    while (m % p == 0) m /= p;
  return m == 1;
}

}  // namespace

int fft_length(int n) {
  FLAPSIM_CHECK(n >= 1, "fft_length: n must be >= 1");
  int m = 2 * n;
  while (!is_7_smooth(m)) m += 2;
  return m;
}

// GreenKernel lists Hej2, Hej4, Hej6, Hej8 in order of their convergence order.
int order(GreenKernel k) { return 2 + 2 * static_cast<int>(k); }

const char* to_string(GreenKernel k) {
  static const char* const names[] = {"Hej2", "Hej4", "Hej6", "Hej8"};
  return names[static_cast<int>(k)];
}

PoissonSolver::Impl::Impl(const Grid& g, const PoissonOptions& o) : grid(g), opt(o) {
  FLAPSIM_CHECK(g.h > 0.0, "PoissonSolver: grid spacing h must be > 0");
  FLAPSIM_CHECK(o.eps_over_h > 0.0, "PoissonSolver: eps_over_h must be > 0");
  for (int d = 0; d < 3; ++d) {
    n[d] = g.n[d];
    unb[d] = o.bc[d] == Boundary::Unbounded;
    FLAPSIM_CHECK(n[d] >= (unb[d] ? 2 : 1), "PoissonSolver: too few nodes on an axis");
    const bool pad = o.fft_friendly && o.curl == CurlMethod::GreenGradient;
    M[d] = unb[d] ? (pad ? fft_length(n[d]) : 2 * n[d]) : n[d];
    F[d] = M[d] / 2 + 1;
    fold[d].resize(M[d]);
    sgn[d].resize(M[d]);
    for (int m = 0; m < M[d]; ++m) {
      fold[d][m] = std::min(m, M[d] - m);
      sgn[d][m] = (m == 0 || 2 * m == M[d]) ? 0.0 : (2 * m < M[d] ? 1.0 : -1.0);
    }
  }
  X = std::size_t(F[0]);
  // The z pass reads and writes columns with stride P. With P = X * M1 and M1 a power of two,
  // the P * 16 bytes stride is a multiple of 4 KiB, so every element of a column maps to the
  // same cache set and thrashes the caches. One cache line of padding per plane spreads them
  // (likewise the scratch strides D, D1 and the component stride).
  P = unaliased(X * std::size_t(M[1]));
  ncplx = unaliased(P * std::size_t(n[2]));
  D = unaliased(std::size_t(M[2]));
  D1 = unaliased(std::size_t(M[1]));
  nthreads = o.threads > 0 ? o.threads : omp_get_max_threads();
  buf = alloc_buffer(3 * ncplx, nthreads);
  scratch.resize(nthreads);  // each 64-byte aligned, as the plans require (made on scratch[0])
  const std::size_t sb = (scratch_size() * sizeof(fftw_complex) + 63) / 64 * 64;
  for (fftw_complex*& t : scratch) {
    t = static_cast<fftw_complex*>(std::aligned_alloc(64, sb));
    FLAPSIM_CHECK(t != nullptr, "PoissonSolver: out of memory for the z scratch");
    std::memset(t, 0, sb);
  }
  {
    init_fftw_threads();
    std::lock_guard<std::mutex> lock(fftw_mutex());
    fftw_plan_with_nthreads(nthreads);
    const unsigned flags = o.planner == FftPlanner::Measure ? FFTW_MEASURE : FFTW_ESTIMATE;
    make_plans(p3, 3, flags);
    make_plans(p1, 1, flags);
  }
  build_green();
}

PoissonSolver::Impl::~Impl() {
  std::lock_guard<std::mutex> lock(fftw_mutex());
  for (Plans* p : {&p3, &p1})
    for (fftw_plan q :
         {p->fx, p->fy, p->by, p->bx, p->fy_rem, p->by_rem, p->zf, p->zb, p->zf_rem, p->zb_rem})
      if (q) fftw_destroy_plan(q);
  std::free(buf);
  for (fftw_complex* t : scratch) std::free(t);
}

void PoissonSolver::Impl::make_plans(Plans& p, int ncomp, unsigned flags) {
  const int x = int(X), m1 = M[1], m2 = M[2];
  // x and y: one z-plane k < n2 at a time (single-threaded plans executed by the OpenMP threads
  // on each plane, so copy, x and y transforms of a plane stay in cache), out of place: a line
  // (x) or a block of columns (y) goes from the thread's scratch into the buffer or a second
  // scratch block. For these lengths FFTW's Estimate planner picks much better plans out of
  // place than in place (196 = 4 * 49: the r2c of a line 1.8x, the 80-point y block 1.3x
  // faster; the in-place ones approach it only with Measure, whose plans depend on timings).
  // A plan with a buffered sub-plan (which allocates its buffer at every execution) is
  // replanned without buffering; the z plans keep them: there FFTW's buffered codelets are the
  // fast ones (128^3).
  fftw_plan_with_nthreads(1);
  const bool estimate = (flags & FFTW_ESTIMATE) != 0;
  auto unbuffered = [&](auto make) {  // make(flags) -> plan
    fftw_plan q = make(flags);
    if (q && estimate && uses_buffers(q)) {
      fftw_plan r = make(flags | FFTW_NO_BUFFERING);
      if (r) {
        fftw_destroy_plan(q);
        q = r;
      }
    }
    return q;
  };
  double* line = line_scratch(scratch[0]);  // M0 reals
  {  // x: r2c of one line (M0 reals, the n0 values then zeros) into the buffer, and back
    fftw_iodim dim{M[0], 1, 1};
    fftw_iodim one{1, 1, 1};
    p.fx = unbuffered(
        [&](unsigned f) { return fftw_plan_guru_dft_r2c(1, &dim, 1, &one, line, buf, f); });
    p.bx = unbuffered([&](unsigned f) {
      return fftw_plan_guru_dft_c2r(1, &dim, 1, &one, buf, line, f | FFTW_DESTROY_INPUT);
    });
  }
  {  // y: blocks of kZChunk kx columns in the scratch (contiguous transforms, stride 1)
    const int d1 = int(D1), rem = x % kZChunk;
    fftw_iodim dim{m1, 1, 1};
    fftw_iodim hm{std::min(kZChunk, x), d1, d1};
    fftw_complex* t = scratch[0];
    fftw_complex* t2 = t + kZChunk * D1;
    // (forward: the input's zero rows must stay zero, forward() writes them once per thread)
    const unsigned keep = FFTW_PRESERVE_INPUT;
    auto dft = [&](int sign) {
      return unbuffered([&](unsigned f) {
        return fftw_plan_guru_dft(1, &dim, 1, &hm, t, t2, sign,
                                  sign == FFTW_FORWARD ? f | keep : f);
      });
    };
    p.fy = dft(FFTW_FORWARD);
    p.by = dft(FFTW_BACKWARD);
    if (rem > 0 && x > kZChunk) {
      hm.n = rem;
      p.fy_rem = dft(FFTW_FORWARD);
      p.by_rem = dft(FFTW_BACKWARD);
    }
  }
  {  // z: chunks of kZChunk columns in the scratch (contiguous transforms, stride 1)
    const int d = int(D), cs = kZChunk * d;
    fftw_iodim dim{m2, 1, 1};
    const int columns = x * m1, rem = columns % kZChunk;
    fftw_iodim hm[2] = {{std::min(kZChunk, columns), d, d}, {ncomp, cs, cs}};
    fftw_complex* t = scratch[0];
    fftw_complex* t2 = t + 3 * cs;  // forward t -> t2, multiply in t2, backward t2 -> t3
    fftw_complex* t3 = t + 6 * cs;
    // (forward keeps its input: z_pass writes the zero planes of t once per thread)
    p.zf = fftw_plan_guru_dft(1, &dim, 2, hm, t, t2, FFTW_FORWARD, flags | FFTW_PRESERVE_INPUT);
    p.zb = fftw_plan_guru_dft(1, &dim, 2, hm, t2, t3, FFTW_BACKWARD, flags | FFTW_DESTROY_INPUT);
    if (rem > 0 && columns > kZChunk) {
      hm[0].n = rem;
      p.zf_rem =
          fftw_plan_guru_dft(1, &dim, 2, hm, t, t2, FFTW_FORWARD, flags | FFTW_PRESERVE_INPUT);
      p.zb_rem =
          fftw_plan_guru_dft(1, &dim, 2, hm, t2, t3, FFTW_BACKWARD, flags | FFTW_DESTROY_INPUT);
      FLAPSIM_CHECK(p.zf_rem && p.zb_rem, "PoissonSolver: FFTW planning failed");
    }
    fftw_plan_with_nthreads(nthreads);
  }
  FLAPSIM_CHECK(p.fx && p.fy && p.zf && p.zb && p.by && p.bx &&
                    (X % kZChunk == 0 || X <= std::size_t(kZChunk) || (p.fy_rem && p.by_rem)),
                "PoissonSolver: FFTW planning failed");
}

void PoissonSolver::Impl::forward(const std::vector<double>* const* in, int ncomp, const Plans& p) {
  const std::size_t x = X, plane = P, n0 = std::size_t(n[0]), m0 = std::size_t(M[0]);
  const std::size_t n1 = std::size_t(n[1]), m1 = std::size_t(M[1]), d1 = D1;
#pragma omp parallel num_threads(nthreads)
  {
    // The zero padding, once per thread (the transforms read it and leave it as it is): the
    // line's values n0.. and the rows n1.. of the y pass's input block.
    fftw_complex* t = scratch[omp_get_thread_num()];
    double* line = line_scratch(t);  // the n0 values, then zeros up to M0
    std::memset(line + n0, 0, sizeof(double) * (m0 - n0));
    if (m1 > n1)
      for (int l = 0; l < kZChunk; ++l)
        std::memset(t + l * d1 + n1, 0, sizeof(fftw_complex) * (m1 - n1));
#pragma omp for schedule(static)
    for (int k = 0; k < n[2]; ++k) {
      for (int c = 0; c < ncomp; ++c) {
        fftw_complex* b = buf + c * ncplx + plane * k;
        const double* src = in[c]->data();
        for (int j = 0; j < n[1]; ++j) {
          std::memcpy(line, src + grid.index(0, j, k), sizeof(double) * n0);
          fftw_execute_dft_r2c(p.fx, line, b + x * j);
        }
      }
      for (int c = 0; c < ncomp; ++c) y_pass(buf + c * ncplx + plane * k, t, p, true);
    }
  }
}

// y transforms of one plane b of one component, kZChunk kx columns at a time through the
// scratch t: forward reads the rows j < n1 (the others are zero padding, zeroed in t by
// forward()) and writes all M1; backward reads all M1 and writes the rows j < n1 (the only ones
// the c2r needs).
void PoissonSolver::Impl::y_pass(fftw_complex* b, fftw_complex* t, const Plans& p,
                                 bool forward) const {
  const std::size_t x = X, d1 = D1, m1 = M[1];
  const std::size_t rows_in = forward ? n[1] : m1, rows_out = forward ? m1 : n[1];
  for (std::size_t x0 = 0; x0 < x; x0 += kZChunk) {
    const std::size_t len = std::min<std::size_t>(kZChunk, x - x0);
    const bool full = len == std::size_t(kZChunk) || x <= std::size_t(kZChunk);
    for (std::size_t j = 0; j < rows_in; ++j)
      for (std::size_t l = 0; l < len; ++l) {
        t[l * d1 + j][0] = b[j * x + x0 + l][0];
        t[l * d1 + j][1] = b[j * x + x0 + l][1];
      }
    fftw_complex* t2 = t + kZChunk * d1;
    if (forward)
      fftw_execute_dft(full ? p.fy : p.fy_rem, t, t2);
    else
      fftw_execute_dft(full ? p.by : p.by_rem, t, t2);
    for (std::size_t j = 0; j < rows_out; ++j)
      for (std::size_t l = 0; l < len; ++l) {
        b[j * x + x0 + l][0] = t2[l * d1 + j][0];
        b[j * x + x0 + l][1] = t2[l * d1 + j][1];
      }
  }
}

// For each chunk of (kx, ky) columns: copy the planes k < n2 into the thread's scratch (its
// padding planes zeroed once per thread), forward z into the second chunk, mul(t, len, i, j) on
// it (t: that chunk, column c of component q at t + q * kZChunk * D + c * D; i, j: the kx, ky
// index of each column), backward z into the third, copy the planes k < n2 back. Chunks are
// independent: static OpenMP schedule, results independent of the thread count.
template <class Mul>
void PoissonSolver::Impl::z_pass(int ncomp, const Plans& p, const Mul& mul) {
  const std::size_t x = X, plane = P, d = D, cs = kZChunk * D, n2 = n[2], m2 = M[2];
  const long columns = long(X * std::size_t(M[1])), chunks = (columns + kZChunk - 1) / kZChunk;
#pragma omp parallel num_threads(nthreads)
  {
    fftw_complex* t = scratch[omp_get_thread_num()];
    if (m2 > n2)
      for (int c = 0; c < ncomp; ++c)
        for (int l = 0; l < kZChunk; ++l)
          std::memset(t + c * cs + l * d + n2, 0, sizeof(fftw_complex) * (m2 - n2));
#pragma omp for schedule(static)
    for (long q = 0; q < chunks; ++q) {
      const std::size_t p0 = std::size_t(q) * kZChunk;
      const int len = int(std::min<long>(kZChunk, columns - long(p0)));
      const bool full = len == kZChunk || columns <= kZChunk;
      int ii[kZChunk], jj[kZChunk];
      for (int c = 0; c < len; ++c) {
        ii[c] = int((p0 + c) % x);
        jj[c] = int((p0 + c) / x);
      }
      for (int c = 0; c < ncomp; ++c) {
        const fftw_complex* b = buf + c * ncplx + p0;
        fftw_complex* tc = t + c * cs;
        for (std::size_t k = 0; k < n2; ++k)
          for (int l = 0; l < len; ++l) {
            tc[l * d + k][0] = b[plane * k + l][0];
            tc[l * d + k][1] = b[plane * k + l][1];
          }
      }
      fftw_complex* t2 = t + 3 * cs;
      fftw_complex* t3 = t + 6 * cs;
      fftw_execute_dft(full ? p.zf : p.zf_rem, t, t2);
      mul(t2, len, ii, jj);
      fftw_execute_dft(full ? p.zb : p.zb_rem, t2, t3);
      for (int c = 0; c < ncomp; ++c) {
        fftw_complex* b = buf + c * ncplx + p0;
        const fftw_complex* tc = t3 + c * cs;
        for (std::size_t k = 0; k < n2; ++k)
          for (int l = 0; l < len; ++l) {
            b[plane * k + l][0] = tc[l * d + k][0];
            b[plane * k + l][1] = tc[l * d + k][1];
          }
      }
    }
  }
}

void PoissonSolver::Impl::backward(std::vector<double>* const* out, int ncomp, const Plans& p) {
  const std::size_t x = X, plane = P, n0 = std::size_t(n[0]);
#pragma omp parallel for schedule(static) num_threads(nthreads)
  for (int k = 0; k < n[2]; ++k) {
    fftw_complex* t = scratch[omp_get_thread_num()];
    double* line = line_scratch(t);  // M0 values, of which the first n0 are kept
    for (int c = 0; c < ncomp; ++c) {
      fftw_complex* b = buf + c * ncplx + plane * k;
      y_pass(b, t, p, false);
      double* dst = out[c]->data();
      for (int j = 0; j < n[1]; ++j) {
        fftw_execute_dft_c2r(p.bx, b + x * j, line);
        std::memcpy(dst + grid.index(0, j, k), line, sizeof(double) * n0);
      }
    }
  }
}

PoissonSolver::PoissonSolver(const Grid& grid, const PoissonOptions& options)
    : impl_(std::make_unique<Impl>(grid, options)) {}
PoissonSolver::~PoissonSolver() = default;
PoissonSolver::PoissonSolver(PoissonSolver&&) noexcept = default;
PoissonSolver& PoissonSolver::operator=(PoissonSolver&&) noexcept = default;
const Grid& PoissonSolver::grid() const { return impl_->grid; }
const PoissonOptions& PoissonSolver::options() const { return impl_->opt; }
std::array<int, 3> PoissonSolver::transform_lengths() const { return impl_->M; }

std::size_t PoissonSolver::bytes() const {
  const Impl& m = *impl_;
  std::size_t b = buffer_bytes(3 * m.ncplx) + sizeof(Impl);
  b += m.scratch.size() * m.scratch_size() * sizeof(fftw_complex);
  b += (m.Gz.capacity() + m.Sz.capacity()) * sizeof(double);
  for (int d = 0; d < 3; ++d)
    b += m.fold[d].capacity() * sizeof(int) + m.sgn[d].capacity() * sizeof(double);
  return b;
}

namespace {
void check_size(const std::vector<double>& v, std::size_t n, const char* what) {
  FLAPSIM_CHECK(v.size() == n,
                std::string("PoissonSolver: ") + what + " must have grid.size() values");
}
}  // namespace

void PoissonSolver::velocity(const VectorField& omega, VectorField& u) {
  Impl& m = *impl_;
  for (int c = 0; c < 3; ++c) {
    check_size(omega.c[c], m.grid.size(), "omega");
    check_size(u.c[c], m.grid.size(), "u");
  }
  const std::vector<double>* in[3] = {&omega.c[0], &omega.c[1], &omega.c[2]};
  m.forward(in, 3, m.p3);
  const std::size_t d = m.D, cs = kZChunk * m.D;
  m.z_pass(3, m.p3, [&](fftw_complex* t, int len, const int* ii, const int* jj) {
    fftw_complex* w0 = t;
    fftw_complex* w1 = t + cs;
    fftw_complex* w2 = t + 2 * cs;
    for (int c = 0; c < len; ++c) {
      // K = i (s0 S0, s1 S1, s2 S2);  u^ = K x w^
      const int i = ii[c], j = jj[c];
      const double s0 = m.sgn[0][i], s1 = m.sgn[1][j];
      const double* Sc = m.Sz.data() + 3 * m.zidx(i, m.fold[1][j], 0);
      for (int k = 0; k < m.M[2]; ++k) {
        const double* g = Sc + 3 * m.fold[2][k];
        const double k0 = s0 * g[0], k1 = s1 * g[1], k2 = m.sgn[2][k] * g[2];
        const std::size_t id = c * d + k;
        const double ar = w0[id][0], ai = w0[id][1];
        const double br = w1[id][0], bi = w1[id][1];
        const double cr = w2[id][0], ci = w2[id][1];
        const double xr = k1 * cr - k2 * br, xi = k1 * ci - k2 * bi;  // (k x w)_x
        const double yr = k2 * ar - k0 * cr, yi = k2 * ai - k0 * ci;
        const double zr = k0 * br - k1 * ar, zi = k0 * bi - k1 * ai;
        w0[id][0] = -xi;  // multiply by i
        w0[id][1] = xr;
        w1[id][0] = -yi;
        w1[id][1] = yr;
        w2[id][0] = -zi;
        w2[id][1] = zr;
      }
    }
  });
  std::vector<double>* out[3] = {&u.c[0], &u.c[1], &u.c[2]};
  m.backward(out, 3, m.p3);
}

void PoissonSolver::streamfunction(const VectorField& omega, VectorField& psi) {
  Impl& m = *impl_;
  for (int c = 0; c < 3; ++c) {
    check_size(omega.c[c], m.grid.size(), "omega");
    check_size(psi.c[c], m.grid.size(), "psi");
  }
  const std::vector<double>* in[3] = {&omega.c[0], &omega.c[1], &omega.c[2]};
  m.forward(in, 3, m.p3);
  m.multiply_green(3, 1.0);  // (includes the z pass)
  std::vector<double>* out[3] = {&psi.c[0], &psi.c[1], &psi.c[2]};
  m.backward(out, 3, m.p3);
}

void PoissonSolver::scalar(const ScalarField& f, ScalarField& phi) {
  Impl& m = *impl_;
  check_size(f.v, m.grid.size(), "f");
  check_size(phi.v, m.grid.size(), "phi");
  const std::vector<double>* in[1] = {&f.v};
  m.forward(in, 1, m.p1);
  m.multiply_green(1, -1.0);  // lap phi = f  <=>  phi = -G * f
  std::vector<double>* out[1] = {&phi.v};
  m.backward(out, 1, m.p1);
}

void PoissonSolver::Impl::multiply_green(int ncomp, double factor) {
  const std::size_t d = D, cs = kZChunk * D;
  const Plans& p = ncomp == 3 ? p3 : p1;
  z_pass(ncomp, p, [&](fftw_complex* t, int len, const int* ii, const int* jj) {
    for (int c = 0; c < ncomp; ++c)
      for (int q = 0; q < len; ++q) {
        const double* Gq = Gz.data() + zidx(ii[q], fold[1][jj[q]], 0);
        fftw_complex* w = t + c * cs + q * d;
        for (int k = 0; k < M[2]; ++k) {
          const double g = factor * Gq[fold[2][k]];
          w[k][0] *= g;
          w[k][1] *= g;
        }
      }
  });
}

}  // namespace flapsim::vpm
