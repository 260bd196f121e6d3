// The contracts of the four slots of Swimmer<Beam, Fluid, Coupler, Integrator>,
// one C++20 concept per slot in namespace ephyra::concepts, plus those of the
// magnetics building blocks (magnetization profiles and field waveforms).
#pragma once

#include "ephyra/concepts/beam.hpp"
#include "ephyra/concepts/fluid.hpp"
#include "ephyra/concepts/coupler.hpp"
#include "ephyra/concepts/integrator.hpp"
#include "ephyra/magnetics/concepts.hpp"
