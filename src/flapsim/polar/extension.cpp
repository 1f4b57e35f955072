#include "flapsim/polar/extension.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flapsim/core/error.hpp"

namespace flapsim::polar {

Coefficients flat_plate(const FlatPlateExtension& ext, double alpha, double cd0) {
  const double s = std::sin(alpha), c = std::cos(alpha);
  const double cn = ext.cd90 * s;
  const double arm =
      std::abs(alpha) <= std::numbers::pi / 2 ? 0.25 * std::abs(s) : 0.5 - 0.25 * std::abs(s);
  Coefficients r;
  r.cl = cn * c;
  r.cd = cd0 + cn * s;
  r.cm = -cn * arm;
  return r;
}

const char* extension_model_name(ExtensionModel m) {
  return m == ExtensionModel::kHoldEdge ? "hold-edge" : "flat-plate";
}

ExtensionModel parse_extension_model(const std::string& name, const std::string& where) {
  if (name == "flat-plate") return ExtensionModel::kFlatPlate;
  if (name == "hold-edge") return ExtensionModel::kHoldEdge;
  throw InputError(where, "unknown polar extension '" + name + "' (flat-plate or hold-edge)");
}

Coefficients extend(const FlatPlateExtension& ext, double alpha, double alpha_edge,
                    const Coefficients& edge, double cd0) {
  if (ext.model == ExtensionModel::kHoldEdge) {
    Coefficients r = edge;
    r.alpha_extended = true;
    return r;
  }
  const double x = std::min(1.0, std::abs(alpha - alpha_edge) / ext.blend);
  const double sw = std::sin(0.5 * std::numbers::pi * x);
  const double w = sw * sw;
  const Coefficients fp = flat_plate(ext, alpha, cd0);
  Coefficients r;
  r.cl = (1 - w) * edge.cl + w * fp.cl;
  r.cd = (1 - w) * edge.cd + w * fp.cd;
  r.cm = (1 - w) * edge.cm + w * fp.cm;
  r.alpha_extended = true;
  return r;
}

}  // namespace flapsim::polar
