// Case reprojection (VPM solver, reprojection of the vorticity onto divergence-free fields,
// paper section 2.2): a Gaussian-core ring polluted by a strongly divergent, curl-free field
// grad f is reprojected once. Afterwards max|div omega| is at round-off relative to
// max|omega| / h, and most of the pollution is gone while the ring is kept.
#pragma once

#include "flapsim/validation/vortex_flows.hpp"
#include "flapsim/vpm/options.hpp"

namespace flapsim::validation {

/// The initial condition: options of an n^3 box [-1.6, 1.6]^3 m (no particle dropped), the
/// ring (R = 1 m, a = 0.25 m, Gamma = 1 m^2/s) and the ring plus grad f, f = A exp(-|x - x0|^2
/// / b^2) (b = 0.3 m, |grad f| at most 21% of the ring's peak vorticity).
struct PollutedRing {
  vpm::VpmOptions options;
  RingSpec spec;                    ///< the ring
  vpm::VectorField ring, polluted;  ///< 1/s
};
PollutedRing polluted_ring(int n);

struct ReprojectionCase {
  int n = 40;  ///< nodes per axis
  vpm::ReprojectionMethod method = vpm::ReprojectionMethod::Curl;
  double div_tolerance = 1e-13;      ///< max|div omega| / (max|omega| / h) after
  double residual_tolerance = 0.15;  ///< max|omega - ring| after, as a share of the pollution
};
struct ReprojectionResult {
  double div_before = 0, div_after = 0;  ///< max|div omega| / (max|omega| / h)
  double pollution = 0, residual = 0;  ///< max|omega - omega_ring| / max|omega_ring|, before/after
  bool passed = false;                 ///< div_after and residual within the tolerances
};
ReprojectionResult run_reprojection(const ReprojectionCase& c);

}  // namespace flapsim::validation
