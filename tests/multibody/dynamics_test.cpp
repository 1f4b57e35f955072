// Mass matrix, inverse dynamics, articulated-body forward dynamics and hybrid dynamics,
// cross-checked on random trees (different algorithms must agree to round-off).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "test_util.hpp"

using namespace flapsim;
using namespace flapsim::multibody;

namespace {
// Random point loads on random frames.
void random_loads(const Model& m, unsigned seed, Loads& L) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_int_distribution<int> F(0, static_cast<int>(m.frames.size()) - 1);
  L.clear();
  for (int k = 0; k < 5; ++k)
    L.add(F(g), Vec3(U(g), U(g), U(g)) * 0.2, Vec3(U(g), U(g), U(g)), Vec3(U(g), U(g), U(g)) * 0.1);
  for (int c = 0; c < m.nq; ++c) L.tau[c] = U(g);
}
}  // namespace

// M is assembled from sums of products of O(1) numbers: symmetry and ½q̇ᵀMq̇ = T hold to
// round-off (1e-12 relative leaves a 1e3 margin over eps for 12 bodies).
TEST(Crba, SymmetricPositiveDefiniteAndMatchesKineticEnergy) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Model m = samples::random_tree(seed, 14);
    Data d(m);
    for (unsigned k = 0; k < 3; ++k) {
      const VecX q = samples::random_vec(m.nq, 100 * seed + k, 2.0),
                 qd = samples::random_vec(m.nq, 7 * seed + k, 2.0);
      crba(m, q, d);
      EXPECT_LT((d.M - d.M.transpose()).norm(), 1e-14 * d.M.norm());
      Eigen::SelfAdjointEigenSolver<MatX> es(d.M);
      EXPECT_GT(es.eigenvalues().minCoeff(), 0.0) << "seed " << seed;
      forward_kinematics(m, q, qd, d);
      const double T = kinetic_energy(m, d);
      EXPECT_NEAR(0.5 * qd.dot(d.M * qd), T, 1e-12 * T);
    }
  }
}

// Column j of M is the inverse-dynamics response to a unit q̈_j (RNEA is linear in q̈).
TEST(Crba, MatchesRneaColumns) {
  const Model m = samples::random_tree(21, 14);
  Data d(m);
  Loads L(m);
  const VecX q = samples::random_vec(m.nq, 3, 2.0), zero = VecX::Zero(m.nq);
  crba(m, q, d);
  const MatX M = d.M;
  rnea(m, q, zero, zero, L, d);
  const VecX tau0 = d.tau;
  for (int j = 0; j < m.nq; ++j) {
    VecX e = zero;
    e[j] = 1.0;
    rnea(m, q, zero, e, L, d);
    EXPECT_LT((d.tau - tau0 - M.col(j)).norm(), 1e-12 * M.norm()) << "column " << j;
  }
}

// ABA (articulated inertias, O(n)) and a dense solve of M q̈ = −rnea(q, q̇, 0) are independent;
// they agree to cond(M)·eps (cond ~1e3 here: tolerance 1e-10 relative).
TEST(ForwardDynamics, AbaMatchesCrbaSolve) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Model m = samples::random_tree(seed, 14);
    Data d(m);
    Loads L(m);
    random_loads(m, seed, L);
    const VecX q = samples::random_vec(m.nq, seed + 40, 2.0),
               qd = samples::random_vec(m.nq, seed + 50, 2.0);
    rnea(m, q, qd, VecX::Zero(m.nq), L, d);
    const VecX b = d.tau;
    crba(m, q, d);
    const VecX ref = d.M.ldlt().solve(-b);
    forward_dynamics_aba(m, q, qd, L, d);
    EXPECT_LT((d.qdd - ref).norm(), 1e-10 * ref.norm()) << "seed " << seed;
  }
}

TEST(HybridDynamics, AllFreeEqualsForwardDynamics) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Model m = samples::random_tree(seed, 14);
    Data d(m);
    Loads L(m);
    random_loads(m, seed + 3, L);
    State s(m);
    s.q = samples::random_vec(m.nq, seed + 60, 2.0);
    s.qd = samples::random_vec(m.nq, seed + 70, 2.0);
    forward_dynamics_aba(m, s.q, s.qd, L, d);
    const VecX ref = d.qdd;
    hybrid_dynamics(m, s, VecX::Zero(m.nq), L, d);
    EXPECT_LT((d.qdd - ref).norm(), 1e-10 * ref.norm());
    EXPECT_EQ(d.tau.norm(), 0.0);  // no driven coordinates
  }
}

// With some coordinates prescribed and some locked, the returned forces and the solved
// accelerations satisfy the full inverse dynamics: RNEA gives τ_d at the driven coordinates and
// zero at the free ones (round-off relative to the force scale, 1e-10).
TEST(HybridDynamics, DrivenForcesEqualInverseDynamics) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    ModelBuilder b(samples::random_tree(seed, 14));
    const Model m0 = samples::random_tree(seed, 14);
    for (int c = 0; c < m0.nq; ++c) {
      if (c % 3 == 1) b.set_role(c, Role::Prescribed);
      if (c % 5 == 2) b.set_role(c, Role::Locked, 0.3);
    }
    const Model m = b.build();
    ASSERT_FALSE(m.free.empty());
    ASSERT_FALSE(m.driven.empty());
    Data d(m);
    Loads L(m);
    random_loads(m, seed + 5, L);
    State s(m);
    s.q = samples::random_vec(m.nq, seed + 80, 2.0);
    s.qd = samples::random_vec(m.nq, seed + 90, 2.0);
    VecX qdd_in = samples::random_vec(m.nq, seed + 95, 3.0);
    for (int c : m.driven)
      if (m.coords[c].role == Role::Locked) s.q[c] = 0.3, s.qd[c] = 0.0;
    hybrid_dynamics(m, s, qdd_in, L, d);
    const VecX qdd = d.qdd, tau = d.tau;
    for (int c : m.driven) EXPECT_EQ(qdd[c], m.coords[c].role == Role::Locked ? 0.0 : qdd_in[c]);
    rnea(m, s.q, s.qd, qdd, L, d);
    const double scale = d.tau.norm() + tau.norm();
    for (int c = 0; c < m.nq; ++c) EXPECT_NEAR(d.tau[c], tau[c], 1e-10 * scale) << "coord " << c;
  }
}

// A forward-dynamics trajectory (RK4 with time-varying applied torques), then at each sampled
// state the inverse dynamics of (q, q̇, q̈_ABA) gives back the applied torques. Both are exact
// algorithms at the same state, so only round-off separates them: 1e-9 relative.
TEST(InverseDynamics, OfForwardTrajectoryReturnsAppliedTorques) {
  const Model m = samples::random_tree(5, 12);
  Data d(m), d2(m);
  Loads L(m), zero_loads(m);
  State s(m);
  s.q = samples::random_vec(m.nq, 1, 0.5);
  Integrator integ(m);
  const double dt = 1e-3;
  double worst = 0.0;
  for (int n = 0; n < 400; ++n) {
    for (int c = 0; c < m.nq; ++c) L.tau[c] = 0.5 * std::sin(3.0 * s.t + c);
    if (n % 20 == 0) {
      forward_dynamics_aba(m, s.q, s.qd, L, d2);
      rnea(m, s.q, s.qd, d2.qdd, zero_loads, d);  // τ_act = M q̈ + h − Q(without loads.tau)
      worst = std::max(worst, (d.tau - L.tau).norm() / L.tau.norm());
    }
    integ.step_rk4(m, {}, L, dt, s, d);
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(s.qd.norm(), 0.1);  // it did move
}
