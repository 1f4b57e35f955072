// multibody: umbrella header (model, state, kinematics, dynamics, energy, integrator).
#pragma once

#include "flapsim/multibody/dynamics.hpp"
#include "flapsim/multibody/energy.hpp"
#include "flapsim/multibody/integrator.hpp"
#include "flapsim/multibody/kinematics.hpp"
#include "flapsim/multibody/model.hpp"
#include "flapsim/multibody/state.hpp"
