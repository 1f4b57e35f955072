// Separation lag: a dynamic-stall model of the Oye type for the lifting line (paper section 2.2:
// "the evaluation of the lift coefficient can also be performed with lifting line using dynamic
// stall models"). The attachment f of a section (1 attached, 0 fully separated) is a state that
// relaxes to its static value with the time the flow takes to pass a few chords:
//   df/dt = (f_st(alpha) - f) / tau,      tau = a c / |V_perp|,  a = 4 chords        (S1)
//   C_L   = f C_L,att(alpha) + (1 - f) C_L,sep(alpha)                                 (S2)
// with the split of the static polar of polar.hpp (LiftSplit; Oye 1991, "Dynamic stall
// simulated as time lag of separation", 4th IEA Symposium on the Aerodynamics of Wind Turbines;
// a = 4 as commonly used with it, e.g. Hansen, Aerodynamics of Wind Turbines). When f = f_st
// (steady flow) (S2) is the static polar exactly; C_D and C_M are taken static.
//
// Why the lifting line needs it (docs/polar.md): past C_L,max the static dC_L/dalpha < 0 and
// a point's own downwash feeds back positively (loop gain ~ c |dC_L/dalpha| / (pi delta), 6-14
// for the ibis), so the discrete circulation equations have several solutions: a section can be
// attached or stalled with its neighbours unchanged, and which root a step finds depends on the
// history and on the resolution. With f frozen over a step, (S2) does not decrease with alpha
// for |alpha| <= 45 deg (C_L,att and the flat plate's C_L,sep both rise there), so each step's
// equations keep the structure of attached flow; the stall is carried by (S1), an ODE with the
// bounded rate 1/tau.
//
// Time integration of (S1): exponential, exact for alpha and tau frozen over the step, with those
// of the previous step (first order in time, as the coupling itself):
//   f^{n+1} = f_st^n + (f^n - f_st^n) exp(-dt / tau^n).                                 (S3)
#pragma once

#include "flapsim/polar/polar.hpp"

namespace flapsim::polar {

/// Which lift model the lifting line uses.
struct SeparationLag {
  bool enabled = false;  ///< false: the static polar (quasi-steady, the paper's model)
  double chords = 4.0;   ///< a in tau = a c / |V_perp| (S1)
};

/// (S2): the lift coefficient of a section with attachment f in [0, 1].
inline double lagged_lift(const LiftSplit& s, double f) {
  return f * s.cl_att + (1 - f) * s.cl_sep;
}

/// (S3): the attachment after a step dt (s) with the static attachment f_st and time constant
/// tau (s) held over it; tau = 0 (a section of zero chord) gives f_st.
double relax_attachment(double f, double f_st, double dt_s, double tau_s);

}  // namespace flapsim::polar
