// The jellyfishbot of Pramanik, Verstappen & Onck, Phys. Rev. E 107, 014607 (2023): every
// reference value (Sec. II E, II G, III B, IV C), the stroke variants of Table I, the 17 rows of
// Table II, the three readings of the paper's domain (DomainTreatment) and a ready-built Swimmer.
//
// The paper does not give the field waveform B0(t) as numbers (its Fig. 2(b)), so
// magnetics::JellyfishStroke builds it from what the paper states and leaves shape parameters
// free; the values below are the reference-case calibration that examples/calibrate reruns in
// one command, under the paper's own description of the stroke. Its evidence, the scorecard
// against the paper's statements and the distance to the paper's 2.07 mm/s are on that
// example's results page, examples/calibrate/README.md.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ephyra/beam/corotational.hpp"
#include "ephyra/concepts/integrator.hpp"
#include "ephyra/base/beam_section.hpp"
#include "ephyra/coupling/point_coupling.hpp"
#include "ephyra/errors.hpp"
#include "ephyra/fluid/boundary.hpp"
#include "ephyra/fluid/grid.hpp"
#include "ephyra/fluid/taylor_hood.hpp"
#include "ephyra/magnetics/jellyfish_stroke.hpp"
#include "ephyra/magnetics/magnetization.hpp"
#include "ephyra/swimmer/swimmer.hpp"
#include "ephyra/time/generalized_alpha.hpp"
#include "ephyra/time/newmark.hpp"

