// Writes wing contours, feathers, first-guess and extracted lifting lines of synthetic wing
// poses over a period to a CSV for tools/plot_geometry.py (docs/geometry.md, the analogue of the
// paper's figure 4). Usage: geometry_figure_csv OUT.csv [n_poses] [n_points]
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "flapsim/core/error.hpp"

#include "flapsim/geometry/lifting_line.hpp"
#include "synthetic_wing.hpp"

using namespace flapsim;
using namespace flapsim::geometry;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: geometry_figure_csv OUT.csv [n_poses] [n_points]\n";
    return 2;
  }
  const int n_poses = argc > 2 ? std::atoi(argv[2]) : 8;
  const int n_points = argc > 3 ? std::atoi(argv[3]) : 30;
  std::ofstream out(argv[1]);
  out << "pose,kind,index,x,y,z\n";
  auto row = [&](int pose, const char* kind, std::size_t i, const Vec3& x) {
    out << pose << ',' << kind << ',' << i << ',' << x.x() << ',' << x.y() << ',' << x.z() << '\n';
  };
  for (int k = 0; k < n_poses; ++k) {
    const testing::SyntheticWing wing = testing::make_wing(testing::paper_gait_pose(k, n_poses));
    const WingContour c = build_wing_contour(wing.points);
    for (std::size_t i = 0; i < c.leading_edge.points.size(); ++i)
      row(k, "leading_edge", i, c.leading_edge.points[i]);
    for (std::size_t i = 0; i < c.trailing_edge.points.size(); ++i)
      row(k, "trailing_edge", i, c.trailing_edge.points[i]);
    row(k, "bone", 0, wing.points.shoulder);
    row(k, "bone", 1, wing.elbow);
    row(k, "bone", 2, wing.points.wrist);
    row(k, "bone", 3, wing.points.hand_tip);
    for (std::size_t f = 0; f < wing.feathers.size(); ++f) {
      row(k, "feather_root", f, wing.feathers[f].root);
      row(k, "feather_tip", f, wing.feathers[f].tip);
    }
    const LiftingLine guess = first_guess_line(c, uniform_distribution(n_points), 1.0);
    ExtractionOptions opt;
    opt.n_points = n_points;
    LiftingLine line;
    try {
      line = extract_lifting_line(c, opt);
    } catch (const RunError& e) {
      std::printf("pose %d: %s\n", k, e.what());
      line.max_residual = -1;
    }
    for (std::size_t i = 0; i < guess.points.size(); ++i)
      row(k, "first_guess", i, guess.points[i].position);
    for (std::size_t i = 0; i < line.points.size(); ++i) {
      row(k, "line", i, line.points[i].position);
      row(k, "section_le", i, line.points[i].leading);
      row(k, "section_te", i, line.points[i].trailing);
    }
    std::printf("pose %d: first-guess max|c.t| = %.3g, extracted %.3g after %d iterations\n", k,
                guess.max_residual, line.max_residual, line.iterations);
  }
  return 0;
}
