// The field range of fastest swimming, against the paper: Pramanik, Verstappen & Onck (2023),
// Sec. IV C and Fig. 12(a), find that the jellyfishbot's speed rises with the range of B0 and
// peaks near 30.5 mT (jellyfishbot_reference.csv: optimum_field_range), beyond which the lappets
// are driven so far that the strokes stop paying. This is the one published figure of the
// reference model that does not depend on the speed level, which the model misses by a factor
// of about 7 (README, "The jellyfishbot reference case"): it tests the balance of magnetic and
// elastic forces and the nonlinearity of the lappets, not the calibration of c.
//
// The preset's stroke (its calibrated shape) is scaled by k = range / 20 mT, as Table II's k
// scales it, and c is the mean speed of the second cycle (the first starts from rest; the swimmer
// is periodic from the second on). Coarse discretisation of tests/coarse_swimmer.hpp with
// dt = 0.25 ms (jellyfishbot --coarse).
//
// Asserted: (1) the speed is an interior maximum of the sampled ranges 20, 25, 30.5, 36, 41 mT,
// strictly rising to it and falling after it; (2) the vertex of the parabola through the best
// sample and its two neighbours lies within 15 % of 30.5 mT (4.6 mT, less than the 5.5 mT
// spacing of the samples around it). Measured while writing the test: c = 0.314 / 0.404 /
// 0.496 / 0.477 / 0.009 mm/s at 20 / 25 / 30.5 / 36 / 41 mT, vertex 32.3 mT (6 % above the
// paper's). The fall beyond is steep: at 40 mT the relaxation carries the body back 0.63 mm and
// the contraction forward 0.65 mm, and they nearly cancel.
// ctest-labels: unit;swimmer
// ctest-timeout: 300
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <vector>

#include "check.hpp"
#include "coarse_swimmer.hpp"
#include "ephyra/presets.hpp"

using namespace ephyra;

namespace {

double second_cycle_speed(double range) {
  presets::JellyfishbotParameters p = test::coarse_jellyfishbot();
  p.time_step = 0.25e-3;
  p.field_prefactor = range / p.field_range;
  auto s = presets::jellyfishbot(p);
  const std::size_t n = s.steps_per_cycle();
  s.integrate(n);
  const double y1 = s.body_position().y();
  s.integrate(n);
  return (s.body_position().y() - y1) * p.actuation_frequency;
}

}  // namespace

int main() {
  std::cout << std::unitbuf;
  const presets::JellyfishbotParameters reference;
  const double optimum = reference.optimum_field_range;  // 30.5 mT, Sec. IV C
  const std::vector<double> ranges{20e-3, 25e-3, optimum, 36e-3, 41e-3};
  std::vector<double> c;
  for (double r : ranges) {
    const auto t0 = std::chrono::steady_clock::now();
    c.push_back(second_cycle_speed(r));
    std::cout << std::setprecision(4) << "field range " << r * 1e3 << " mT: c = " << c.back() * 1e3 << " mm/s ("
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s)\n";
  }
  std::size_t best = 0;
  for (std::size_t k = 1; k < c.size(); ++k)
    if (c[k] > c[best]) best = k;
  EPHYRA_CHECK(best > 0 && best + 1 < c.size());
  for (std::size_t k = 1; k < c.size(); ++k) {
    if (k <= best) {
      EPHYRA_CHECK(c[k] > c[k - 1]);
    } else {
      EPHYRA_CHECK(c[k] < c[k - 1]);
    }
  }
  if (best > 0 && best + 1 < c.size()) {
    // vertex of the parabola through (r_{b-1}, c_{b-1}), (r_b, c_b), (r_{b+1}, c_{b+1})
    const double x0 = ranges[best - 1], x1 = ranges[best], x2 = ranges[best + 1];
    const double y0 = c[best - 1], y1 = c[best], y2 = c[best + 1];
    const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
    const double curvature = (d12 - d01) / (x2 - x0);
    const double vertex = 0.5 * (x0 + x1) - d01 / (2 * curvature);
    std::cout << "peak of the speed near " << vertex * 1e3 << " mT (paper: " << optimum * 1e3 << " mT), c there about "
              << (y1 + (vertex - x1) * (d01 + curvature * (vertex - x0))) * 1e3 << " mm/s\n";
    EPHYRA_CHECK(curvature < 0);
    EPHYRA_CHECK(std::abs(vertex - optimum) <= 0.15 * optimum);
  }
  return ephyra::test::report();
}
