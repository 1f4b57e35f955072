// Fault injection for the reliability tests: the guards against NaN and Inf must stop a run with
// the step and the quantity named (exit 1, summary "failed"), and a test can only show that by
// making a NaN appear. With the environment variable FLAPSIM_FAULT="<site>@<n>" the n-th call
// (1-based, counted per process) of inject(<site>) returns true and the caller writes a NaN into
// the quantity of that site; every other call, and every call without the variable, returns
// false. Sites:
//   circulation  the lifting-line solve's first circulation guess (liftingline/solve.cpp)
//   particles    the first particle's strength at the start of a VPM step (vpm/solver_step.cpp)
//   body         the first integrated coordinate after a multibody RK4 step (multibody/integrator)
//   loads        the loads applied to the bird after the line solve (coupling/step.cpp)
// tests/app/nan_test.sh runs each kind family with each of its sites.
#pragma once

namespace flapsim::fault {

/// True at the call that FLAPSIM_FAULT names for `site` (not thread-safe: serial code only).
bool inject(const char* site);

}  // namespace flapsim::fault
