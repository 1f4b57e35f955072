// Extension of a polar table beyond its last alpha node: a blend from the table's edge value to
// flat-plate post-stall coefficients (Hoerner's flat plate, normal-force model):
//   C_N = C_D90 sin(alpha)                           normal-force coefficient
//   C_L,fp = C_N cos(alpha) = (C_D90/2) sin(2 alpha)   (= 2 sin a cos a for C_D90 = 2)
//   C_D,fp = C_D0 + C_N sin(alpha) = C_D0 + C_D90 sin^2(alpha)
//   C_M,fp = -C_N * arm,  arm = |sin a|/4 (|a| <= 90 deg), 1/2 - |sin a|/4 (reversed flow):
//            the centre of pressure moves from the quarter chord toward mid-chord.
// with C_D0 the table's smallest C_D. Between the edge node alpha_e and alpha_e +- blend the
// result is  C = (1 - w) C_edge + w C_fp(alpha),  w = sin^2(pi/2 * |alpha - alpha_e| / blend),
// which is continuous at the edge and pure flat plate past the blend width. This is a crude
// model of a stalled section; every use is counted by Polar::usage() and reported.
//
// Alternative (ExtensionModel::kHoldEdge, selectable, same counting): the table's edge
// coefficients held constant beyond it, C(alpha) = C(alpha_e): C_L saturates at the table's
// last value (near C_L,max for the AS6092 tables, which end at 16 deg) and C_D, C_M stay at
// their edge values, with no post-stall drag rise. It is not a stall model: it is the reading
// "the method assumes attached flow" (paper section 2.2) pushed to its end, a bound that shows
// how much of a result comes from what the extension assumes beyond the data
// (docs/polar.md).
#pragma once

#include <string>

#include "flapsim/polar/polar.hpp"

namespace flapsim::polar {

enum class ExtensionModel {
  kFlatPlate,  ///< blend to the flat plate (default; see above)
  kHoldEdge,   ///< the table's edge coefficients held constant (see above)
};

/// "flat-plate" or "hold-edge".
const char* extension_model_name(ExtensionModel m);
/// Inverse of extension_model_name; InputError (where = `where`) for any other name.
ExtensionModel parse_extension_model(const std::string& name, const std::string& where);

struct FlatPlateExtension {
  double blend = 0.17453292519943295;  ///< rad, width of the blend from the table edge (10 deg)
  double cd90 = 2.0;                   ///< flat-plate drag coefficient normal to the flow
  ExtensionModel model = ExtensionModel::kFlatPlate;  ///< which extension extend() applies
};

/// Flat-plate coefficients at alpha (rad), with zero-lift drag cd0.
Coefficients flat_plate(const FlatPlateExtension& ext, double alpha, double cd0);

/// Extended coefficients at alpha (rad) outside the table; alpha_edge (rad) is the nearest table
/// node and edge its coefficients; cd0 the table's smallest C_D. ext.model selects the flat-
/// plate blend or the held edge. Sets alpha_extended.
Coefficients extend(const FlatPlateExtension& ext, double alpha, double alpha_edge,
                    const Coefficients& edge, double cd0);

}  // namespace flapsim::polar
