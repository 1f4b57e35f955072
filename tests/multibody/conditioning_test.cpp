// Conditioning over the gait range: the 18-coordinate two-arm tree (base Tx Ty Tz Rz Ry Rx; each
// arm shoulder Ry Rx Rz, elbow Rz, wrist Ry Rz) at shoulder-X ("vane") angles of 60°, 89° and
// exactly 90°, where the shoulder's Y–X–Z chain is singular (the Z axis aligns with the Y axis).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "flapsim/core/error.hpp"
#include "test_util.hpp"

using namespace flapsim;
using namespace flapsim::multibody;

namespace {

State arm_state(const samples::TwoArmTree& t, double flap) {
  State s(t.model);
  std::mt19937 g(17);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int c = 0; c < t.model.nq; ++c) {
    s.q[c] = 0.3 * U(g);
    s.qd[c] = 2.0 * U(g);
  }
  for (int side = 0; side < 2; ++side) s.q[t.sX[side]] = (side == 0 ? 1.0 : -1.0) * flap;
  return s;
}

}  // namespace

// Base free, arms prescribed. Independent physics checks of the solved base accelerations:
// Newton (Σ m a_c = m_total g) and Euler about the CoM (dH_c/dt = 0, gravity has no moment
// there), and inverse dynamics gives zero at the free coordinates and τ at the driven ones.
// All are identities evaluated to round-off: 1e-10 relative to the sum of the term magnitudes.
TEST(MultibodyConditioning, HybridStaysAccurateAtSingularShoulderAngles) {
  const auto t = samples::two_arm_tree(false);
  const Model& m = t.model;
  ASSERT_EQ(m.nq, 18);
  Data d(m);
  Loads L(m);
  for (double flap_deg : {60.0, 89.0, 90.0}) {
    State s = arm_state(t, flap_deg * kDegToRad);
    VecX qdd_p = VecX::Zero(m.nq);
    std::mt19937 g(3);
    std::uniform_real_distribution<double> U(-50.0, 50.0);
    for (int c : m.driven) qdd_p[c] = U(g);
    hybrid_dynamics(m, s, qdd_p, L, d);
    const VecX qdd = d.qdd, tau = d.tau;
    forward_kinematics(m, s.q, s.qd, qdd, d);
    const Vec3 C = center_of_mass(m, d);
    Vec3 F = -m.total_mass() * m.gravity_I, dH = Vec3::Zero();
    double f_scale = m.total_mass() * m.gravity_I.norm(), h_scale = 0.0;
    for (std::size_t i = 0; i < m.frames.size(); ++i) {
      const double mass = m.frames[i].mass;
      if (mass == 0.0) continue;
      const int fi = static_cast<int>(i);
      const Vec3 ac = point_acceleration(d, fi, m.frames[i].com);
      const Vec3& w = d.w_I[i];
      const Vec3 term1 = (d.c_I[i] - C).cross(mass * ac), term2 = d.Ic_I[i] * d.dw_I[i],
                 term3 = w.cross(d.Ic_I[i] * w);
      F += mass * ac;
      f_scale += mass * ac.norm();
      dH += term1 + term2 + term3;
      h_scale += term1.norm() + term2.norm() + term3.norm();
    }
    EXPECT_LT(F.norm(), 1e-10 * f_scale) << flap_deg << " deg";
    EXPECT_LT(dH.norm(), 1e-10 * h_scale) << flap_deg << " deg";
    rnea(m, s.q, s.qd, qdd, L, d);
    const double scale = d.tau.norm();
    for (int c : m.free) EXPECT_LT(std::abs(d.tau[c]), 1e-10 * scale) << flap_deg << " deg";
    for (int c : m.driven) EXPECT_NEAR(d.tau[c], tau[c], 1e-10 * scale) << flap_deg << " deg";
  }
}

// All 18 coordinates free: the full mass matrix becomes ill-conditioned as the flap angle goes
// to 90°. LDLT is backward stable, so the equations' residual stays at round-off, and the
// accelerations agree with the articulated-body algorithm to cond(M)·eps (with a factor 100).
// At exactly 90° M is singular and the evaluation must refuse (RunError) rather than return noise.
TEST(MultibodyConditioning, AllFreeAccuracyTracksConditionNumber) {
  const auto t = samples::two_arm_tree(true);
  const Model& m = t.model;
  Data d(m);
  Loads L(m);
  for (double flap_deg : {60.0, 89.0}) {
    State s = arm_state(t, flap_deg * kDegToRad);
    hybrid_dynamics(m, s, VecX::Zero(m.nq), L, d);
    const VecX qdd = d.qdd;
    const MatX M = d.M;
    Eigen::SelfAdjointEigenSolver<MatX> es(M);
    const double cond = es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff();
    rnea(m, s.q, s.qd, qdd, L, d);
    const VecX residual = d.tau;
    rnea(m, s.q, s.qd, VecX::Zero(m.nq), L, d);
    EXPECT_LT(residual.norm(), 1e-12 * (d.tau.norm() + (M * qdd).norm())) << flap_deg;
    // Condition number after the solver's diagonal scaling.
    const VecX sc = M.diagonal().cwiseSqrt().cwiseInverse();
    Eigen::SelfAdjointEigenSolver<MatX> ess(sc.asDiagonal() * M * sc.asDiagonal());
    const double cond_s = ess.eigenvalues().maxCoeff() / ess.eigenvalues().minCoeff();
    forward_dynamics_aba(m, s.q, s.qd, L, d);
    const double diff = (sc.cwiseInverse().asDiagonal() * (d.qdd - qdd)).norm() /
                        (sc.cwiseInverse().asDiagonal() * qdd).norm();
    EXPECT_LT(diff, 100.0 * cond_s * 1e-16) << flap_deg << " deg, cond " << cond_s;
    const std::string tag = std::to_string(int(flap_deg));
    RecordProperty(("cond_M_" + tag).c_str(), samples::sci(cond));
    RecordProperty(("cond_scaled_M_" + tag).c_str(), samples::sci(cond_s));
    RecordProperty(("aba_diff_" + tag).c_str(), samples::sci(diff));
  }
  State s = arm_state(t, 90.0 * kDegToRad);
  EXPECT_THROW(hybrid_dynamics(m, s, VecX::Zero(m.nq), L, d), RunError);
}
