// One step of the immersed lifting lines (paper section 2.2; docs/liftingline.md): circulation by
// Kutta-Joukowski with the polar, forces, and the bound and shed vorticity handed to the flow
// solver as particles. Several lines share one flow.
//
// Per step (the caller owns the flow solver; docs/liftingline.md "Using it"; e.g.
// validation/wing_run.cpp):
//   1. set line.geometry of every line (points may differ from the last step in every way);
//   2. sample the flow at every point: free stream + FREE (wake) vorticity only, not the
//      bound vorticity of the lines (u_flow, m/s, frame D);
//   3. solve_step(): builds each line's swept sheet (sheet.hpp), then iterates
//        u_k = u_flow_k + u_self_k(Gamma)     (bound lines + this step's sheets, Biot-Savart,
//                                              core delta; all lines on all points)
//        V_k = u_k - v_k,  V_perp = V - (V.e_line) e_line,
//        alpha_k = atan2(V_perp.e_up, V_perp.e_chord),  Re_k = |V_perp| c_k / nu,
//        Gamma_KJ = 1/2 |V_perp| c C_L(alpha, Re),
//      solved for Gamma = Gamma_KJ(Gamma) by Newton's method (the section slope dGamma_KJ/du by
//      central differences of the C1 polar; steps of `relaxation` times the Newton step, halved
//      until the 2-norm of the residual falls, Armijo) until
//      max|Gamma_KJ - Gamma| <= tolerance * max|Gamma_KJ|; plain under-relaxed fixed-point
//      iteration diverges at fine point spacing (the saw-tooth mode of the trailing vortices has
//      a gain ~ c / spacing). Past stall (dC_L/dalpha < 0) the root followed from the previous
//      step can end in a fold, where Newton stalls at a local minimum of the residual; then a
//      nonlinear Jacobi sweep moves every unsatisfied point to the nearest root of its own
//      equation (bracketed scan + bisection, the other points held) and Newton restarts from
//      there (at most `max_fallbacks` times per step). Then the forces per unit
//      span  f = rho V x (Gamma e_line) + 1/2 rho |V_perp|^2 c C_D V_perp/|V_perp|  and moment
//      m = 1/2 rho |V_perp|^2 c^2 C_M e_line (LineParams::section_moment), times the trapezoid
//      weight of the point;
//   4. shed_particles() (add them to the flow) and bound_particles() (the flow's bound
//      vorticity, to be spread with smoothing ~ delta), then end_step().
// Vorticity bookkeeping: bound(now) + shed(all steps) integrates to zero exactly when the fluid
// velocity is uniform (sheet.hpp); in general it changes only by the stretching of the
// released bound segments, as the vorticity equation says it must.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flapsim/core/air.hpp"
#include "flapsim/liftingline/line.hpp"
#include "flapsim/liftingline/sheet.hpp"
#include "flapsim/polar/polar.hpp"
#include "flapsim/polar/separation.hpp"

