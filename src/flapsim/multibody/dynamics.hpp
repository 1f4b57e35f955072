// multibody: equations of motion  M(q) q̈ + h(q, q̇) = Q(q, q̇, t) + τ_act   (ROBOTRAN form)
//
// Q collects gravity, joint springs/dampers, point-to-point springs and the Loads. Massless
// frames contribute neither to M nor to h. All algorithms work in inertial components with
// Newton–Euler recursions over the tree (O(n)), the mass matrix by composite rigid bodies.
//
// Hybrid dynamics (one evaluation of the state's rates), formulation:
//  1. Massless first-order coordinates m: their subtree has no mass, so its equilibrium is
//     static. The generalised force on q_m is the virtual work of every applied force on the
//     subtree beyond joint m (Jacobian transpose, accumulated by the backward Newton–Euler
//     pass; springs between two frames of that subtree cancel), Q_m,other. The joint's own
//     balance is C q̇_m = Q_m,other − K (q_m − q_rest,eff): q̇_m follows from positions and
//     loads only (the dampers of joints further out are internal to the subtree).
//  2. The massless subtree transmits to its parent exactly the applied forces it carries (its
//     joint reaction balances them), so the rigid coordinates see those forces through the
//     same backward pass — the parent "feels" the spring/damper torque of joint m.
//  3. Rigid coordinates split into free f and driven d (prescribed and locked):
//        M_ff q̈_f = Q_f − h_f − M_fd q̈_d    (LDLT of the nf x nf block, scaled by diag(M_ff)^-½)
//        τ_d      = M_df q̈_f + M_dd q̈_d + h_d − Q_d  (the forces that impose q̈_d)
//     The bias b = M_:,d q̈_d + h − Q is one RNEA pass with q̈_f = 0; M by CRBA. Solving on the
//     free block alone keeps the evaluation well-conditioned when the driven joints reach a
//     singular configuration (e.g. a Y–X–Z joint chain at ±90°, where the full M is singular).
#pragma once

#include "flapsim/multibody/state.hpp"

namespace flapsim::multibody {

// ---- applied generalised forces -----------------------------------------------------------
/// Accumulates the applied loads on each frame (data.fext_I, next_I: gravity, point springs,
/// loads.points) after forward_kinematics of positions. Does not include joint springs.
void accumulate_frame_loads(const Model& m, const Loads& loads, Data& d);
/// Generalised joint spring/damper force of coordinate i: −K (q_i − q_rest,eff) − C q̇_i.
double joint_spring_force(const Model& m, int i, const VecX& q, double qd_i);

// ---- inverse dynamics (RNEA) -------------------------------------------------------------
/// τ = M q̈ + h − Q for all coordinates (N·m or N), written to data.tau; q, qd, qdd (nq).
/// Includes every applied force (gravity, springs, dampers, loads.points, loads.tau).
void rnea(const Model& m, const VecX& q, const VecX& qd, const VecX& qdd, const Loads& loads,
          Data& d);
/// Bias forces h(q, q̇) only (no gravity, no springs, no loads), written to data.tau.
void bias_forces(const Model& m, const VecX& q, const VecX& qd, Data& d);
/// Generalised applied forces Q(q, q̇) (gravity, springs, dampers, loads), data.q_applied.
void applied_forces(const Model& m, const VecX& q, const VecX& qd, const Loads& loads, Data& d);

// ---- mass matrix (CRBA) ------------------------------------------------------------------
/// Symmetric mass matrix M(q) (nq x nq) in data.M (needs forward_kinematics of positions
/// first, or pass q to crba(m, q, d)).
void crba_after_kinematics(const Model& m, Data& d);
void crba(const Model& m, const VecX& q, Data& d);

// ---- forward and hybrid dynamics ---------------------------------------------------------
/// Forward dynamics with every coordinate treated as free, by the articulated-body algorithm
/// (independent of CRBA; requires positive articulated inertia for each joint): data.qdd.
void forward_dynamics_aba(const Model& m, const VecX& q, const VecX& qd, const Loads& loads,
                          Data& d);
/// Hybrid dynamics with the Model's roles (see formulation above). Inputs: state.q, state.qd
/// (nq) with driven entries set (Locked ones at their lock value); qdd_driven (nq): q̈ of the
/// Prescribed coordinates (other entries ignored); loads. Outputs:
///   data.qdd  (nq) free: solved; prescribed: copied; locked and massless: 0;
///   data.rate (nq) q̇ for the state: massless: solved by the first-order balance; locked: 0;
///                  others: state.qd;
///   data.tau  (nq) driven: generalised force imposing them; others: 0;
///   data.M    rows and columns of the free coordinates only (call crba for the full M);
///   data.R_I, p_I, ...: positions of all frames; velocities and accelerations of the frames
///                  that carry mass (massless frames' are not updated: use
///                  Integrator::evaluate or forward_kinematics with the solved rates).
/// Throws RunError if M_ff is not positive definite (a free coordinate without inertia).
void hybrid_dynamics(const Model& m, const State& s, const VecX& qdd_driven, const Loads& loads,
                     Data& d);

}  // namespace flapsim::multibody
