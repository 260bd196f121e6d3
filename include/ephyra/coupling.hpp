// Umbrella header of the coupling slot: immersed point sets (solved beam points and
// prescribed obstacles), the influence-matrix cache, and the Lagrange-multiplier and
// penalty fictitious-domain couplers (Pramanik et al. 2023, Sec. II D); the coupler of the
// resistive-force fluid; the steady state of fluid, beam and points by one Newton (coupling/steady.hpp).
#pragma once

#include "ephyra/concepts/coupler.hpp"
#include "ephyra/base/immersed_points.hpp"
#include "ephyra/coupling/influence_cache.hpp"
#include "ephyra/coupling/point_coupling.hpp"
#include "ephyra/coupling/resistive_force.hpp"
#include "ephyra/coupling/steady.hpp"
