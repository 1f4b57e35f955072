// What the fixed-body control kinds (`ibis-identify` in control_cases.cpp, `ibis-equilibrium`
// in equilibrium_cases.cpp) share: their keys, the run spec, the gait and force vectors of
// control/ (q = [q0_sY, A_sY, A_sX, q0_sZ] rad; F = [F_Z, F_X, M_Y] N, N, N m, M_Y with the
// wings' weight), the reference quantities and the equilibrium's targets.
#pragma once

#include <array>
#include <string>

#include <nlohmann/json.hpp>

#include "flapsim/cases/params.hpp"
#include "flapsim/coupling/run.hpp"

namespace flapsim::cases {

extern const char* const kGaitParamName[4];  ///< "q0_sY", "A_sY", "A_sX", "q0_sZ"

/// The bird kinds' parameter groups with the kind's gait defaults (deg).
void controlled_bird_keys(scenario::Schema& s, const std::array<double, 4>& gait_deg);
/// The coupled run of the bird (no diagnostics, period means only).
coupling::RunSpec controlled_run_spec(const scenario::Params& p, const std::string& label);

VecX gait_vector(const bird::GaitParams& g);               ///< q (rad)
bird::GaitParams gait_params(const VecX& q, double f_Hz);  ///< from q (rad)
VecX force_vector(const coupling::PeriodMean& m);          ///< F, M_Y = lines + wings' weight

/// Dynamic pressure (Pa), wing area S (m^2), mean chord (m), weight and body drag (N).
struct Reference {
  double q = 0, S = 0, cbar = 0, weight = 0, body_drag = 0;
};
Reference reference_of(const coupling::RunResult& r, const scenario::Params& p);
/// [-W, D_body, 0]: lift = weight, line thrust = body drag, no moment.
VecX force_target(const Reference& ref);

/// snprintf with four numbers (unused ones ignored by the format).
std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0);
/// Writes OUT/name (RunError on I/O failure).
void write_json(io::Output& out, const std::string& name, const nlohmann::json& j);

}  // namespace flapsim::cases
