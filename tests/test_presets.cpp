// The jellyfishbot preset's parameters refuse what cannot work before anything is built, naming
// the parameter and its value: a fluid element so fine that the grid would not fit any memory
// (fluid_fine_size = 1e-9 m: some 1e13 unknowns), while the defaults, the coarse grid and a grid
// twice finer than the default pass. The Table II rows carry the paper's values (E = 12 EI / h^3).
// The one switch of the domain's reading (DomainTreatment) builds what each reading says: the
// co-moving grids travel with the body over a bottom at rest in the lab (u = 0 whatever the
// frame's velocity) or an open one (traction-free); the lab channel is at rest, its bottom a
// no-slip wall vertical_proximity below the start, and it reaches channel_travel higher.
// ctest-labels: unit
#include <cmath>
#include <type_traits>

#include "check.hpp"
#include "ephyra/presets/jellyfishbot.hpp"
#include "ephyra/swimmer/swimmer.hpp"

int main() {
  using namespace ephyra;
  presets::JellyfishbotParameters p;
  p.validate();  // the defaults
  presets::make_coarse(p);
  p.validate();
  presets::JellyfishbotParameters fine;
  fine.fluid_fine_size = 0.02e-3;
  fine.validate();  // twice finer than the default: some 130 k unknowns in the box, allowed
  presets::JellyfishbotParameters absurd;
  absurd.fluid_fine_size = 1e-9;
  EPHYRA_CHECK(test::throws_with<InvalidParameter>([&] { absurd.validate(); }, "jellyfishbot.fluid_fine_size = 1e-09 m"));
  EPHYRA_CHECK(test::throws_with<InvalidParameter>([&] { (void)presets::jellyfishbot(absurd); }, "velocity unknowns"));
  // 2 um elements: the lab channel's box alone would hold some 11 million unknowns
  presets::JellyfishbotParameters tall;
  tall.fluid_fine_size = 2e-6;
  EPHYRA_CHECK(test::throws_with<InvalidParameter>([&] { tall.validate(); }, "fluid_fine_size"));
  // Table II row 16 (water): mu, f_m, k and E from EI at the printed thickness
  presets::JellyfishbotParameters water;
  water.apply(presets::table_two_row(16));
  EPHYRA_CHECK_REL(water.fluid_viscosity, 0.0008, 1e-15);
  EPHYRA_CHECK_REL(water.youngs_modulus, 12 * 12.24e-9 / std::pow(water.thickness, 3), 1e-12);
  EPHYRA_CHECK_REL(water.field_prefactor, 0.7, 1e-15);
  // the domain treatments
  using presets::DomainTreatment;
  const Vector2 frame_velocity(0.0, 1e-3);  // the grid moving up at 1 mm/s
  double top[3] = {0, 0, 0};
  int k = 0;
  for (const DomainTreatment d : {DomainTreatment::comoving_quiescent, DomainTreatment::comoving_open,
                                  DomainTreatment::lab_channel}) {
    presets::JellyfishbotParameters q;
    q.domain = d;
    const auto bc = presets::jellyfishbot_boundaries(q, DomainMode::half);
    const auto grid = presets::jellyfishbot_grid(q, DomainMode::half);
    const auto o = q.swimmer_options();
    EPHYRA_CHECK_NEAR(grid.y_lines().front(), -q.vertical_proximity, 1e-15);  // the bottom, below the start
    EPHYRA_CHECK(bc.top.kind == fluid::BoundaryKind::traction_free && bc.left.kind == fluid::BoundaryKind::symmetry);
    if (d == DomainTreatment::comoving_open) {
      EPHYRA_CHECK(bc.bottom.kind == fluid::BoundaryKind::traction_free);
    } else {
      EPHYRA_CHECK(bc.bottom.kind == fluid::BoundaryKind::velocity);
      EPHYRA_CHECK(bc.bottom.velocity_function(1e-3, -q.vertical_proximity, 0.1, frame_velocity).norm() == 0.0);
    }
    EPHYRA_CHECK((o.frame == FrameMotion::lab_fixed) == (d == DomainTreatment::lab_channel));
    top[k++] = grid.y_lines().back();
  }
  const presets::JellyfishbotParameters reference;
  EPHYRA_CHECK(reference.domain == DomainTreatment::lab_channel);  // the preset's reading (examples/calibrate)
  EPHYRA_CHECK_NEAR(top[0], reference.domain_height - reference.vertical_proximity, 1e-15);
  EPHYRA_CHECK_NEAR(top[1], top[0], 1e-15);
  EPHYRA_CHECK_NEAR(top[2] - top[0], reference.channel_travel, 1e-15);
  // the profiles: paper restores the paper's discretisation over a changed p; fast is generalized-alpha,
  // which presets::jellyfishbot(p) refuses by name (its swimmer is another type) and with_integrator hands on
  {
    const presets::JellyfishbotParameters d;
    presets::JellyfishbotParameters q;
    presets::make_coarse(q);
    q.newmark_gamma = 0.5;
    presets::make_paper(q);
    EPHYRA_CHECK(q.beam_elements == d.beam_elements && q.time_step == d.time_step && q.fluid_fine_size == d.fluid_fine_size &&
                 q.fluid_coarse_size == d.fluid_coarse_size && q.fluid_growth == d.fluid_growth &&
                 q.newmark_gamma == d.newmark_gamma && q.integrator == presets::TimeIntegrator::newmark);
    presets::JellyfishbotParameters f;
    presets::make_fast(f);
    f.validate();
    EPHYRA_CHECK(f.integrator == presets::TimeIntegrator::generalized_alpha && f.time_step == 2 * d.time_step &&
                 f.fluid_fine_size < d.fluid_coarse_size && f.fluid_fine_size > d.fluid_fine_size);
    EPHYRA_CHECK(test::throws_with<InvalidParameter>([&] { (void)presets::jellyfishbot(f); }, "jellyfishbot.integrator"));
    const bool alpha = presets::with_integrator(f, [](auto i) { return std::is_same_v<decltype(i), time::GeneralizedAlpha>; });
    const bool newmark = presets::with_integrator(d, [](auto i) { return std::is_same_v<decltype(i), time::Newmark>; });
    EPHYRA_CHECK(alpha && newmark);
    EPHYRA_CHECK(presets::integrator_name(f) == "generalized-alpha rho_inf = 0.8");
  }
  return ephyra::test::report();
}
