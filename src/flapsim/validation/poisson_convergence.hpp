// Convergence studies of the Poisson solver (vpm/poisson.hpp) on the closed-form fields of
// poisson_fields.hpp: the cases poisson-blob and poisson-column, and the solver's tests.
//
// Blob fields (BumpBlob, SphereVortex) live on n^3 nodes filling [-1, 1]^3 (h = 2/n, nodes at
// cell centres), fully unbounded. The column (PerturbedColumn, amp = 0 by default: a straight
// column with a C-infinity core) lives on n x n x n/2 nodes, [-1, 1]^2 x [0, 1), periodic in z.
#pragma once

#include <vector>

#include "flapsim/validation/poisson_fields.hpp"
#include "flapsim/vpm/poisson.hpp"

namespace flapsim::validation {

enum class StudyField { BumpBlob, SphereVortex, Column, PerturbedColumn };

struct StudyPoint {
  int n = 0;       // nodes per unbounded axis
  FieldError u;    // velocity error (relative, poisson_fields.hpp)
  FieldError psi;  // stream-function error (blob fields only; zero otherwise)
};

struct Study {
  StudyField field = StudyField::BumpBlob;
  vpm::GreenKernel kernel = vpm::GreenKernel::Hej6;
  std::vector<StudyPoint> points;
  double order_u_l2 = 0.0, order_u_max = 0.0;  // log2(e(n/2)/e(n)) of the last two points
  double order_psi_l2 = 0.0;
};

/// Solves the field on each n of ns (ascending, each twice the previous) with the given kernel
/// and default PoissonOptions otherwise (eps = 2h, GreenGradient curl, threads as OpenMP).
Study convergence_study(StudyField field, vpm::GreenKernel kernel, const std::vector<int>& ns,
                        vpm::FftPlanner planner = vpm::FftPlanner::Estimate);

/// The same for several kernels, sampling the fields once per resolution.
std::vector<Study> convergence_studies(StudyField field,
                                       const std::vector<vpm::GreenKernel>& kernels,
                                       const std::vector<int>& ns,
                                       vpm::FftPlanner planner = vpm::FftPlanner::Estimate);

/// The order a kernel's L2 errors must reach between the two finest resolutions: 1.9, 3.8, 5.5
/// for Hej2, Hej4, Hej6 (the nominal order less a margin for resolutions not yet asymptotic),
/// 7.0 for Hej8 (whose asymptotic range needs finer grids).
double required_order(vpm::GreenKernel k);
/// The verdict of a study: the velocity's L2 order and, for the blob fields (which have a
/// reference stream function), the stream function's reach required_order(kernel).
bool reaches_required_order(const Study& s);

const char* to_string(StudyField f);

}  // namespace flapsim::validation
