#include "flapsim/control/allocation.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include "flapsim/core/error.hpp"

namespace flapsim::control {

MatX pseudo_inverse(const MatX& S, double rcond_min) {
  FLAPSIM_CHECK(S.rows() > 0 && S.rows() <= S.cols(),
                "pseudo_inverse: S must have no more rows than columns");
  const MatX SSt = S * S.transpose();
  // Conditioning from the singular values of S (those of S S^T are their squares).
  Eigen::JacobiSVD<MatX> svd(S);
  const auto& sv = svd.singularValues();
  FLAPSIM_CHECK(sv(0) > 0 && sv(sv.size() - 1) / sv(0) > rcond_min,
                "pseudo_inverse: the sensitivity matrix is rank deficient (a gait parameter "
                "combination has no effect on some force)");
  return S.transpose() * SSt.ldlt().solve(MatX::Identity(S.rows(), S.rows()));
}

VecX allocate_gait(const MatX& S_pinv, const VecX& dF, double theta_bar_rad, int pitch_index) {
  FLAPSIM_CHECK(S_pinv.cols() == dF.size(), "allocate_gait: dF size differs from S rows");
  FLAPSIM_CHECK(pitch_index >= 0 && pitch_index < S_pinv.rows(), "allocate_gait: pitch index");
  VecX dq = S_pinv * dF;
  dq[pitch_index] -= theta_bar_rad;
  return dq;
}

}  // namespace flapsim::control