namespace ephyra::presets {

/// \brief The time integrator of JellyfishbotParameters: the paper's Newmark family (gamma, beta)
/// or the generalized-alpha method of Chung & Hulbert (1993).
enum class TimeIntegrator { newmark, generalized_alpha };

/// \brief The stroke variants of Table I (phase split relaxation / contraction / glide, % of
/// the period). S1 is the reference 30 / 48.3 / 21.7.
enum class StrokeVariant { S1, S2, S3, S4, S5, S6, S7, S8, S9 };

/// \brief One row of Table I of Pramanik et al. (2023): phase split and the speed they report.
struct StrokeVariantData {
  std::string_view id;
  double relaxation_fraction;
  double contraction_fraction;
  double glide_fraction;
  double reported_speed;  ///< c (m/s) reported in Table I
  double reported_speed_ratio;  ///< C = c / c_S1 reported in Table I
};

/// \brief Table I of Pramanik et al. (2023): phase split and reported speed of S1 .. S9.
[[nodiscard]] inline StrokeVariantData stroke_variant(StrokeVariant v) {
  switch (v) {
    case StrokeVariant::S1: return {"S1", 0.30, 0.483, 0.217, 2.07e-3, 1.00};
    case StrokeVariant::S2: return {"S2", 0.60, 0.18335, 0.21665, 2.19e-3, 1.06};
    case StrokeVariant::S3: return {"S3", 0.10, 0.45, 0.45, 2.33e-3, 1.13};
    case StrokeVariant::S4: return {"S4", 0.40, 0.20, 0.40, 2.17e-3, 1.05};
    case StrokeVariant::S5: return {"S5", 0.30, 0.217, 0.483, 2.22e-3, 1.07};
    case StrokeVariant::S6: return {"S6", 0.15, 0.15, 0.70, 1.53e-3, 0.74};
    case StrokeVariant::S7: return {"S7", 0.333, 0.333, 0.334, 2.31e-3, 1.12};
    case StrokeVariant::S8: return {"S8", 0.50, 0.0, 0.50, 2.36e-3, 1.14};
    case StrokeVariant::S9: return {"S9", 0.0, 0.50, 0.50, 2.26e-3, 1.09};
  }
  throw InvalidParameter("stroke_variant: unknown variant");
}

/// \brief One row of Table II of Pramanik et al. (2023): a fluid, the actuation frequency, the
/// lappets' bending stiffness and the field prefactor they chose for it, and the speed ratio
/// C = c / c_ref they report.
struct TableTwoRow {
  int row;                    ///< 1 .. 17, in the table's order
  std::string_view fluid;     ///< castor_oil, reference_fluid, vegetable_oil, blood, water
  double viscosity;           ///< mu (Pa s)
  double frequency;           ///< f_m (Hz)
  double bending_stiffness;   ///< EI per unit depth (Pa m^3; the table prints it in 1e-9 Pa m^3)
  double prefactor;           ///< k: the field is k times the reference stroke
  double reported_ratio;      ///< C reported in Table II
};

/// \brief Table II of Pramanik et al. (2023), its 17 rows in order.
[[nodiscard]] inline const std::array<TableTwoRow, 17>& table_two() {
  static const std::array<TableTwoRow, 17> rows{{
      {1, "castor_oil", 0.25, 10, 4.58e-9, 1.5, 0.76},
      {2, "castor_oil", 0.25, 10, 4.12e-9, 1.5, 0.87},
      {3, "castor_oil", 0.25, 10, 3.43e-9, 1.5, 0.85},
      {4, "reference_fluid", 0.1, 10, 4.23e-9, 1.0, 1.75},
      {5, "reference_fluid", 0.1, 5, 4.23e-9, 1.0, 1.00},
      {6, "vegetable_oil", 0.035, 10, 4.58e-9, 1.5, 1.76},
      {7, "vegetable_oil", 0.035, 10, 13.39e-9, 1.5, 1.02},
      {8, "vegetable_oil", 0.035, 10, 6.52e-9, 1.5, 1.57},
      {9, "vegetable_oil", 0.035, 5, 5.72e-9, 1.2, 1.78},
      {10, "vegetable_oil", 0.035, 5, 3.6e-9, 1.2, 0.81},
      {11, "vegetable_oil", 0.035, 5, 4.58e-9, 1.2, 1.71},
      {12, "vegetable_oil", 0.035, 5, 6.52e-9, 1.2, 0.65},
      {13, "vegetable_oil", 0.035, 5, 11.10e-9, 1.2, 1.20},
      {14, "blood", 0.004, 5, 4.58e-9, 0.8, 1.28},
      {15, "blood", 0.004, 5, 5.72e-9, 0.8, 0.99},
      {16, "water", 0.0008, 5, 12.24e-9, 0.7, 1.10},
      {17, "water", 0.0008, 5, 13.39e-9, 0.7, 0.80},
  }};
  return rows;
}

/// \brief Row `row` (1 .. 17) of Table II. \throws InvalidParameter outside that range.
[[nodiscard]] inline const TableTwoRow& table_two_row(int row) {
  require_in_range("table_two.row", row, 1, 17);
  return table_two()[static_cast<std::size_t>(row - 1)];
}

/// \brief How the paper's domain is read. The paper gives a 5 x 4 mm domain with a traction-free
/// top and no-slip bottom and side walls (Sec. II E), but its swimmer travels about 4 mm in the
/// 10 cycles of Fig. 6 and the text keeps the bottom at a fixed "vertical proximity" (Fig. 7),
/// so the domain must have moved with the swimmer, and what its bottom then did is not said.
/// The three readings differ physically; the side walls are the channel's, at rest, in all.
enum class DomainTreatment {
  /// The grid travels with the body; its bottom, vertical_proximity below the swimmer, holds the
  /// fluid at rest in the lab (u = 0): a swimmer in a quiescent fluid truncated at that depth.
  comoving_quiescent,
  /// The grid travels with the body; its bottom is open (traction-free): the swimmer's wake
  /// leaves through it freely, as in a deep fluid whose far field is not held at rest.
  comoving_open,
  /// The grid is at rest in the lab: a channel with a no-slip bottom wall vertical_proximity
  /// below the swimmer's start, open at the top, tall enough for channel_travel of swimming;
  /// the refinement covers the path. The only reading in which Fig. 7's vertical proximity is
  /// the distance to a real wall (near it at the start, the swimmer then swims away from it).
  lab_channel
};

[[nodiscard]] inline std::string_view domain_name(DomainTreatment d) {
  switch (d) {
    case DomainTreatment::comoving_quiescent: return "comoving_quiescent";
    case DomainTreatment::comoving_open: return "comoving_open";
    case DomainTreatment::lab_channel: return "lab_channel";
  }
  return "?";
}

/// \brief Every parameter of the reference jellyfishbot, with the paper's values as defaults
/// (Sec. II E, II G, III B, IV C), plus the domain treatment and the discretisation knobs.
struct JellyfishbotParameters {
  // ---- the swimmer (Sec. III B) ----
  double youngs_modulus = 0.1845e6;  ///< E (Pa)
  double swimmer_length = 2.0e-3;    ///< L (m), the whole swimmer; each lappet is L/2
  double thickness = 0.065e-3;       ///< h (m)
  double density = 1.7e5;            ///< rho (kg/m^3), as printed (Sec. III B)
  // ---- the fluid (Sec. III B) ----
  double fluid_viscosity = 0.1;   ///< mu (Pa s)
  double fluid_density = 1500.0;  ///< rho_f (kg/m^3)
  // ---- the domain (Sec. II E, III D) ----
  double domain_width = 5.0e-3;        ///< W (m), full domain (the half domain is W/2 wide)
  double domain_height = 4.0e-3;       ///< H (m)
  double lateral_proximity = 1.5e-3;   ///< gap lappet tip - side wall (m); W/2 = L/2 + this
  double vertical_proximity = 1.5e-3;  ///< gap undeformed swimmer - bottom (m)
  DomainTreatment domain = DomainTreatment::lab_channel;  ///< how the domain is read (DomainTreatment; why this one: examples/calibrate/README.md)
  double channel_travel = 3.5e-3;  ///< lab_channel: how far above its start the swimmer may swim (m); 10 cycles swim about 2.2 mm
  ContactOptions contact{};        ///< lappet closure and wall contact (Swimmer's)
  // ---- discretisation of the paper (Sec. II G, II A) ----
  int beam_elements = 100;       ///< on the whole swimmer (50 per lappet)
  double time_step = 1.0e-4;     ///< dt (s)
  /// The time integrator: Newmark (newmark_gamma, newmark_beta), the paper's, or generalized-alpha
  /// (rho_infinity). presets::jellyfishbot(p) builds the Newmark swimmer; with_integrator(p, f)
  /// hands either to f.
  TimeIntegrator integrator = TimeIntegrator::newmark;
  double newmark_gamma = 1.0;    ///< Newmark gamma (paper default; first order, dissipative)
  double newmark_beta = 0.5;     ///< Newmark beta
  double rho_infinity = 0.8;     ///< generalized-alpha's spectral radius at large steps, in [0, 1]
  // ---- magnetics (Sec. II B, IV C, Eq. 8-9) ----
  double vacuum_permeability = 12.57e-7;  ///< mu0 (N/A^2), Sec. II B; B is given directly, so unused by the model
  magnetics::TrigonometricMagnetizationParameters magnetization{};  ///< Eq. 8-9, right lappet
  double actuation_frequency = 5.0;      ///< f_m (Hz), t_ref = 1/f_m
  double field_range = 20e-3;            ///< max - min of B0 over a cycle (T)
  double relaxation_fraction = 0.30;     ///< Table I S1
  double contraction_fraction = 0.483;
  double glide_fraction = 0.217;
  double field_prefactor = 1.0;          ///< k of Table II (1 for the reference fluid)
  // free stroke shape parameters, calibrated on the reference case under the paper's description
  // of the three phases (see the file comment; the run: examples/calibrate/README.md)
  double stroke_offset = -5.11e-3;      ///< mid level of B0 (T): the field swings from -15.11 to +4.89 mT
  double relaxation_easing = 2.11;      ///< a of the relaxation rise (about 2: an S-shaped rise, flat at both ends)
  double contraction_sharpness = 10.12; ///< q of the contraction fall (90 % of it in 20 % of what follows the delay)
  double glide_drift = 0.0;             ///< share of the range recovered in the glide (0: a still field)
  double contraction_delay = 0.059;     ///< share of the contraction the field holds at its peak
  // ---- reference results, for comparison only ----
  double reference_speed = 2.07e-3;        ///< c (m/s), steady state, Sec. III B
  double optimum_field_range = 30.5e-3;    ///< field range of peak speed (T), Sec. IV C
  // ---- fluid grid (not the paper's, which is not given: chosen by examples/convergence, examples/jellyfishbot/README.md) ----
  double fluid_fine_size = 0.04e-3;    ///< element size in the refinement box (m): c within 1 % of every finer grid
  double fluid_coarse_size = 0.25e-3;  ///< largest element size (m)
  double fluid_growth = 1.2;           ///< size ratio of neighbouring elements outside the box
  double refine_beyond_tip = 0.2e-3;   ///< box reaches this far past the lappet tip in x (m; rounded up to whole fine elements)
  double refine_below = 0.8e-3;        ///< box reaches this far below the swimmer (m; whole fine elements, at most to the bottom)
  double refine_above = 1.0e-3;        ///< box reaches this far above the swimmer (m; whole fine elements, at most to the top)
  // ---- coupling ----
  coupling::CouplingOptions coupling{};
  /// a_0 of the first step (SwimmerOptions::initial_acceleration): the coupled problem's for an
  /// integrator that reads it (not the paper's Newmark).
  InitialAcceleration initial_acceleration = InitialAcceleration::automatic;

