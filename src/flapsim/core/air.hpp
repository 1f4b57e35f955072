// Properties of the air every flow in flapsim defaults to: the ICAO standard atmosphere at sea
// level (15 degC). Scenario keys (flow.density, flow.viscosity) take these as defaults; the
// algorithms take rho and nu as arguments and never read them from here.
#pragma once

namespace flapsim {

inline constexpr double kAirDensity = 1.225;      ///< kg/m^3, ISA sea level
inline constexpr double kAirViscosity = 1.48e-5;  ///< m^2/s, kinematic viscosity at 15 degC

}  // namespace flapsim
