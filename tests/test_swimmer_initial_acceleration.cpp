// The swimmer's start (SwimmerOptions::initial_acceleration): which integrators get the coupled
// a_0, that finding it leaves no trace in the state the run starts from, and that the a_0 found
// belongs to the initial level. The evidence that it is the consistent one, the observed order of
// trapezoidal Newmark and generalized-alpha from an impulsive start, is examples/convergence
// --validate (CTest example_convergence_validate).
// ctest-labels: unit;swimmer
#include <cmath>
#include <iostream>
#include <string>

#include "check.hpp"
#include "coarse_swimmer.hpp"
#include "ephyra/presets.hpp"
#include "ephyra/swimmer.hpp"
#include "ephyra/time.hpp"

namespace {

using namespace ephyra;

template <class A, class B>
bool same_run_state(const A& a, const B& b) {
  return a.time() == b.time() && a.step_count() == b.step_count() &&
         a.beam().configuration() == b.beam().configuration() && a.beam().velocity() == b.beam().velocity() &&
         a.fluid().velocity() == b.fluid().velocity() && a.coupler().multipliers() == b.coupler().multipliers();
}

}  // namespace

int main() {
  presets::JellyfishbotParameters p = test::coarse_jellyfishbot();
  const time::Newmark paper(time::NewmarkParameters{1.0, 0.5});
  const time::Newmark trapezoidal(time::NewmarkParameters{0.5, 0.25});
  const time::GeneralizedAlpha alpha(time::GeneralizedAlphaParameters{0.8});

  // (1) automatic: coupled exactly for the integrators whose step reads a_n (not Newmark (1, 1/2))
  EPHYRA_CHECK(!presets::jellyfishbot(p, paper).started_coupled());
  EPHYRA_CHECK(presets::jellyfishbot(p, trapezoidal).started_coupled());
  EPHYRA_CHECK(presets::jellyfishbot(p, alpha).started_coupled());
  {  // zero on request: a_0 = 0 for generalized-alpha too
    presets::JellyfishbotParameters z = p;
    z.initial_acceleration = InitialAcceleration::zero;
    auto s = presets::jellyfishbot(z, alpha);
    EPHYRA_CHECK(!s.started_coupled() && s.beam().acceleration().isZero(0.0));
  }

  // (2) the start leaves no trace: Newmark (1, 1/2) reads no a_0, so a coupled start, which runs a
  //     short step and restores the initial level, must take bit for bit the zero start's steps
  {
    presets::JellyfishbotParameters c = p, z = p;
    c.initial_acceleration = InitialAcceleration::coupled;
    z.initial_acceleration = InitialAcceleration::zero;
    auto a = presets::jellyfishbot(c, paper);
    auto b = presets::jellyfishbot(z, paper);
    EPHYRA_CHECK(a.started_coupled());
    // after the coupled start: t = 0, step 0, fluid and beam at rest, the loaded beam's a_0 != 0
    EPHYRA_CHECK(a.step_count() == 0 && a.time() == 0.0 && a.fluid().time() == 0.0);
    EPHYRA_CHECK(a.fluid().velocity().isZero(0.0) && a.beam().velocity().isZero(0.0));
    EPHYRA_CHECK(!a.beam().acceleration().isZero(0.0));
    a.integrate(30);
    b.integrate(30);
    EPHYRA_CHECK(same_run_state(a, b));
  }

  // (3) the a_0 is a property of the initial level, not of the run's step: it does not depend on dt
  //     beyond the short step's O(dt0) error (dt0 = dt / 1000). The lappet tip's vertical a_0.
  {
    const auto tip_rate = [&](const presets::JellyfishbotParameters& q) {
      auto s = presets::jellyfishbot(q, trapezoidal);
      return s.beam().acceleration()(3 * (s.beam().node_count() - 1) + 1);
    };
    presets::JellyfishbotParameters half_dt = p;
    half_dt.time_step = 0.5 * p.time_step;
    const double a0 = tip_rate(p), a0_half = tip_rate(half_dt);
    std::cout << "tip a_0 (m/s^2): dt = " << p.time_step << " s: " << a0 << ", dt / 2: " << a0_half << "\n";
    EPHYRA_CHECK(std::abs(a0) > 0 && std::abs(a0 - a0_half) <= 1e-3 * std::abs(a0));
  }
  return test::report();
}
