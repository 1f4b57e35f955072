// Convergence studies of the Poisson solver on the closed-form fields of poisson_reference.hpp:
// shared by tests/vpm/poisson_test.cpp, the poisson-blob / poisson-column validation cases and
// docs/validation/vpm_poisson.md.
//
// Blob fields (BumpBlob, SphereVortex) live on n^3 nodes filling [-1, 1]^3 (h = 2/n, nodes at
// cell centres), fully unbounded. The column (PerturbedColumn, amp = 0 by default: a straight
// column with a C-infinity core) lives on n x n x n/2 nodes, [-1, 1]^2 x [0, 1), periodic in z.
#pragma once

#include <vector>

#include "flapsim/vpm/poisson.hpp"
#include "flapsim/vpm/poisson_reference.hpp"

namespace flapsim::vpm {

enum class StudyField { BumpBlob, SphereVortex, Column, PerturbedColumn };

struct StudyPoint {
  int n = 0;       // nodes per unbounded axis
  FieldError u;    // velocity error (relative, poisson_reference.hpp)
  FieldError psi;  // stream-function error (blob fields only; zero otherwise)
};

struct Study {
  StudyField field = StudyField::BumpBlob;
  GreenKernel kernel = GreenKernel::Hej6;
  std::vector<StudyPoint> points;
  double order_u_l2 = 0.0, order_u_max = 0.0;  // log2(e(n/2)/e(n)) of the last two points
  double order_psi_l2 = 0.0;
};

/// Solves the field on each n of ns (ascending, each twice the previous) with the given kernel
/// and default PoissonOptions otherwise (eps = 2h, GreenGradient curl, threads as OpenMP).
Study convergence_study(StudyField field, GreenKernel kernel, const std::vector<int>& ns,
                        FftPlanner planner = FftPlanner::Estimate);

/// The same for several kernels, sampling the fields once per resolution.
std::vector<Study> convergence_studies(StudyField field, const std::vector<GreenKernel>& kernels,
                                       const std::vector<int>& ns,
                                       FftPlanner planner = FftPlanner::Estimate);

const char* to_string(StudyField f);
const char* to_string(GreenKernel k);

}  // namespace flapsim::vpm
