// Post-processing of a run's history: swimming kinematics per cycle (d, c, C, r/k/g, GR,
// NAS, steady state, failure modes) and the paper's nondimensional numbers.
#pragma once

#include "ephyra/analysis/kinematics.hpp"
#include "ephyra/analysis/nondimensional.hpp"