  /// The largest fluid grid validate() lets through: about 2 million velocity unknowns, whose
  /// LDL^T factor already takes some 10 GB.
  static constexpr double max_fluid_unknowns = 2.0e6;

  /// \brief Reynolds number rho_f L^2 / (mu t_ref), t_ref = 1/f_m (0.3 for the reference, Sec. III B).
  [[nodiscard]] double reynolds_number() const {
    return fluid_density * swimmer_length * swimmer_length * actuation_frequency / fluid_viscosity;
  }
  [[nodiscard]] beam::BeamSection section() const { return {youngs_modulus, thickness, 1.0, density}; }
  /// \brief The swimmer's geometry, beam discretisation and time step, in `mode`.
  [[nodiscard]] SwimmerOptions swimmer_options(DomainMode mode = DomainMode::half) const {
    SwimmerOptions o;
    o.mode = mode;
    o.lappet_length = 0.5 * swimmer_length;
    o.elements_per_lappet = beam_elements / 2;
    o.section = section();
    o.time_step = time_step;
    o.frame = domain == DomainTreatment::lab_channel ? FrameMotion::lab_fixed : FrameMotion::with_body;
    o.contact = contact;
    o.initial_acceleration = initial_acceleration;
    return o;
  }
  /// \brief The fluid's density and viscosity (the Navier-Stokes or Stokes fluid's parameters).
  [[nodiscard]] fluid::TaylorHoodParameters fluid_parameters() const {
    fluid::TaylorHoodParameters fp;
    fp.density = fluid_density;
    fp.viscosity = fluid_viscosity;
    fp.convective_limit = 1.0;  // a Table II fluid too thin for the step stops with a named dt
    return fp;
  }
  [[nodiscard]] magnetics::JellyfishStrokeParameters stroke() const {
    magnetics::JellyfishStrokeParameters s;
    s.frequency = actuation_frequency;
    s.relaxation_fraction = relaxation_fraction;
    s.contraction_fraction = contraction_fraction;
    s.glide_fraction = glide_fraction;
    s.field_range = field_range;
    s.offset = stroke_offset;
    s.relaxation_easing = relaxation_easing;
    s.contraction_sharpness = contraction_sharpness;
    s.glide_drift = glide_drift;
    s.contraction_delay = contraction_delay;
    s.amplitude_prefactor = field_prefactor;
    return s;
  }
  /// \brief Sets the phase split of a Table I variant.
  void apply(StrokeVariant v) {
    const StrokeVariantData d = stroke_variant(v);
    relaxation_fraction = d.relaxation_fraction;
    contraction_fraction = d.contraction_fraction;
    glide_fraction = d.glide_fraction;
  }
  /// \brief Sets everything a Table II row chooses, at once: mu, f_m, k, and the bending
  /// stiffness EI as youngs_modulus = 12 EI / h^3 at the current thickness (the paper varies EI
  /// "by the lappet stiffness (or the thickness)", Sec. IV D; the stiffness keeps the lappets'
  /// mass and magnetic load as they are).
  void apply(const TableTwoRow& row) {
    fluid_viscosity = row.viscosity;
    actuation_frequency = row.frequency;
    field_prefactor = row.prefactor;
    youngs_modulus = 12.0 * row.bending_stiffness / (thickness * thickness * thickness);
  }