namespace flapsim::liftingline {

struct LineParams {
  double rho = kAirDensity;            ///< air density, kg/m^3
  double nu = kAirViscosity;           ///< kinematic viscosity, m^2/s
  double delta = 0.05;                 ///< m, core radius of the lines' own Biot-Savart; use ~2h
  double spacing = 0.025;              ///< m, largest sheet element / particle spacing; use ~h
  double particle_volume = 1.5625e-5;  ///< m^3 carried by each particle; use h^3
  double relaxation = 1.0;             ///< fraction of the Newton step taken, (0, 1]
  double tolerance = 1e-8;  ///< relative: max|Gamma_KJ - Gamma| <= tolerance max|Gamma_KJ|
  int max_iterations = 500;
  /// Newton restarts from a per-point root when the line search finds no descent (solve.cpp).
  int max_fallbacks = 40;
  bool self_induction = true;  ///< include bound lines + this step's sheets in u_k
  /// Velocity that carries the sheet's back edge (m/s). Empty: the fluid velocity at each
  /// point (the flow solver's case). A prescribed wake that moves with a uniform stream sets it
  /// to that stream, so that the released bound line moves exactly like the wake.
  std::optional<Vec3> convection;
  /// Lift model: static polar (default, the paper's) or the separation lag of
  /// polar/separation.hpp, whose attachment f per point is carried from step to step (at the
  /// same arc fraction, like the circulation's first guess) and enters C_L frozen over a step.
  polar::SeparationLag separation_lag;
  /// The section's own pitching moment about the quarter chord (the polar's C_M) in the point
  /// moments (default). false: forces only, as the paper's force transfer (section 2.3: each
  /// feather gets sum dF and sum dx x dF) has; a cambered airfoil's nose-down C_M then no longer
  /// enters the bird's balance.
  bool section_moment = true;
};

struct PointResult {
  double gamma = 0;  ///< circulation, m^2/s (sense e_line)
  double alpha = 0;  ///< angle of attack, rad
  double re = 0;     ///< chord Reynolds number
  double cl = 0, cd = 0, cm = 0;
  bool extended = false;         ///< the polar was outside its table here
  double attachment = 1;         ///< separation lag: f used this step (1 without the model)
  double attachment_static = 1;  ///< f_st at this step's alpha (1 without the model)
  double lag_time = 0;           ///< separation lag tau = a c / |V_perp| (S1), s
  Vec3 u = Vec3::Zero();         ///< fluid velocity at the point, m/s (u_flow + self-induced)
  Vec3 v_rel = Vec3::Zero();     ///< u - v, m/s
  double weight = 0;             ///< trapezoid span weight, m
  Vec3 force = Vec3::Zero();     ///< lift + profile drag of the point's share of the span, N
  Vec3 moment = Vec3::Zero();    ///< section pitching moment of that share, N m
};

struct LineResult {
  std::vector<PointResult> points;
  Vec3 force = Vec3::Zero();   ///< total, N, frame D
  Vec3 moment = Vec3::Zero();  ///< total about Line::moment_point, N m
  double gamma_mean = 0;       ///< span-weighted mean circulation, m^2/s
  double gamma_min = 0, gamma_max = 0;
  long polar_extended = 0;  ///< points of this step where the polar was extended
};

/// What is kept from one step to the next.
struct LineState {
  bool started = false;
  LineGeometry geometry;
  std::vector<double> gamma;
  std::vector<Vec3> u;              ///< fluid velocity at the points, m/s
  std::vector<double> panel_eta;    ///< front panel nodes of that step (sheet.hpp)
  std::vector<double> panel_gamma;  ///< their circulations, m^2/s
  /// Separation lag (S3 of polar/separation.hpp): f, f_st and tau (s) at the points.
  std::vector<double> attachment, attachment_static, tau;
};

struct Line {
  std::string name;
  std::shared_ptr<const polar::Polar> polar;
  LineGeometry geometry;             ///< set by the caller before every solve_step
  Vec3 moment_point = Vec3::Zero();  ///< m, frame D, reference point of result.moment
  LineState before;                  ///< previous step (end_step writes it)
  Sheet sheet;                       ///< this step's sheet (solve_step writes it)
  std::vector<double> gamma;         ///< this step's solved circulation at the points
  std::vector<double> attachment;    ///< this step's separation-lag f at the points (or 1)
  LineResult result;                 ///< this step's results (solve_step writes it)
};

struct StepReport {
  int iterations = 0;
  double residual = 0;  ///< final max|Gamma_KJ - Gamma| / max|Gamma_KJ|
  int fallbacks = 0;    ///< per-point root restarts (a fold of the branch; solve.cpp)
  bool converged = false;
};

/// u_flow[l][k]: flow velocity (free stream + wake) at point k of line l, m/s; dt: step, s.
/// Throws InputError for a bad geometry, RunError if the circulation becomes non-finite.
StepReport solve_step(std::vector<Line>& lines, const std::vector<std::vector<Vec3>>& u_flow,
                      const LineParams& p, double dt);
/// Appends the particles shed this step by every line (after solve_step).
void shed_particles(const std::vector<Line>& lines, const LineParams& p,
                    std::vector<VortexParticle>& out);
/// Appends the bound vorticity of every line as particles (spacing <= p.spacing).
void bound_particles(const std::vector<Line>& lines, const LineParams& p,
                     std::vector<VortexParticle>& out);
/// The current geometry, circulation and velocities become the "before" of the next step.
void end_step(std::vector<Line>& lines);

}  // namespace flapsim::liftingline
