// What a coupled run writes, one function per file layout (run.hpp decides when):
//   timeseries.csv    one row per step: time, forces and moment of the lines, per-wing forces,
//                     body drag, joint torques, power, solver counters, and (control volume on)
//                     the control-volume force and the lines' profile drag;
//   line_points.csv   per lifting-line point over the last period: geometry, the angle of
//                     attack the solver used and two estimates from the kinematics alone, the
//                     polar's coefficients, the separation lag's attachment, force, velocity;
//   fields/lines_*.vtp, skeleton_*.vtp, feathers_*.vtp   VTK poly data of the bird;
//   fields/wake_*.vti  VTK image data of the wake: "vorticity" (1/s), "vorticity_magnitude"
//                     (1/s) and "velocity" (m/s, frame D, free stream included);
//   wake_top.csv, wake_side.csv   largest |omega| across Z (top view) and Y (side view) of the
//                     computed and the frozen wake (figure 12);
//   wing_snapshots.json   the right wing's bones, feathers, line and sections at instants of
//                     the last period (figure 4).
// Units are in the column names; frame D = I (X forward, Y right wing, Z down).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flapsim/coupling/step.hpp"
#include "flapsim/io/csv.hpp"
#include "flapsim/io/output.hpp"
#include "flapsim/io/vtk.hpp"
#include "flapsim/vpm/grid.hpp"

namespace flapsim::coupling {

/// Columns of timeseries.csv; with_cv adds the control-volume columns.
std::vector<std::string> timeseries_columns(bool with_cv);
/// The row of step report r at t/T = t_over_T (without the control-volume columns); lcfl: the
/// flow's dt max|grad u| after the step.
std::vector<double> timeseries_row(const StepReport& r, double t_over_T, double lcfl);
/// Appends the control-volume columns: force on the box and on the second box (N; NaN when not
/// known), the lines' profile-drag force (N).
void append_cv_columns(std::vector<double>& row, const Vec3& F_box, const Vec3& F_box2,
                       const Vec3& D_profile);

std::vector<std::string> line_point_columns();
/// Rows of line_points.csv for the lines of the last step, at t/T = t_over_T.
void write_line_points(const CoupledBird& c, double t_over_T, io::CsvWriter& csv);

io::PolyData lines_poly(const CoupledBird& c);
/// The skeleton: body origin, shoulder, elbow, wrist, hand tip of each wing (frame I, m).
io::PolyData skeleton_poly(const bird::Bird& b, const multibody::Data& d);
/// The feathers' shafts (point data "feather": 0 = p3 ... 6 = s4) and each wing's trailing edge
/// through their tips, root to tip.
io::PolyData feathers_poly(const bird::Bird& b, const multibody::Data& d);
/// Vorticity omega (1/s) and velocity u_D (m/s) on grid g as VTK image data.
io::ImageData wake_image(const vpm::Grid& g, const vpm::VectorField& omega,
                         const vpm::VectorField* u_D);
/// Largest |omega| (1/s) along Z (along = 2: top view, rows x, y) or along Y (along = 1: side
/// view, rows x, z) of two fields, as rows x, y|z, real, frozen.
void write_projection(const vpm::Grid& g, const vpm::VectorField& real,
                      const vpm::VectorField& frozen, int along, io::CsvWriter& csv);
/// Writes OUT/wing_snapshots.json: the snapshots with their frame and the feathers' names.
/// Throws RunError if it cannot.
void write_wing_snapshots(io::Output& out, const nlohmann::json& snapshots);
/// The right wing at the last line solve (bones, feathers, line, sections, circulation).
nlohmann::json wing_snapshot(const CoupledBird& c, double t_over_T);

}  // namespace flapsim::coupling
