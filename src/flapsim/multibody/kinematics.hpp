// multibody: forward kinematics and Jacobians (poses, velocities and accelerations of frames
// and of points fixed in them, all in inertial components, frame I).
#pragma once

#include "flapsim/multibody/state.hpp"

namespace flapsim::multibody {

// ---- forward kinematics ----------------------------------------------------------------
/// Positions: writes data.R_I, p_I, axis_I, c_I, Ic_I. q (nq) rad or m.
void forward_kinematics(const Model& m, const VecX& q, Data& d);
/// Positions and velocities: also data.w_I, v_I. qd (nq) rad/s or m/s.
void forward_kinematics(const Model& m, const VecX& q, const VecX& qd, Data& d);
/// Positions, velocities, accelerations: also data.dw_I, a_I. qdd (nq) rad/s² or m/s².
void forward_kinematics(const Model& m, const VecX& q, const VecX& qd, const VecX& qdd, Data& d);

// ---- points (after forward_kinematics of the needed order) -------------------------------
/// Position in I (m) of point p_frame (m, frame axes) fixed in frame `frame`.
Vec3 point_position(const Data& d, int frame, const Vec3& p_frame);
/// Velocity in I (m/s) of that point.
Vec3 point_velocity(const Data& d, int frame, const Vec3& p_frame);
/// Acceleration in I (m/s²) of that point.
Vec3 point_acceleration(const Data& d, int frame, const Vec3& p_frame);
/// The point's coordinates in the frame's axes (m) given its position in I (m).
Vec3 to_frame(const Data& d, int frame, const Vec3& x_I);

// ---- Jacobians (after forward_kinematics of positions) ----------------------------------
/// Linear-velocity Jacobian of a point (3 x nq): v_I = J qd. Writes J (resized if needed).
void point_jacobian(const Model& m, const Data& d, int frame, const Vec3& p_frame, MatX& J);
/// Frame Jacobian (6 x nq): rows 0-2 angular velocity (rad/s, I), rows 3-5 velocity of the
/// point p_frame (m/s, I).
void frame_jacobian(const Model& m, const Data& d, int frame, const Vec3& p_frame, MatX& J);

/// True when frame `anc` is `frame` or one of its ancestors.
bool is_ancestor(const Model& m, int anc, int frame);

}  // namespace flapsim::multibody
