// Umbrella header of the swimmer composite: ephyra::Swimmer<Beam, Fluid, Coupler, Integrator>
// (the four slots of DESIGN.md composed, co-moving frame, half/full domain) and its observers.
#pragma once

#include "ephyra/swimmer/observers.hpp"
#include "ephyra/swimmer/swimmer.hpp"
