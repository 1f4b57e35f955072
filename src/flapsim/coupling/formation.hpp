// Formation flight: several birds in one resolved wake (the coupled run of run.hpp with a list
// of birds; docs/formation.md).
//
// Every bird is its own CoupledBird (lines, multibody, gait) on the one VpmSolver of the run
// (step.hpp, "Several birds in one flow"). A bird's place and timing relative to the leader:
//   - offset_D (m, frame D): the body is locked at the leader's body position + offset_D; a
//     bird ΔX behind, ΔY to the right and ΔZ below the leader has offset_D = (-ΔX, ΔY, ΔZ)
//     (X forward, Y toward the right wing, Z down; core/frames.hpp);
//   - phase (rad): its gait lags the leader's by phase, q(t) = q_leader(t - phase / (2 pi f)),
//     i.e. every joint's phase φ0_i of eq. 6 is lowered by phase. The spatial phase
//     φ = 2 pi f ΔX / U0 (spatial_phase) puts its wing where the leader's was when the air it
//     meets passed the leader: its wingtip follows the leader's wingtip path through the air.
// The domain (holding_birds) is the one bird's, grown to hold every bird with the same margins
// and the leader's wake (wake.periods) past the last one.
//
// What a run records of each bird (FormationRecord): its period means (eq. 7), solver health,
// and over the last period the mean position of each line point and the mean flow velocity its
// lines sampled there (free stream + wake + the other birds' bound vorticity).
#pragma once

#include <string>
#include <vector>

#include "flapsim/core/types.hpp"
#include "flapsim/coupling/resolution.hpp"
#include "flapsim/coupling/step.hpp"

namespace flapsim::coupling {

/// One bird of a formation (see above).
struct FormationBird {
  std::string name;              ///< in output names (timeseries_<name>.csv, ...)
  Vec3 offset_D = Vec3::Zero();  ///< m, frame D, from the leader's body position
  double phase = 0;              ///< rad, lag of its gait behind the leader's
};

/// The spatial phase (rad) of a bird dx_m (m) behind the leader at U0_m_s (m/s) and f_hz (Hz):
/// 2 pi f dx / U0.
double spatial_phase(double dx_m, double f_hz, double U0_m_s);

/// The model of bird b: model with the body locked at offset_D from its position and the gait's
/// phases lowered by b.phase. A bird at offset 0 and phase 0 is model exactly.
CouplingOptions placed(const CouplingOptions& model, const FormationBird& b);

/// d grown so that every bird (offsets_D, m, frame D) has the margins d gives the one bird at
/// the origin: d.front ahead of the frontmost, d.bird_behind and the wake behind the last, and
/// |Y|, |Z| grown by the largest |offset| (the grid stays symmetric about Y = 0 and Z = 0).
/// No offsets, or all zero: d itself.
Domain holding_birds(const Domain& d, const std::vector<Vec3>& offsets_D);

/// Eq. 7 over one period of one bird (as PeriodMean of run.hpp, with the quantities a
/// formation reports).
struct BirdPeriodMean {
  double FX = 0, FZ = 0;  ///< N, lifting lines, frame I
  double MY = 0;          ///< N m, about the bird's CoG
  double P = 0;           ///< W, both wings' joints
};

/// What a run measured of one bird of its formation.
struct FormationRecord {
  FormationBird bird;
  std::vector<BirdPeriodMean> periods;
  /// Last period, per line point ([side][point], the solver's order: right root -> tip, left
  /// tip -> root): the mean position (m, frame D), the mean sampled flow velocity (m/s, frame
  /// D: free stream + wake + the other birds' bound vorticity) and its part from the other
  /// birds' bound vorticity; steps averaged per side (a step whose line had another number of
  /// points is left out).
  std::vector<std::vector<Vec3>> x, u, u_other_bound;
  std::vector<long> samples{0, 0};  ///< steps in the means, per side
  long unconverged_steps = 0, polar_extended = 0, extraction_fallbacks = 0;
};

/// Adds the lines' points and flow sample of bird's last step to rec's last-period sums.
void add_line_sample(const CoupledBird& bird, FormationRecord& rec);
/// Turns rec's sums into means (once, at the end of the run).
void finish_line_sample(FormationRecord& rec);

}  // namespace flapsim::coupling
