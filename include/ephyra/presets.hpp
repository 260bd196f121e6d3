// Umbrella header of the presets: ready-built swimmers of published studies, with their
// reference parameters (the jellyfishbot of Pramanik, Verstappen & Onck 2023).
#pragma once

#include "ephyra/presets/jellyfishbot.hpp"
