// The coarse jellyfishbot that the swimmer tests share: 20 beam elements per lappet
// (0.05 mm) and fluid elements of 0.1 mm at the swimmer, so every node is collocated (two
// points per fluid element, coupling/point_coupling.hpp). Each test adds what it varies.
#pragma once

#include "ephyra/presets.hpp"

namespace ephyra::test {

inline presets::JellyfishbotParameters coarse_jellyfishbot() {
  presets::JellyfishbotParameters p;
  p.beam_elements = 40;
  p.fluid_fine_size = 0.1e-3;
  p.fluid_coarse_size = 0.4e-3;
  p.fluid_growth = 1.3;
  p.refine_below = 0.7e-3;
  p.refine_above = 0.9e-3;
  p.refine_beyond_tip = 0.2e-3;
  return p;
}

}  // namespace ephyra::test