  /// \brief Throws InvalidParameter naming the first bad value and its valid range.
  void validate() const {
    section().validate();
    require_positive("jellyfishbot.swimmer_length", swimmer_length, "m");
    require_positive("jellyfishbot.fluid_viscosity", fluid_viscosity, "Pa s");
    require_positive("jellyfishbot.fluid_density", fluid_density, "kg/m^3");
    require_positive("jellyfishbot.domain_width", domain_width, "m");
    require_positive("jellyfishbot.domain_height", domain_height, "m");
    require_positive("jellyfishbot.lateral_proximity", lateral_proximity, "m");
    require_in_open_closed("jellyfishbot.vertical_proximity", vertical_proximity, 0.0, domain_height, "m");
    const double half_width = 0.5 * swimmer_length + lateral_proximity;
    if (std::abs(0.5 * domain_width - half_width) > 1e-9 * domain_width) {
      std::ostringstream os;
      os.precision(9);
      os << "jellyfishbot.domain_width = " << domain_width << " m: must be swimmer_length + 2 lateral_proximity = "
         << 2 * half_width << " m";
      throw InvalidParameter(os.str());
    }
    require_at_least("jellyfishbot.beam_elements", beam_elements, 2);
    if (beam_elements % 2 != 0)
      throw InvalidParameter("jellyfishbot.beam_elements = " + std::to_string(beam_elements) +
                             ": must be even (the same number on each lappet)");
    require_positive("jellyfishbot.time_step", time_step, "s");
    time::NewmarkParameters{newmark_gamma, newmark_beta}.validate();
    time::GeneralizedAlphaParameters{rho_infinity}.validate();
    magnetization.validate();
    stroke().validate();
    require_positive("jellyfishbot.fluid_fine_size", fluid_fine_size, "m");
    if (!(fluid_coarse_size >= fluid_fine_size)) {
      std::ostringstream os;
      os << "jellyfishbot.fluid_coarse_size = " << fluid_coarse_size << " m: must be >= fluid_fine_size = "
         << fluid_fine_size << " m";
      throw InvalidParameter(os.str());
    }
    require_in_range("jellyfishbot.fluid_growth", fluid_growth, 1.0, 10.0);
    require_non_negative("jellyfishbot.refine_beyond_tip", refine_beyond_tip, "m");
    require_positive("jellyfishbot.refine_below", refine_below, "m");  // clipped at the bottom (jellyfishbot_grid)
    require_positive("jellyfishbot.refine_above", refine_above, "m");  // and at the top
    require_positive("jellyfishbot.channel_travel", channel_travel, "m");
    {
      // a grid no machine of this kind can hold is refused before anything is built: the
      // velocity unknowns of the refinement box alone (Q2: two per node, 2n + 1 nodes a side)
      const double travel = domain == DomainTreatment::lab_channel ? channel_travel : 0.0;
      const double box_x = 0.5 * swimmer_length + refine_beyond_tip;
      const double box_y = std::min(refine_below, vertical_proximity) + refine_above + travel;
      const double unknowns = 2.0 * (2.0 * box_x / fluid_fine_size + 1.0) * (2.0 * box_y / fluid_fine_size + 1.0);
      if (!(unknowns <= max_fluid_unknowns)) {
        std::ostringstream os;
        os << "jellyfishbot.fluid_fine_size = " << fluid_fine_size << " m: the refinement box alone would hold about "
           << unknowns << " velocity unknowns (half domain), more than " << max_fluid_unknowns
           << "; the default grid has 55 318 and is converged to 1 % (examples/convergence)";
        throw InvalidParameter(os.str());
      }
    }
    contact.validate();
    coupling.validate();
  }
};

/// \brief The quick-look discretisation: 40 beam elements, dt = 0.25 ms, 0.1 mm fluid elements at
/// the swimmer (0.4 mm far from it, growth 1.3). What a case costs: examples/sweep/README.md.
inline void make_coarse(JellyfishbotParameters& p) {
  p.beam_elements = 40;
  p.time_step = 2.5e-4;
  p.fluid_fine_size = 0.1e-3;
  p.fluid_coarse_size = 0.4e-3;
  p.fluid_growth = 1.3;
}

/// \brief The paper's discretisation (Sec. II G): 100 beam elements, dt = 0.1 ms, Newmark gamma = 1,
/// beta = 1/2; the fluid grid the paper does not give is the preset's (0.04 mm at the swimmer, 0.25 mm
/// far from it, growth 1.2), within 0.1 % of a 0.032 mm grid. These are the defaults: the profile sets
/// them again over a changed p. Measured: examples/convergence/README.md.
inline void make_paper(JellyfishbotParameters& p) {
  const JellyfishbotParameters d;
  p.beam_elements = d.beam_elements;
  p.time_step = d.time_step;
  p.integrator = TimeIntegrator::newmark;
  p.newmark_gamma = d.newmark_gamma;
  p.newmark_beta = d.newmark_beta;
  p.fluid_fine_size = d.fluid_fine_size;
  p.fluid_coarse_size = d.fluid_coarse_size;
  p.fluid_growth = d.fluid_growth;
}

/// \brief The cheapest discretisation measured within 1 % of the converged speed, with finer grids
/// no farther: generalized-alpha (rho_inf = 0.8, second order) at dt = 0.2 ms, 0.05 mm fluid elements
/// at the swimmer (0.25 mm far, growth 1.2), 100 beam elements. About a third of the paper profile's
/// work. Measured: examples/convergence/README.md.
inline void make_fast(JellyfishbotParameters& p) {
  make_paper(p);
  p.integrator = TimeIntegrator::generalized_alpha;
  p.rho_infinity = 0.8;
  p.time_step = 2.0e-4;
  p.fluid_fine_size = 0.05e-3;
}

/// \brief The swimmer type presets::jellyfishbot builds with another time integrator (a
/// concepts::integrator_model such as time::GeneralizedAlpha).
template <class Integrator>
using JellyfishbotSwimmerWith = Swimmer<beam::CorotationalBeam, fluid::TaylorHoodFluid, coupling::LagrangeMultiplierCoupling,
                                        Integrator, magnetics::JellyfishStroke, magnetics::TrigonometricMagnetization>;

/// \brief The swimmer type presets::jellyfishbot builds: the paper's Newmark integrator.
using JellyfishbotSwimmer = JellyfishbotSwimmerWith<time::Newmark>;

/// \brief The node lines of the jellyfishbot's grid, in the frame of the swimmer's centre at
/// rest: x >= 0 for the half domain, mirrored exactly (x -> -x) for the full one; y from
/// -vertical_proximity to domain_height - vertical_proximity, refined toward the swimmer; the
/// lab channel reaches channel_travel higher, its refinement covering the path.
[[nodiscard]] inline fluid::RectilinearGrid jellyfishbot_grid(const JellyfishbotParameters& p, DomainMode mode) {
  p.validate();
  const double half_width = 0.5 * p.domain_width;
  const double h = p.fluid_fine_size;
  // The refinement box is a whole number of fine elements from the swimmer's axis and centre, so
  // the undeformed swimmer lies on a node line at every resolution and a grid study refines one
  // geometry (a box edge that is not a multiple of h would shift the lines against the beam from
  // one grid to the next; the speed then scatters by a few per cent instead of converging).
  const auto multiple = [h](double extent, double limit) {
    const double up = h * std::ceil(extent / h - 1e-9);
    if (up <= limit * (1 + 1e-12)) return up;
    const double down = h * std::floor(limit / h + 1e-9);
    return down > 0 ? down : limit;  // h coarser than the room there: the box fills it
  };
  fluid::GradedLineParameters gx;
  gx.lo = 0.0;
  gx.hi = half_width;
  gx.fine_lo = 0.0;
  gx.fine_hi = std::min(half_width, multiple(0.5 * p.swimmer_length + p.refine_beyond_tip, half_width));
  gx.fine_size = p.fluid_fine_size;
  gx.coarse_size = p.fluid_coarse_size;
  gx.growth = p.fluid_growth;
  std::vector<double> x_half = fluid::graded_lines(gx);
  std::vector<double> xs;
  if (mode == DomainMode::half) {
    xs = x_half;
  } else {
    for (std::size_t i = x_half.size(); i-- > 1;) xs.push_back(-x_half[i]);
    xs.insert(xs.end(), x_half.begin(), x_half.end());
  }
  fluid::GradedLineParameters gy;
  const double travel = p.domain == DomainTreatment::lab_channel ? p.channel_travel : 0.0;
  gy.lo = -p.vertical_proximity;
  gy.hi = travel + p.domain_height - p.vertical_proximity;
  gy.fine_lo = -multiple(p.refine_below, p.vertical_proximity);
  gy.fine_hi = multiple(travel + p.refine_above, gy.hi);
  gy.fine_size = p.fluid_fine_size;
  gy.coarse_size = p.fluid_coarse_size;
  gy.growth = p.fluid_growth;
  return fluid::RectilinearGrid(std::move(xs), fluid::graded_lines(gy));
}

/// \brief Boundary conditions of the paper (Sec. II E): top traction-free, side walls no-slip
/// (the channel's, at rest in the lab), the bottom as `p.domain` reads it (u = 0 or open); the
/// half domain's left side is the symmetry line.
[[nodiscard]] inline fluid::BoundaryConditions jellyfishbot_boundaries(const JellyfishbotParameters& p, DomainMode mode) {
  fluid::BoundaryConditions bc;
  bc.top = fluid::BoundaryCondition::traction_free();
  bc.right = fluid::BoundaryCondition::no_slip();
  bc.left = mode == DomainMode::half ? fluid::BoundaryCondition::symmetry() : fluid::BoundaryCondition::no_slip();
  bc.bottom = p.domain == DomainTreatment::comoving_open ? fluid::BoundaryCondition::traction_free()
                                                         : fluid::BoundaryCondition::no_slip();
  return bc;
}

/// \brief The ready jellyfishbot: corotational beam, Navier-Stokes Taylor-Hood fluid,
/// Lagrange-multiplier coupling, Newmark (gamma, beta), the jellyfish stroke (shape calibrated
/// on the reference case, see the file comment) and the Eq. 8-9 magnetization. Half domain by default.
/// The integrator given replaces Newmark (p.newmark_gamma and p.newmark_beta are then unused).
template <concepts::integrator_model Integrator>
[[nodiscard]] JellyfishbotSwimmerWith<Integrator> jellyfishbot(const JellyfishbotParameters& p, Integrator integrator,
                                                               DomainMode mode = DomainMode::half) {
  p.validate();
  const fluid::TaylorHoodParameters fp = p.fluid_parameters();
  return JellyfishbotSwimmerWith<Integrator>(
      p.swimmer_options(mode), fluid::TaylorHoodFluid(jellyfishbot_grid(p, mode), jellyfishbot_boundaries(p, mode), fp),
      coupling::LagrangeMultiplierCoupling(p.coupling), std::move(integrator), magnetics::JellyfishStroke(p.stroke()),
      magnetics::TrigonometricMagnetization(p.magnetization));
}

/// \brief The ready jellyfishbot with the Newmark integrator (p.newmark_gamma, p.newmark_beta).
/// \throws InvalidParameter when p.integrator is generalized_alpha, whose swimmer is another type:
///         build it with with_integrator(p, f) or jellyfishbot(p, time::GeneralizedAlpha(...), mode).
[[nodiscard]] inline JellyfishbotSwimmer jellyfishbot(const JellyfishbotParameters& p = {},
                                                      DomainMode mode = DomainMode::half) {
  if (p.integrator != TimeIntegrator::newmark)
    throw InvalidParameter("jellyfishbot.integrator = generalized_alpha: presets::jellyfishbot(p) builds the Newmark "
                           "swimmer; use presets::with_integrator(p, f) or jellyfishbot(p, time::GeneralizedAlpha(...))");
  return jellyfishbot(p, time::Newmark(time::NewmarkParameters{p.newmark_gamma, p.newmark_beta}), mode);
}

/// \brief f(integrator) with the integrator p names (time::Newmark or time::GeneralizedAlpha), for code
/// that runs either: with_integrator(p, [&](auto i) { auto s = jellyfishbot(p, i); ... }).
template <class F>
decltype(auto) with_integrator(const JellyfishbotParameters& p, F&& f) {
  if (p.integrator == TimeIntegrator::generalized_alpha)
    return f(time::GeneralizedAlpha(time::GeneralizedAlphaParameters{p.rho_infinity}));
  return f(time::Newmark(time::NewmarkParameters{p.newmark_gamma, p.newmark_beta}));
}

/// \brief The integrator p names, in words ("Newmark gamma = 1, beta = 0.5").
[[nodiscard]] inline std::string integrator_name(const JellyfishbotParameters& p) {
  std::ostringstream os;
  if (p.integrator == TimeIntegrator::generalized_alpha)
    os << "generalized-alpha rho_inf = " << p.rho_infinity;
  else
    os << "Newmark gamma = " << p.newmark_gamma << ", beta = " << p.newmark_beta;
  return os.str();
}

}  // namespace ephyra::presets
