// bird: the gait, harmonic joint trajectories of one wing (paper eq. 6, table 1, section 4.1).
//
//   q_i(t) = q0_i + A_i sin(φ(t) + φ0_i),   φ(t) = ∫ ω dt,  ω = 2π f         (eq. 6)
//
// Six joints per wing in chain order: shoulder Y, X, Z; elbow Z; wrist Y, Z (section 2.1).
// Four parameters are independent (section 4.1): q0_sY, A_sY, A_sX, q0_sZ; the others follow
// the relations of section 4.1 (GaitRelations, defaults = the paper's):
//   q0_sX = 0, A_sZ = 0.5 A_sX, q0_eZ = −0.75 A_sX, A_eZ = 0.75 A_sX, q0_wY = 0,
//   A_wY = 0.083 A_sX, and q_wZ = −q_eZ at any time (parallelism, fig. 5);
//   phases φ_sX = 0 (t = 0 is mid-downstroke), φ_sY = φ_sZ = φ_wY = −π/2, φ_eZ = π/2.
//
// Changing parameters (controllers): set_target(t, p) starts, at time t, a smooth transition to
// the new values. Every parameter (and ω) is the superposition of quintic smooth steps
//   p(t) = p_initial + Σ_k Δ_k s((t − t_k)/T_b),   s(x) = 10x³ − 15x⁴ + 6x⁵ on [0, 1],
// with Δ_k the change of target at t_k and T_b the blend time. s, s′, s″ are continuous with
// s′ = s″ = 0 at both ends, so p(t) is C² whatever the targets do, and the joint angles are C²
// (q, q̇, q̈ continuous; the formulas below are analytic). The phase is the exact integral of ω,
// so a frequency change never makes it jump. Transitions may overlap: they add up.
#pragma once

#include <array>
#include <vector>

namespace flapsim::bird {

/// Joints of one wing, in the order of the tree (section 2.1).
enum WingJoint { kShoulderY = 0, kShoulderX, kShoulderZ, kElbowZ, kWristY, kWristZ };
inline constexpr int kWingJoints = 6;
/// Short names used in CSV columns and MJCF: "sY", "sX", "sZ", "eZ", "wY", "wZ".
const char* wing_joint_name(int j);

/// The four independent gait parameters (rad) and the flapping frequency (Hz).
struct GaitParams {
  double q0_sY = 0.0;  ///< mean shoulder pitch, rad
  double A_sY = 0.0;   ///< shoulder pitch amplitude, rad
  double A_sX = 0.0;   ///< flapping amplitude, rad
  double q0_sZ = 0.0;  ///< mean shoulder sweep, rad
  double f = 4.0;      ///< flapping frequency, Hz (section 3)
};

/// Relations of section 4.1 giving the dependent parameters from A_sX (dimensionless ratios,
/// angles in rad).
/// Default duration (s) of a transition between gait parameters.
inline constexpr double kGaitBlendTime = 0.25;

struct GaitRelations {
  double q0_sX = 0.0;  ///< rad
  double A_sZ_per_A_sX = 0.5;
  double q0_eZ_per_A_sX = -0.75;
  double A_eZ_per_A_sX = 0.75;
  double q0_wY = 0.0;  ///< rad
  double A_wY_per_A_sX = 0.083;
  /// Phases φ0_i (rad) in joint order sY, sX, sZ, eZ, wY (wZ follows −q_eZ).
  std::array<double, 5> phase{-1.5707963267948966, 0.0, -1.5707963267948966, 1.5707963267948966,
                              -1.5707963267948966};
};

/// Mean and amplitude of each joint (rad) and its phase, for given parameters (wZ included,
/// written as q0_wZ = −q0_eZ, A_wZ = A_eZ, φ_wZ = φ_eZ − π).
struct Harmonics {
  std::array<double, kWingJoints> q0{}, A{}, phase{};
};
Harmonics harmonics(const GaitParams& p, const GaitRelations& rel);

/// Joint angles (rad), rates (rad/s) and accelerations (rad/s²) of one wing at one time.
struct WingMotion {
  std::array<double, kWingJoints> q{}, qd{}, qdd{};
};

class Gait {
 public:
  /// initial: parameters from t0 (s) on; blend_time T_b (s, > 0): duration of a transition.
  explicit Gait(const GaitParams& initial, const GaitRelations& rel = {},
                double blend_time = kGaitBlendTime, double t0 = 0.0);

  /// From time t (s) on, move smoothly to `target`. t must not precede the previous call.
  void set_target(double t, const GaitParams& target);
  /// Latest target.
  const GaitParams& target() const { return target_; }

  /// Effective parameters at t (s), with their first and second time derivatives.
  void params(double t, GaitParams& p, GaitParams& pd, GaitParams& pdd) const;
  GaitParams params(double t) const;
  /// Phase φ(t) = ∫ ω dt (rad), with φ̇ = ω (rad/s) and φ̈ (rad/s²).
  void phase(double t, double& phi, double& phid, double& phidd) const;
  /// q, q̇, q̈ of the six joints at t (s) (analytic).
  WingMotion motion(double t) const;

  const GaitRelations& relations() const { return rel_; }
  double blend_time() const { return Tb_; }
  /// Earliest time at which the gait may be evaluated (transitions older than this were
  /// merged into the base values).
  double valid_from() const { return valid_from_; }

  static constexpr int kN = 5;  // q0_sY, A_sY, A_sX, q0_sZ, ω
  /// A change of target at t (s) by delta (the kN parameters above; rad, rad/s).
  struct Event {
    double t;
    std::array<double, kN> delta;
  };
  /// What set_target changes (checkpoints): a Gait of the same relations and blend time given
  /// restore(state()) of another moves exactly like it from then on.
  struct State {
    std::array<double, kN> base{};
    double phi_c0 = 0, phi_c1 = 0;
    std::vector<Event> events;
    GaitParams target;
    double last_event_t = 0, valid_from = 0;
  };
  State state() const {
    return {base_, phi_c0_, phi_c1_, events_, target_, last_event_t_, valid_from_};
  }
  void restore(const State& s) {
    base_ = s.base, phi_c0_ = s.phi_c0, phi_c1_ = s.phi_c1, events_ = s.events;
    target_ = s.target, last_event_t_ = s.last_event_t, valid_from_ = s.valid_from;
  }

 private:
  GaitRelations rel_;
  double Tb_;
  std::array<double, kN> base_{};
  double phi_c0_ = 0.0, phi_c1_ = 0.0;  // base phase = c0 + c1 t
  std::vector<Event> events_;
  GaitParams target_;
  double last_event_t_;
  double valid_from_;
};

/// Quintic smooth step s(x) (0 below 0, 1 above 1) and its derivatives.
double smoothstep5(double x);
double smoothstep5_d(double x);
double smoothstep5_dd(double x);
/// ∫_0^x s (0 below 0, x − 1/2 above 1).
double smoothstep5_integral(double x);

}  // namespace flapsim::bird
