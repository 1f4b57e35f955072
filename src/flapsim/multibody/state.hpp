// multibody: what changes. State (q, q̇, t: small, copyable, what RK stages and checkpoints
// save), Loads (external forces and generalised forces applied during a step) and Data (the
// preallocated workspace every algorithm writes into; nothing allocates in a step).
#pragma once

#include <vector>

#include <Eigen/Cholesky>

#include "flapsim/multibody/model.hpp"

namespace flapsim::multibody {

/// q (nq) rad or m, qd (nq) rad/s or m/s, t s. For MasslessFirstOrder coordinates qd holds the
/// rate last computed by the first-order balance (it is an output, not a state).
struct State {
  VecX q;
  VecX qd;
  double t = 0.0;
  State() = default;
  explicit State(const Model& m) : q(m.neutral_q()), qd(VecX::Zero(m.nq)) {}
};

/// A force and a moment applied on frame `frame` at a point fixed in it. Components of force
/// and moment are in the inertial frame I (they stay constant in I during a step while the point
/// moves with the frame). The moment is a pure couple.
struct PointLoad {
  int frame = -1;
  Vec3 p_frame = Vec3::Zero();  ///< application point in the frame's axes, m
  Vec3 f_I = Vec3::Zero();      ///< force, N, frame I
  Vec3 m_I = Vec3::Zero();      ///< couple, N·m, frame I
};

/// Applied loads besides gravity, joint springs/dampers and point springs (those come from the
/// Model). tau (nq): generalised forces applied directly at the coordinates, N·m or N.
struct Loads {
  std::vector<PointLoad> points;
  VecX tau;
  Loads() = default;
  explicit Loads(const Model& m, int capacity = 64) : tau(VecX::Zero(m.nq)) {
    points.reserve(capacity);
  }
  void clear() {
    points.clear();
    tau.setZero();
  }
  void add(int frame, const Vec3& p_frame, const Vec3& f_I, const Vec3& m_I = Vec3::Zero()) {
    points.push_back({frame, p_frame, f_I, m_I});
  }
};

/// Workspace created from the Model. Per frame i (all in inertial components):
struct Data {
  explicit Data(const Model& m);

  // forward_kinematics
  std::vector<Mat3> R_I;     ///< frame axes in I (R_I,i)
  std::vector<Vec3> p_I;     ///< frame origin, m
  std::vector<Vec3> axis_I;  ///< joint axis in I (zero for Fixed)
  std::vector<Vec3> w_I;     ///< angular velocity, rad/s
  std::vector<Vec3> v_I;     ///< velocity of the frame origin, m/s
  std::vector<Vec3> dw_I;    ///< angular acceleration, rad/s²
  std::vector<Vec3> a_I;     ///< acceleration of the frame origin, m/s²
  std::vector<Vec3> c_I;     ///< centre of mass, m
  std::vector<Mat3> Ic_I;    ///< inertia about the CoM in I axes, kg·m²

  // rnea / hybrid_dynamics scratch: wrench each frame receives from its parent joint,
  // force (N) and moment about the frame origin (N·m), and applied-load accumulators.
  std::vector<Vec3> f_I;
  std::vector<Vec3> n_I;
  std::vector<Vec3> fext_I;  ///< applied force on the frame, N
  std::vector<Vec3> next_I;  ///< applied moment about the frame origin, N·m

  // crba: composite inertia of each subtree about the reference point (the origin of
  // model.reference_frame), I components: mass, first moment m (c − O), inertia about O.
  std::vector<double> cm;
  std::vector<Vec3> ch;
  std::vector<Mat3> cI;
  Vec3 p_ref = Vec3::Zero();

  MatX M;          ///< (nq x nq) mass matrix, kg·m² / kg·m / kg (rows of massless coords zero)
  VecX tau;        ///< (nq) rnea: inverse-dynamics forces; hybrid: forces at driven coords
  VecX qdd;        ///< (nq) hybrid: accelerations (free solved, prescribed copied, others 0)
  VecX rate;       ///< (nq) hybrid: q̇ used for the state (massless: solved; locked: 0)
  VecX q_applied;  ///< (nq) generalised applied forces Q (springs, dampers, gravity, loads)

  // hybrid_dynamics scratch, sized by the number of free coordinates nf
  VecX qdd_tmp;
  MatX Mff;
  VecX rhs_f;
  VecX scale_f;  ///< diagonal scaling of M_ff
  Eigen::LDLT<MatX> ldlt;

  // forward_dynamics_aba scratch: spatial quantities (angular; linear) about p_ref, I axes
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  std::vector<Mat6> aba_IA;
  std::vector<Vec6> aba_pA, aba_U, aba_c, aba_V, aba_a, aba_S;
  std::vector<double> aba_D, aba_u;
};

}  // namespace flapsim::multibody
