// The vortex sheet a lifting line sheds during one step (paper appendix B; docs/liftingline.md
// "Shedding"), as straight vortex-filament elements.
//
// Discrete bound line: "front panels" uniform in the arc fraction eta over the whole line,
// ceil(length / spacing) of them, whatever the points are (so a line of unchanged length keeps
// the same panels, and its trailing filaments the same eta, when its points are re-distributed).
// A front panel carries the mean over it of the reconstructed point circulation Gamma(eta): the
// cubic Hermite interpolant of the point values in Glauert's angle theta = acos(1 - 2 eta), with
// three-point (parabola) slopes. In theta a tip where Gamma ~ sqrt(distance) (a vanishing
// chord) is smooth, and so is any Gamma smooth in eta; the interpolant is exact for Gamma
// quadratic in theta and its error is O(D^3) (D the largest point interval in theta). Hence a
// steady line re-distributed between steps changes its panel values only by that small
// difference of two accurate interpolants, which is all it sheds as spurious spanwise vorticity
// (validation case `ll-remap-vpm`, docs/VALIDATION.md). A panel may span several points: its
// circulation is affine in up to (points spanned + 3) point circulations.
//
// The sheet spans the area the line swept through the fluid during the step: from the back
// edge (the previous front panels, moved with the fluid: previous points + u dt) to the current
// line. Both edges are parametrised by the normalised arc length of their own points, so the
// two lines may differ in number and placement of points. Lattice nodes = union of the back
// and front panel nodes (the same set when the line length is unchanged); M = ceil(max path length
// / spacing) levels between the edges. The elements are the edges of a lattice of closed vortex
// rings, cell (s,m) carrying C_sm = G_old,s + (m+1)/M (G_new,s - G_old,s), with G_old the back
// panel value and G_new the front panel value over lattice panel s, minus the current bound line
// plus the released previous bound line:
//   spanwise element, panel s, level m < M:   -(G_new,s - G_old,s) / M       (from dGamma/dt)
//   trailing element, node i, level m -> m+1:  C_(i,m) - C_(i-1,m)           (from dGamma/ds)
//   bound element, front panel p:              G_new,p   (not shed: the bound line)
// The back edge refines exactly the previous step's bound panels, and the front panels depend
// on the current line's length only (no growth of the node set). Hence bound(now) + all shed
// elements form closed vortex loops, for ANY point distributions: the integral of vorticity is
// zero and the divergence is zero (node by node) when the fluid velocity is uniform.
// Strengths are affine in the new point circulations (solved afterwards).
#pragma once

#include <vector>

#include "flapsim/core/types.hpp"
#include "flapsim/liftingline/line.hpp"

namespace flapsim::liftingline {

/// A vortex particle handed to the flow solver: position x (m, frame D), strength alpha =
/// integral of vorticity (m^3/s), volume vol (m^3).
struct VortexParticle {
  Vec3 x = Vec3::Zero();
  Vec3 alpha = Vec3::Zero();
  double vol = 0;
};

/// Circulation c0 + sum_i w[i] * gamma_now[j[i]] (m^2/s), j = point indices of the line
/// (n = the number of terms; a panel depends on every point it spans plus their neighbours).
struct Affine {
  double c0 = 0;
  int n = 0;
  std::vector<int> j;
  std::vector<double> w;
  void add(int idx, double weight);
  double operator()(const std::vector<double>& gamma_now) const;
};

struct Element {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();  ///< filament from a to b, m
  Affine strength;                          ///< its circulation
  bool bound = false;                       ///< part of the bound line (not shed)
};

struct Sheet {
  std::vector<Element> elements;
  int levels = 0;                   ///< M
  std::size_t nodes = 0;            ///< lattice nodes
  std::vector<double> front_eta;    ///< front panel nodes (arc fractions of the current line)
  std::vector<Affine> front_gamma;  ///< front panel circulations (one fewer than front_eta)
};

/// The previous bound line as the back edge sees it.
struct BackEdge {
  std::vector<Vec3> x;              ///< previous points moved with the fluid (x + u dt), m
  std::vector<double> eta;          ///< arc fractions of the previous points
  std::vector<double> panel_eta;    ///< previous front panel nodes (in that eta)
  std::vector<double> panel_gamma;  ///< previous front panel circulations, m^2/s
};

/// Front panel nodes of a line (arc fractions): ceil(line length / spacing) equal parts of [0, 1].
std::vector<double> front_nodes(const LineGeometry& now, double spacing);

/// now: current geometry; back: previous bound line; spacing: largest element length (m).
Sheet build_sheet(const LineGeometry& now, const BackEdge& back, double spacing);

/// Appends one particle per element (x = midpoint, alpha = C (b - a), vol) for the shed
/// elements (bound = false) or the bound ones (bound = true).
void sheet_particles(const Sheet& s, const std::vector<double>& gamma_now, bool bound, double vol,
                     std::vector<VortexParticle>& out);

}  // namespace flapsim::liftingline
