// The coarse jellyfishbot that the swimmer tests share: 20 beam elements per lappet
// (0.05 mm) and fluid elements of 0.1 mm at the swimmer, so every node is collocated (two
// points per fluid element, coupling/point_coupling.hpp). Each test adds what it varies.
#pragma once

#include <algorithm>
#include <cstddef>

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

/// \brief What two cycles of presets::jellyfishbot(p) from rest give: the mean speed of the
/// second (the first carries the start-up snap; the swimmer is periodic from the second on) and
/// the smallest tip-to-axis distance over both.
struct SecondCycle {
  double speed = 0;    // m/s
  double closest = 0;  // m
};

inline SecondCycle run_second_cycle(const presets::JellyfishbotParameters& p) {
  auto s = presets::jellyfishbot(p);
  SecondCycle r;
  r.closest = s.tip_axis_distance();
  auto track = [&](const auto& sw, double) { r.closest = std::min(r.closest, sw.tip_axis_distance()); };
  const std::size_t n = s.steps_per_cycle();
  s.integrate(n, track);
  const double y1 = s.body_position().y();
  s.integrate(n, track);
  r.speed = (s.body_position().y() - y1) * p.actuation_frequency;
  return r;
}

}  // namespace ephyra::test
