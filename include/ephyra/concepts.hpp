// The contracts of the four slots of Swimmer<Beam, Fluid, Coupler, Integrator>,
// one C++20 concept per slot in namespace ephyra::concepts.
#pragma once

#include "ephyra/concepts/integrator.hpp"
