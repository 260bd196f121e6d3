// ephyra: magnetically actuated soft swimmers in 2D (Pramanik, Verstappen & Onck,
// Phys. Rev. E 107, 014607, 2023) as a header-only C++20 library. This umbrella
// header gathers every component.
#pragma once

#include "ephyra/types.hpp"
#include "ephyra/errors.hpp"
#include "ephyra/concepts.hpp"
#include "ephyra/time.hpp"
