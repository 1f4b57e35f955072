// Parameter groups of the bird scenario kinds: each group's keys (name, unit, range, default,
// help) are declared once here and composed by every kind that uses them; each *_from reads
// them back into the plain spec structs of the modules (SI units, radians).
//
//   group       keys                                       read into
//   flow        flow.speed, flow.density, flow.viscosity   FlowParams
//   gravity     gravity                                    m/s^2 along +Z
//   anatomy     body.mass, body.frontal_area, body.cd,     bird::AnatomySpec (appendix A,
//               body.length, body.shoulder, wing.*,        section 3)
//               feathers.*, tendons.*
//   body        body.free_<c>, body.<c> for the six body   roles and lock / start values of
//               coordinates x, y, z, yaw, pitch, roll      bird::BirdSpec
//   gait        gait.q0_sY, A_sY, A_sX, q0_sZ, f,          bird::GaitParams, GaitRelations
//               gait.blend_time, gait.relations.*          (table 1, section 4.1)
//   polar       polar.files, polar.extension,              polar::TabulatedPolar and the
//               polar.stall, polar.lag_chords              separation lag (polar/)
//   resolution  resolution.h, cfl, core_over_h,            coupling::Resolution (and
//               line_points, mb_dt_max;                    CouplingOptions::sticky_baseline)
//               extraction.sticky_baseline
//   domain      domain.front, half_width, half_height,     coupling::Domain
//               bird_behind; wake.periods, outflow_length
//   wake        wake.cv_*, wake.frozen*                    coupling::DiagnosticsSpec
//   output      output.vtk_every, field_every, snapshots   coupling::OutputSpec
// The defaults are the Northern Bald Ibis of the paper (bird/anatomy.hpp), figure 6's gait and
// the standard air (core/air.hpp).
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <memory>

#include "flapsim/bird/bird.hpp"
#include "flapsim/bird/gait.hpp"
#include "flapsim/coupling/run.hpp"
#include "flapsim/scenario/schema.hpp"

namespace flapsim::cases {

struct FlowParams {
  double U0 = 0;   ///< m/s, flight speed
  double rho = 0;  ///< kg/m^3
  double nu = 0;   ///< m^2/s
};

void flow_keys(scenario::Schema& s);
FlowParams flow_from(const scenario::Params& p);

/// `gravity` (m/s^2 along +Z) with the kind's default (0: inertial loads only).
void gravity_key(scenario::Schema& s, double default_m_s2);

void anatomy_keys(scenario::Schema& s);
/// Throws InputError naming the scenario file for an inconsistent anatomy.
bird::AnatomySpec anatomy_from(const scenario::Params& p);

void body_keys(scenario::Schema& s);
/// The bird (anatomy, body roles and pose, gravity; feathers on or off).
bird::BirdSpec bird_from(const scenario::Params& p, bool feathers);

/// defaults_deg: q0_sY, A_sY, A_sX, q0_sZ (deg); figure 6's gait unless a kind starts elsewhere.
void gait_keys(scenario::Schema& s, const std::array<double, 4>& defaults_deg = {5, 2, 60, 30});
bird::GaitParams gait_from(const scenario::Params& p);
bird::GaitRelations relations_from(const scenario::Params& p);

void polar_keys(scenario::Schema& s);
/// The section polar and the lifting line's separation lag.
std::shared_ptr<const polar::Polar> polar_from(const scenario::Params& p,
                                               liftingline::LineParams& line);

void resolution_keys(scenario::Schema& s);
coupling::Resolution resolution_from(const scenario::Params& p);

void domain_keys(scenario::Schema& s);
coupling::Domain domain_from(const scenario::Params& p);

/// For a run of held birds: a run that stopped because a wing tip or the CG came within 3 h of
/// the grid's edge (the domain does not hold the bird at this h) as an InputError naming the
/// domain keys, with nothing reported; a run that completed passes.
void require_held_bird_inside(const coupling::RunResult& r);

void wake_keys(scenario::Schema& s);
coupling::DiagnosticsSpec diagnostics_from(const scenario::Params& p);

/// Output cadence with the kind's defaults (field_every < 0: the kind writes no wake fields).
void output_keys(scenario::Schema& s, int vtk_every, int field_every, int snapshots);
/// output.checkpoint_every (periods between checkpoints; coupling::OutputSpec), for the kinds
/// that `flapsim run --resume` continues (scenario::Kind::resumable).
void checkpoint_key(scenario::Schema& s);
coupling::OutputSpec output_from(const scenario::Params& p);

/// The coupled model of the bird kinds: bird, gait, flow, polar (the resolution is applied by
/// coupling::run_coupled).
coupling::CouplingOptions coupling_from(const scenario::Params& p);
/// Kind::plan of the coupled kinds: the grid, steps and memory of the run `periods` long that
/// coupling_from, resolution_from and domain_from describe.
nlohmann::json coupled_plan(const scenario::Params& p, int periods);

}  // namespace flapsim::cases
