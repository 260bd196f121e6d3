// ephyra::Swimmer<Beam, Fluid, Coupler, Integrator>: the composite of the four slots — a
// two-lappet magnetic beam swimmer (Pramanik, Verstappen & Onck 2023, Sec. II) immersed in a
// fluid on a grid that moves rigidly with the body, advanced by a coupled step per time level.
// Two further parameters fix the actuation's types: Field (default magnetics::AnyField, which
// takes any waveform) and Magnetization (default the paper's Eq. 8 trigonometric profile).
//
// Geometry. The swimmer is a straight strip of two lappets of length L/2 each, its body (the
// centre node) at the lab origin of the beam's reference configuration.
//   * Half domain (DomainMode::half): one lappet, the right one, nodes 0 (centre, s_bar = 0)
//     ... n (tip, s_bar = 1) along +x. The fluid grid's left side is the symmetry line x = 0;
//     the centre node has beam::Support::symmetry (moves only vertically, zero slope).
//   * Full domain (DomainMode::full): both lappets, nodes 0 (left tip) ... n (centre) ... 2n
//     (right tip); the centre node is free; the left lappet carries the mirrored magnetization
//     (magnetics/magnetization.hpp: the left lappet's tangent points away from the centre, so
//     its material angle is the beam's angle + pi).
// The load is the magnetic body couple per unit reference length m = A (M(s_bar) x B(t))_z
// (paper Eq. 3 with the couple on the rotation, where the paper's text has it on the axial
// displacement), A = b h.
//
// Frame. The grid translates rigidly with the body: over step n -> n+1
// the frame velocity is the centre node's velocity AT LEVEL n (explicit). This is a choice:
// with w known before the step the fluid operator stays the constant, factorised one (an
// implicit w = v_c,{n+1} would make the convective term, hence the step, depend on the
// unknown). The unknowns stay lab-frame velocities; the grid origin drifts from the centre by
// sum dt (v_n - d x_c/dt), which for the paper's Newmark (gamma = 1, beta = 1/2) telescopes to
// dt (v_0 - v_N) / 2 (bounded, a fraction of dt |v|).
//
// Collocation (coupling/point_coupling.hpp): by default the solved points are spaced evenly in
// arc length along each lappet, SwimmerOptions::points_per_fluid_element (2) of them per width
// of the finest fluid element the undeformed beam crosses, from one spacing beyond the centre to
// the tip; a point between two beam nodes moves with their linear interpolation. The count thus
// follows the fluid grid alone, so refining the beam does not change the constraint (and a grid
// study sees one ratio of points to elements throughout). A collocation_stride k > 0 instead
// collocates every k-th beam node. The centre node is not collocated by default: on the half
// domain's symmetry line its x-row of the interpolation vanishes (u_x = 0 is imposed there)
// and would make the Schur complement singular; the full domain leaves it out too by default
// (SwimmerOptions::collocate_centre) so that both modes discretise the same problem.
//
// Time: t_n = t0 + n dt, never accumulated; integrate(...) calls each
// observer obs(const Swimmer&, t) at the initial level (once, before the first step) and
// after every step. On any exception the observers that are concepts::flushable_observer are
// flushed, then the exception propagates (a Newton failure is the coupler's SolverFailure: time, step, residual).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <ostream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <functional>
#include <type_traits>
#include <utility>
#include <vector>

#include "ephyra/base/beam_loads.hpp"
#include "ephyra/base/beam_section.hpp"
#include "ephyra/base/boundary_kind.hpp"
#include "ephyra/base/immersed_points.hpp"
#include "ephyra/beam/structure.hpp"
#include "ephyra/concepts/beam.hpp"
#include "ephyra/concepts/checkpoint.hpp"
#include "ephyra/concepts/coupler.hpp"
#include "ephyra/concepts/fluid.hpp"
#include "ephyra/concepts/integrator.hpp"
#include "ephyra/concepts/magnetics.hpp"
#include "ephyra/concepts/observer.hpp"
#include "ephyra/errors.hpp"
#include "ephyra/fluid/transfer.hpp"
#include "ephyra/magnetics/body_couple.hpp"
#include "ephyra/magnetics/field.hpp"
#include "ephyra/magnetics/magnetization.hpp"
#include "ephyra/time/newmark.hpp"
#include "ephyra/types.hpp"

namespace ephyra {

/// \brief Whether the fluid holds one lappet and a symmetry line, or the whole swimmer.
enum class DomainMode { half, full };

/// \brief How the fluid's grid moves: rigidly with the swimmer's body (a co-moving frame whose
/// sides travel with the swimmer), or not at all (a channel at rest in the lab that the swimmer
/// swims through).
enum class FrameMotion { with_body, lab_fixed };

/// \brief Where the first step's a_0 comes from (the beam's acceleration and the fluid's du/dt
/// at t0; the swimmer starts at rest).
enum class InitialAcceleration {
  /// `coupled` when the integrator's step reads a_n (trapezoidal Newmark, generalized-alpha) and
  /// the slots can be set to an initial level, otherwise `zero`. The paper's Newmark (gamma = 1,
  /// beta = 1/2) reads no a_n: its run is the same either way.
  automatic,
  /// a_0 = 0: consistent only when the load at t0 vanishes (a field with B0(t0) = 0); otherwise a
  /// second-order integrator runs at first order from t0.
  zero,
  /// a_0 of the coupled problem at t0, added mass of the fluid included: the accelerations at the
  /// end of one first-order (Newmark gamma = 1, beta = 1/2) step of dt / 1000 from the initial
  /// level, which differ from a_0 by O(dt / 1000); then the state goes back to the initial level.
  /// It costs one more factorisation of the fluid's step operator. Needs checkpointable slots
  /// (concepts::checkpointable) and a concepts::initial_state_fluid.
  coupled
};

/// \brief Lappet closure and wall contact (beam/contact.hpp): the lappets may close on each other
/// and meet a wall; a smoothed penalty holds them apart instead of letting the run crash.
struct ContactOptions {
  bool enabled = true;
  /// The lappets touch when a node comes within this many thicknesses h of the symmetry line
  /// (the half domain) or of the body's axis (the full domain): 0.5, the two lappets' surfaces meet.
  double closure_gap_thickness = 0.5;
  /// Nodes within this many thicknesses (reference arc length) of the centre take no closure
  /// contact: they are joined to the body there, not folded onto the other lappet.
  double exclusion_thickness = 2.0;
  /// Penalty stiffness k (N/m^2 per node and unit depth); 0 = 1000 EI / (L^2 h), L a lappet's
  /// length: a tip force of the size of the magnetic load then penetrates about h / 50.
  double stiffness = 0.0;
  /// The penalty ramps up over this many thicknesses of penetration (a C1 contact law).
  double smoothing_thickness = 0.05;

  void validate() const {
    require_in_open_closed("swimmer.contact.closure_gap_thickness", closure_gap_thickness, 0.0, 10.0);
    require_non_negative("swimmer.contact.exclusion_thickness", exclusion_thickness);
    require_non_negative("swimmer.contact.stiffness", stiffness, "N/m^2");
    require_in_open_closed("swimmer.contact.smoothing_thickness", smoothing_thickness, 0.0, 1.0);
  }
};

/// \brief Geometry, discretisation and time stepping of a Swimmer. Defaults: the paper's
/// reference jellyfishbot (Sec. III B, II G): L/2 = 1 mm, 50 elements per lappet, dt = 0.1 ms.
struct SwimmerOptions {
  DomainMode mode = DomainMode::half;
  double lappet_length = 1.0e-3;  ///< L/2 (m): each lappet; the swimmer is 2 lappets long
  int elements_per_lappet = 50;   ///< beam elements per lappet (the paper: 100 on the whole swimmer)
  beam::BeamSection section{};    ///< E, h, depth, rho (Sec. III B)
  double time_step = 1.0e-4;      ///< dt (s), Sec. II G
  double start_time = 0.0;        ///< t0 (s)
  /// Collocate every stride-th beam node; 0 = even spacing by points_per_fluid_element.
  int collocation_stride = 0;
  /// Evenly spaced points per finest fluid element width at the beam (collocation_stride = 0).
  double points_per_fluid_element = 2.0;
  /// Full domain only: also collocate the centre node (off by default, see the file comment).
  bool collocate_centre = false;
  /// The beam must stay at least this many fluid elements away from every non-symmetry side of a
  /// gridded fluid: checked at construction (InvalidParameter) and after every step
  /// (SolverFailure); with contact on, a wall (a side with a prescribed velocity) holds the beam
  /// off half an element beyond that distance.
  int wall_clearance_elements = 2;
  FrameMotion frame = FrameMotion::with_body;
  InitialAcceleration initial_acceleration = InitialAcceleration::automatic;
  ContactOptions contact{};

  void validate() const {
    require_positive("swimmer.lappet_length", lappet_length, "m");
    require_at_least("swimmer.elements_per_lappet", elements_per_lappet, 1);
    section.validate();
    require_positive("swimmer.time_step", time_step, "s");
    require_finite("swimmer.start_time", start_time, "s");
    require_at_least("swimmer.collocation_stride", collocation_stride, 0);
    require_in_range("swimmer.points_per_fluid_element", points_per_fluid_element, 0.25, 8.0);
    require_at_least("swimmer.wall_clearance_elements", wall_clearance_elements, 0);
    contact.validate();
    if (mode == DomainMode::half && collocate_centre)
      throw InvalidParameter(
          "swimmer.collocate_centre = true: must be false in the half domain (the centre node lies on the "
          "symmetry line, where u_x = 0 is already imposed and its collocation row would be singular)");
  }
};

namespace detail {

/// Stand-in structure type when the Beam slot does not model concepts::beam_model (keeps the
/// static_assert of Swimmer the first and only error).
struct InvalidBeamStructure {};

template <class Beam, bool = concepts::beam_model<Beam>>
struct StructureFor {
  using type = InvalidBeamStructure;
};
template <class Beam>
struct StructureFor<Beam, true> {
  using type = beam::BeamStructure<Beam>;
};

/// Whether the coupler can be checked at all: only once the other slots are valid, so that a
/// broken Beam, Fluid or Integrator is reported by its own concept and not again as a coupler
/// that cannot drive it.
template <class Beam, class Fluid, class Coupler, class Integrator>
constexpr bool coupler_fits() {
  if constexpr (concepts::beam_model<Beam> && concepts::fluid_model<Fluid> && concepts::integrator_model<Integrator>) {
    return concepts::coupler_model<Coupler, Fluid, beam::BeamStructure<Beam>, Integrator>;
  } else {
    return true;
  }
}

/// The magnetic couple per unit reference length on the swimmer's beam (t, s, theta):
/// m = A (M(s_bar) x B(t))_z, dm/dtheta = -A M.B (magnetics/body_couple.hpp). Holds copies of
/// the field and the profiles (the beam stores it in a std::function; no pointer to a Swimmer).
template <class Field, class Magnetization>
struct SwimmerMagneticCouple {
  Field field;
  Magnetization right;
  Magnetization left;
  double area = 0;           // m^2
  double lappet_length = 0;  // m
  bool full = false;         // full domain: s from the left tip, centre at s = lappet_length

  beam::DistributedCouple operator()(double t, double s, double theta) const {
    const Vector2 b = field.field(t);
    magnetics::BodyCouple n;
    if (!full) {
      n = magnetics::body_couple(right.at(std::clamp(s / lappet_length, 0.0, 1.0)), theta, b);
    } else if (s >= lappet_length) {
      n = magnetics::body_couple(right.at(std::clamp((s - lappet_length) / lappet_length, 0.0, 1.0)), theta, b);
    } else {
      // the left lappet's material tangent points away from the centre (-x at rest): angle theta + pi
      n = magnetics::body_couple(left.at(std::clamp((lappet_length - s) / lappet_length, 0.0, 1.0)),
                                 theta + std::numbers::pi, b);
    }
    return {area * n.couple, area * n.stiffness};
  }
};

/// The left lappet's profile: the mirror image of the right one's (full domain). A profile that
/// is not mirrorable serves the half domain only.
template <class Magnetization>
Magnetization left_lappet_profile(const Magnetization& right, bool full) {
  if constexpr (concepts::mirrorable_magnetization<Magnetization>) {
    return full ? Magnetization(right.mirrored()) : right;
  } else {
    if (full)
      throw InvalidParameter(
          "swimmer.mode = full: the Magnetization must model concepts::mirrorable_magnetization (mirrored(), "
          "the left lappet's profile); this one serves the half domain only");
    return right;
  }
}

/// The coupler's diagnostics type, or a placeholder while the Coupler slot is broken (its
/// static_assert is then the error that is reported).
template <class Coupler>
struct DiagnosticsOf {
  struct Missing {};
  using type = Missing;
};
template <class Coupler>
  requires requires { typename Coupler::diagnostics_type; }
struct DiagnosticsOf<Coupler> {
  using type = typename Coupler::diagnostics_type;
};

template <class Observer>
void flush_observer(Observer& obs) {
  if constexpr (concepts::flushable_observer<Observer>) obs.flush();
}

// On the way out of a failed run: flush what can be flushed, but never replace the error that
// stopped the run with one of the flush (a full disk fails both, and the first is the cause).
template <class Observer>
void flush_observer_after_error(Observer& obs) noexcept {
  if constexpr (concepts::flushable_observer<Observer>) {
    try {
      obs.flush();
    } catch (...) {  // NOLINT(bugprone-empty-catch): the run's own error is already in flight
    }
  }
}

}  // namespace detail

/// \brief A two-lappet magnetic beam swimmer in a co-moving fluid: the four slots composed.
///
/// \tparam Beam          element formulation (concepts::beam_model), e.g. beam::CorotationalBeam
/// \tparam Fluid         concepts::fluid_model, e.g. fluid::TaylorHoodFluid
/// \tparam Coupler       concepts::coupler_model for the three others, e.g. coupling::LagrangeMultiplierCoupling
/// \tparam Integrator    concepts::integrator_model, e.g. time::Newmark
/// \tparam Field         the field waveform B0(t) (concepts::field_waveform); the default takes any
/// \tparam Magnetization the right lappet's profile (concepts::magnetization_profile; mirrorable
///                       for the full domain)
///
/// Every slot is held by value; a Swimmer is copyable and movable when its slots are, and a
/// copy continues bit-identically to the original.
template <class Beam, class Fluid, class Coupler, class Integrator, class Field = magnetics::AnyField,
          class Magnetization = magnetics::TrigonometricMagnetization>
class Swimmer {
  static_assert(concepts::beam_model<Beam>,
                "Swimmer slot 1 (Beam) must model ephyra::concepts::beam_model: element_state, element_vector (6), "
                "element_matrix (6x6), make_state(X1, X2, section), add_internal_force, add_tangent, add_mass, "
                "strain_energy, add_distributed_couple, add_distributed_force, commit (see concepts/beam.hpp)");
  static_assert(concepts::fluid_model<Fluid>,
                "Swimmer slot 2 (Fluid) must model ephyra::concepts::fluid_model: setup(integrator, dt), "
                "set_frame_velocity/set_frame_offset and their getters, time(), contains(point), "
                "interpolate_velocity(point), movable (see concepts/fluid.hpp)");
  static_assert(concepts::integrator_model<Integrator>,
                "Swimmer slot 4 (Integrator) must model ephyra::concepts::integrator_model: weights(dt), "
                "predict_second_order, predict_first_order, copyable (see concepts/integrator.hpp)");
  static_assert(detail::coupler_fits<Beam, Fluid, Coupler, Integrator>(),
                "Swimmer slot 3 (Coupler) must model ephyra::concepts::coupler_model for this Fluid, "
                "beam::BeamStructure<Beam> and Integrator: step(fluid, structure, integrator, points, t, dt), "
                "diagnostics() with .iterations, force_on_body(points, group), the type diagnostics_type, movable "
                "(see concepts/coupler.hpp)");
  static_assert(concepts::field_waveform<Field>,
                "Swimmer's Field must model ephyra::concepts::field_waveform: field(t) -> Vector2, copyable");
  static_assert(concepts::magnetization_profile<Magnetization>,
                "Swimmer's Magnetization must model ephyra::concepts::magnetization_profile: at(s_bar) -> "
                "magnetics::MaterialMagnetization, copyable");

 public:
  using beam_type = Beam;
  using structure_type = typename detail::StructureFor<Beam>::type;
  using fluid_type = Fluid;
  using coupler_type = Coupler;
  using integrator_type = Integrator;
  using field_type = Field;
  using magnetization_type = Magnetization;
  using diagnostics_type = typename detail::DiagnosticsOf<Coupler>::type;

  /// \brief Builds the beam from `options` (straight, at rest, centre at the lab origin), the
  /// collocation points and the magnetic load, checks the placement in the fluid and sets the
  /// fluid up (assembly and factorisation of its step operator, once).
  /// \throws InvalidParameter for bad options, a beam outside the fluid, a beam within
  ///         options.wall_clearance_elements fluid elements of a non-symmetry side (a
  ///         concepts::gridded_fluid), a half domain whose grid does not start at the symmetry
  ///         axis x = 0 with a symmetry side there, or a full domain with a magnetization that
  ///         is not mirrorable.
  Swimmer(const SwimmerOptions& options, Fluid fluid, Coupler coupler, Integrator integrator, Field field,
          Magnetization magnetization, Beam element = Beam{})
      : m_options((options.validate(), options)),
        m_beam(make_beam(options, std::move(element))),
        m_fluid(std::move(fluid)),
        m_coupler(std::move(coupler)),
        m_integrator(std::move(integrator)),
        m_field(std::move(field)),
        m_magnetization(std::move(magnetization)) {
    const Eigen::Index n = m_options.elements_per_lappet;
    if (m_options.mode == DomainMode::half) {
      m_centre = 0;
      m_right_tip = n;
      m_left_tip = n;
      m_beam.set_support(m_centre, beam::Support::symmetry);
    } else {
      m_centre = n;
      m_right_tip = 2 * n;
      m_left_tip = 0;
    }
    const bool full = m_options.mode == DomainMode::full;
    Magnetization left = detail::left_lappet_profile(m_magnetization, full);
    check_placement();
    m_stride = m_options.collocation_stride;
    if (m_stride == 0) m_points_per_lappet = automatic_points_per_lappet();
    build_points();
    build_contacts();
    m_beam.set_distributed_couple(detail::SwimmerMagneticCouple<Field, Magnetization>{
        m_field, m_magnetization, std::move(left), m_options.section.area(), m_options.lappet_length, full});
    m_beam.set_time(m_options.start_time);
    // a_0 = 0 unless the start is coupled (InitialAcceleration): with the paper's Newmark (gamma = 1,
    // beta = 1/2) a_0 enters neither v_1 nor d_1; a vacuum value M^-1 (f_ext - f_int) would ignore
    // the fluid's added mass.
    if (starts_coupled()) set_coupled_initial_acceleration();
    m_fluid.setup(m_integrator, m_options.time_step);
  }

  /// \brief Whether the first step started from the coupled a_0 (InitialAcceleration) rather than 0.
  [[nodiscard]] bool started_coupled() const { return m_started_coupled; }

  // ---- the time loop ---------------------------------------------------------------------

  /// \brief One coupled step t_n -> t_n + dt (frame velocity = centre velocity at level n).
  /// \throws SolverFailure (the coupler's: time t_{n+1}, step, residual) when Newton fails.
  /// \throws SolverFailure also when the beam leaves the fluid, comes closer to a side of a
  ///         gridded fluid than options.wall_clearance_elements, or a lappet crosses the
  ///         symmetry line (half domain) or the body's axis (full domain): time, step, and the
  ///         residual NaN.
  const diagnostics_type& step() {
    const double t_n = time();
    const std::size_t next = m_step + 1;
    const double t_new = m_options.start_time + static_cast<double>(next) * m_options.time_step;
    Vector2 w = Vector2::Zero();
    if (m_options.frame == FrameMotion::with_body) {
      w = m_beam.node_velocity(m_centre);
      if (m_options.mode == DomainMode::half) w.x() = 0.0;  // the symmetry line does not move sideways
    }
    m_fluid.set_frame_velocity(w);
    move_contacts(w);
    const diagnostics_type* d = nullptr;
    try {
      d = &m_coupler.step(m_fluid, m_beam, m_integrator, m_points, t_n, m_options.time_step);
    } catch (const OutsideDomain& e) {
      throw SolverFailure(std::string("swimmer: the beam left the fluid during the step (") + e.what() + ")", t_new,
                          next, std::numeric_limits<double>::quiet_NaN());
    }
    ++m_step;
    m_last_iterations = static_cast<int>(d->iterations);
    check_geometry(t_new);
    record_contact();
    return *d;
  }

  /// \brief Takes n_steps steps; observers obs(const Swimmer&, t) see the initial level (if no
  /// step was taken yet) and every new level. Observers that are concepts::flushable_observer
  /// are flushed at the end and before an exception leaves (a flush that fails then is dropped:
  /// the exception that leaves is the one that stopped the run).
  template <class... Observers>
  void integrate(std::size_t n_steps, Observers&&... observers) {
    try {
      if (m_step == 0) (observers(std::as_const(*this), time()), ...);
      for (std::size_t k = 0; k < n_steps; ++k) {
        step();
        (observers(std::as_const(*this), time()), ...);
      }
    } catch (...) {
      (detail::flush_observer_after_error(observers), ...);
      throw;
    }
    (detail::flush_observer(observers), ...);
  }

  /// \brief Steps until t_n >= t_end (to within 1e-9 dt): n = ceil((t_end - t0)/dt - 1e-9) - steps taken.
  template <class... Observers>
  void integrate_until(double t_end, Observers&&... observers) {
    require_finite("swimmer.t_end", t_end, "s");
    const double target = std::ceil((t_end - m_options.start_time) / m_options.time_step - 1e-9);
    const std::size_t total = target > 0 ? static_cast<std::size_t>(target) : 0;
    integrate(total > m_step ? total - m_step : 0, std::forward<Observers>(observers)...);
  }

  /// \brief Steps per period of a concepts::periodic_field (e.g. JellyfishStroke), rounded.
  /// \throws InvalidParameter if the field's period is not > 0 (an AnyField wrapping a
  ///         waveform that has none).
  [[nodiscard]] std::size_t steps_per_cycle() const
    requires concepts::periodic_field<Field>
  {
    const double period = m_field.period();
    require_positive("swimmer.field.period", period, "s");
    return static_cast<std::size_t>(std::llround(period / m_options.time_step));
  }

  // ---- checkpoint and restart ----------------------------------------------------------------

  /// \brief Writes the state the next steps depend on (beam, fluid, coupler, the step count,
  /// the contact record) after a few numbers of the configuration that a restart must share
  /// (time step, start time, nodes, points, fluid unknowns). Needs checkpointable slots.
  void write_checkpoint(std::ostream& os) const
    requires concepts::checkpointable<structure_type> && concepts::checkpointable<Fluid> &&
             concepts::checkpointable<Coupler>
  {
    io::StateWriter w(os);
    write_configuration(w);
    w.write("swimmer.steps", static_cast<std::uint64_t>(m_step));
    w.write("swimmer.last_iterations", static_cast<std::uint64_t>(m_last_iterations));
    w.write("swimmer.closed", m_contact.closure);
    w.write("swimmer.wall_contact", m_contact.wall);
    w.write("swimmer.max_penetration", m_contact.max_penetration);
    w.write("swimmer.closures", static_cast<std::uint64_t>(m_closures));
    w.write("swimmer.closed_duration", m_closed_duration);
    m_beam.write_state(w);
    m_fluid.write_state(w);
    m_coupler.write_state(w);
  }

  /// \brief Restores a write_checkpoint into this swimmer, which must have been built with the
  /// same configuration; the next step is then bit for bit the one the writer would have taken.
  /// \throws io::CheckpointMismatch naming the first record that differs (another time step,
  ///         grid, beam or point count) or a truncated stream; this swimmer is then unchanged
  ///         only if the mismatch is in the configuration records, which come first.
  void read_checkpoint(std::istream& is)
    requires concepts::checkpointable<structure_type> && concepts::checkpointable<Fluid> &&
             concepts::checkpointable<Coupler>
  {
    io::StateReader r(is);
    r.require_equal("swimmer.time_step", m_options.time_step);
    r.require_equal("swimmer.start_time", m_options.start_time);
    r.require_equal("swimmer.beam_nodes", static_cast<std::uint64_t>(m_beam.node_count()));
    r.require_equal("swimmer.points", static_cast<std::uint64_t>(m_points.size()));
    r.require_equal("swimmer.mode", static_cast<std::uint64_t>(m_options.mode == DomainMode::full));
    m_step = static_cast<std::size_t>(r.read_count("swimmer.steps"));
    m_last_iterations = static_cast<int>(r.read_count("swimmer.last_iterations"));
    m_contact.closure = r.read_bool("swimmer.closed");
    m_contact.wall = r.read_bool("swimmer.wall_contact");
    m_contact.max_penetration = r.read_double("swimmer.max_penetration");
    m_closures = static_cast<std::size_t>(r.read_count("swimmer.closures"));
    m_closed_duration = r.read_double("swimmer.closed_duration");
    m_beam.read_state(r);
    m_fluid.read_state(r);
    m_coupler.read_state(r);
  }

  /// \brief Continues `other`'s run in this swimmer, typically one built with a finer fluid grid
  /// (a restart on another grid): time, beam state (d, v, a) and the contact record are copied,
  /// the fluid's velocity and its rate are interpolated onto this swimmer's grid
  /// (fluid::transfer_state), and this swimmer's coupler starts afresh. Both must have the same
  /// beam discretisation and domain mode; the time steps may differ.
  /// \throws InvalidParameter when the beams differ or a node of this grid lies outside other's.
  template <class Other>
  void continue_from(const Other& other) {
    if (other.beam().node_count() != m_beam.node_count() || other.mode() != m_options.mode) {
      std::ostringstream os;
      os << "swimmer.continue_from: the other swimmer has " << other.beam().node_count() << " beam nodes ("
         << (other.mode() == DomainMode::full ? "full" : "half") << " domain): must have " << m_beam.node_count()
         << " (" << (m_options.mode == DomainMode::full ? "full" : "half") << " domain) like this one";
      throw InvalidParameter(os.str());
    }
    fluid::transfer_state(other.fluid(), m_fluid);
    m_beam.set_configuration(other.beam().configuration());
    m_beam.set_velocity(other.beam().velocity());
    m_beam.set_acceleration(other.beam().acceleration());
    m_beam.set_time(other.time());
    m_options.start_time = other.time();
    m_step = 0;
    m_last_iterations = 0;
    m_closures = other.closure_count();
    m_closed_duration = other.closed_duration();
    m_contact = beam::ContactReport{};
    m_contact.closure = other.lappets_closed();
    m_contact.wall = other.wall_contact();
  }

  // ---- state queries -----------------------------------------------------------------------

  /// \brief t_n = t0 + n dt (s), never accumulated.
  [[nodiscard]] double time() const { return m_options.start_time + static_cast<double>(m_step) * m_options.time_step; }
  [[nodiscard]] std::size_t step_count() const { return m_step; }
  [[nodiscard]] double time_step() const { return m_options.time_step; }
  [[nodiscard]] DomainMode mode() const { return m_options.mode; }
  [[nodiscard]] const SwimmerOptions& options() const { return m_options; }
  /// \brief The field B(t_n) (T).
  [[nodiscard]] Vector2 magnetic_field() const { return m_field.field(time()); }
  /// \brief Body (centre node) position and velocity, lab frame.
  [[nodiscard]] Vector2 body_position() const { return m_beam.node_position(m_centre); }
  [[nodiscard]] Vector2 body_velocity() const { return m_beam.node_velocity(m_centre); }
  /// \brief The magnetic body couple per unit reference length on beam node i at t_n (N m/m):
  /// the beam's distributed couple m = A (M x B)_z at the node's reference arc length and
  /// material angle (its rotation: the reference beam lies along +x); 0 once the beam's loads
  /// were cleared.
  [[nodiscard]] double magnetic_couple(Eigen::Index node) const {
    const auto& m = m_beam.distributed_couple();
    return m ? m(time(), m_beam.reference_arc_length(node), m_beam.node_rotation(node)).couple : 0.0;
  }
  /// \brief Right lappet tip, lab frame.
  [[nodiscard]] Vector2 tip_position() const { return m_beam.node_position(m_right_tip); }
  /// \brief Left lappet tip (the full domain's node 0; the mirror image of the right tip in the half domain).
  [[nodiscard]] Vector2 left_tip_position() const {
    if (m_options.mode == DomainMode::full) return m_beam.node_position(m_left_tip);
    const Vector2 c = body_position(), r = tip_position();
    return {2.0 * c.x() - r.x(), r.y()};
  }
  /// \brief Right tip relative to the body (the body frame translates with the centre node).
  [[nodiscard]] Vector2 tip_in_body_frame() const { return tip_position() - body_position(); }
  /// \brief Distance of the right tip from the swimmer's vertical axis through the centre (m).
  [[nodiscard]] double tip_axis_distance() const { return std::abs(tip_position().x() - body_position().x()); }
  /// \brief Whether the lappets touch now (a node presses on the symmetry line or the body's
  /// axis: the paper's "self-locking"), whether the beam presses on a wall.
  [[nodiscard]] bool lappets_closed() const { return m_contact.closure; }
  [[nodiscard]] bool wall_contact() const { return m_contact.wall; }
  /// \brief How often the lappets have closed since the start, and for how long in all (s).
  [[nodiscard]] std::size_t closure_count() const { return m_closures; }
  [[nodiscard]] double closed_duration() const { return m_closed_duration; }
  /// \brief Newton iterations of the last step (0 before the first).
  [[nodiscard]] int last_iterations() const { return m_last_iterations; }
  [[nodiscard]] Eigen::Index centre_node() const { return m_centre; }
  [[nodiscard]] Eigen::Index tip_node() const { return m_right_tip; }
  [[nodiscard]] Eigen::Index left_tip_node() const { return m_left_tip; }
  /// \brief The node stride of the collocation points, or 0 when they are evenly spaced.
  [[nodiscard]] Eigen::Index collocation_stride() const { return m_stride; }
  /// \brief Collocation points on each lappet.
  [[nodiscard]] Eigen::Index points_per_lappet() const {
    return m_stride == 0 ? m_points_per_lappet : (m_options.elements_per_lappet + m_stride - 1) / m_stride;
  }
  /// \brief Lab position of immersed point i (the interpolation of its two beam nodes).
  [[nodiscard]] Vector2 point_position(std::size_t i) const { return coupling::point_position(m_beam, m_points.point(i)); }
  /// \brief Lab velocity of immersed point i (the interpolation of its two beam nodes).
  [[nodiscard]] Vector2 point_velocity(std::size_t i) const { return coupling::point_velocity(m_beam, m_points.point(i)); }

  // ---- components --------------------------------------------------------------------------
  [[nodiscard]] const structure_type& beam() const { return m_beam; }
  [[nodiscard]] const Fluid& fluid() const { return m_fluid; }
  [[nodiscard]] const Coupler& coupler() const { return m_coupler; }
  [[nodiscard]] const Integrator& integrator() const { return m_integrator; }
  [[nodiscard]] const Field& field() const { return m_field; }
  [[nodiscard]] const Magnetization& magnetization() const { return m_magnetization; }
  [[nodiscard]] const coupling::ImmersedPointSet& points() const { return m_points; }
  /// \brief Mutable access for initial conditions and diagnostics; changing the grid or dt
  /// after construction is the caller's responsibility (call fluid().setup again).
  [[nodiscard]] structure_type& beam() { return m_beam; }
  [[nodiscard]] Fluid& fluid() { return m_fluid; }

 private:
  // ---- the start: a_0 (InitialAcceleration) ------------------------------------------------

  static constexpr bool can_start_coupled = concepts::checkpointable<structure_type> &&
                                            concepts::checkpointable<Fluid> && concepts::checkpointable<Coupler> &&
                                            concepts::initial_state_fluid<Fluid>;

  // Whether a_n enters a step of the integrator, for the beam or the fluid: probed with a unit a_n
  // at rest, through the predictors (d_hat, a_hat) and the inertia level w_m a_{n+1} + (1 - w_m) a_n.
  [[nodiscard]] bool integrator_reads_acceleration() const {
    const time::VelocityFormWeights w = m_integrator.weights(m_options.time_step);
    const Vector zero = Vector::Zero(1), one = Vector::Ones(1);
    Vector d_hat(1), a_hat(1), rate_hat(1);
    m_integrator.predict_second_order(w, zero, zero, one, d_hat, a_hat);
    m_integrator.predict_first_order(w, zero, one, rate_hat);
    const double beam_inertia = w.w_m * a_hat(0) + (1.0 - w.w_m);
    const double fluid_inertia = w.w_m * rate_hat(0) + (1.0 - w.w_m);
    return d_hat(0) != 0.0 || beam_inertia != 0.0 || fluid_inertia != 0.0;
  }

  [[nodiscard]] bool starts_coupled() const {
    switch (m_options.initial_acceleration) {
      case InitialAcceleration::zero: return false;
      case InitialAcceleration::automatic: return can_start_coupled && integrator_reads_acceleration();
      case InitialAcceleration::coupled:
        if (!can_start_coupled)
          throw InvalidParameter(
              "swimmer.initial_acceleration = coupled: needs beam, fluid and coupler that are concepts::checkpointable "
              "and a fluid that is a concepts::initial_state_fluid (use zero or automatic with these slots)");
        return true;
    }
    return false;
  }

  // The coupled a_0 (InitialAcceleration::coupled): one Newmark (1, 1/2) step of dt0 = dt / 1000 from
  // the initial level ends with a(dt0) = a_0 + O(dt0), for the beam and the fluid alike, and reads
  // no a_0 itself; the state then goes back to the initial level with these rates.
  void set_coupled_initial_acceleration() {
    if constexpr (can_start_coupled) {
      std::stringstream initial;
      {
        io::StateWriter w(initial);
        m_beam.write_state(w);
        m_fluid.write_state(w);
        m_coupler.write_state(w);
      }
      const double dt0 = 1e-3 * m_options.time_step;
      const time::Newmark first_order(time::NewmarkParameters{1.0, 0.5});
      m_fluid.setup(first_order, dt0);
      m_coupler.step(m_fluid, m_beam, first_order, m_points, time(), dt0);
      const Vector beam_rate = m_beam.acceleration();
      const Vector fluid_rate = m_fluid.velocity_rate();
      io::StateReader r(initial);
      m_beam.read_state(r);
      m_fluid.read_state(r);
      m_coupler.read_state(r);
      m_beam.set_acceleration(beam_rate);
      m_fluid.set_initial_state(m_fluid.time(), Vector(m_fluid.velocity()), fluid_rate);
      m_started_coupled = true;
    }
  }

  void write_configuration(io::StateWriter& w) const {
    w.write("swimmer.time_step", m_options.time_step);
    w.write("swimmer.start_time", m_options.start_time);
    w.write("swimmer.beam_nodes", static_cast<std::uint64_t>(m_beam.node_count()));
    w.write("swimmer.points", static_cast<std::uint64_t>(m_points.size()));
    w.write("swimmer.mode", static_cast<std::uint64_t>(m_options.mode == DomainMode::full));
  }

  static structure_type make_beam(const SwimmerOptions& o, Beam element) {
    const double half = o.lappet_length;
    if (o.mode == DomainMode::half)
      return structure_type::straight(Vector2(0, 0), Vector2(half, 0), o.elements_per_lappet, o.section,
                                      std::move(element));
    return structure_type::straight(Vector2(-half, 0), Vector2(half, 0), 2 * o.elements_per_lappet, o.section,
                                    std::move(element));
  }

  // Beam bounding box in the grid's own coordinates (lab minus frame offset).
  void beam_box(double& x0, double& x1, double& y0, double& y1) const {
    const Vector2 off = m_fluid.frame_offset();
    x0 = y0 = std::numeric_limits<double>::infinity();
    x1 = y1 = -std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < m_beam.node_count(); ++i) {
      const Vector2 p = m_beam.node_position(i) - off;
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
    }
  }

  // The first beam node outside the fluid ("node i at (x, y) m"), or "" if every node is inside.
  [[nodiscard]] std::string outside_fluid() const {
    for (Eigen::Index i = 0; i < m_beam.node_count(); ++i) {
      const Vector2 p = m_beam.node_position(i);
      if (!m_fluid.contains(p)) {
        std::ostringstream os;
        os.precision(9);
        os << "node " << i << " at (" << p.x() << ", " << p.y() << ") m";
        return os.str();
      }
    }
    return {};
  }

  // The first side of a gridded fluid the beam comes within options.wall_clearance_elements
  // elements of (symmetry sides excepted), as a sentence, or "" if it is clear of all.
  [[nodiscard]] std::string wall_clearance_violation() const
    requires concepts::gridded_fluid<Fluid>
  {
    const auto k = static_cast<std::size_t>(m_options.wall_clearance_elements);
    if (k == 0) return {};
    const auto& xs = m_fluid.grid().x_lines();
    const auto& ys = m_fluid.grid().y_lines();
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    beam_box(x0, x1, y0, y1);
    std::ostringstream os;
    os.precision(9);
    const auto near = [&](fluid::Side side, double beam_extent, double side_at, double limit) {
      os << "beam extent " << beam_extent << " m is within " << k << " fluid elements of the "
         << fluid::side_name(side) << " side at " << side_at << " m (must be beyond " << limit << " m, grid frame)";
      return os.str();
    };
    const auto wall = [&](fluid::Side side) { return m_fluid.side_kind(side) != fluid::BoundaryKind::symmetry; };
    if (wall(fluid::Side::left) && x0 < xs[k]) return near(fluid::Side::left, x0, xs.front(), xs[k]);
    if (wall(fluid::Side::right) && x1 > xs[xs.size() - 1 - k])
      return near(fluid::Side::right, x1, xs.back(), xs[xs.size() - 1 - k]);
    if (wall(fluid::Side::bottom) && y0 < ys[k]) return near(fluid::Side::bottom, y0, ys.front(), ys[k]);
    if (wall(fluid::Side::top) && y1 > ys[ys.size() - 1 - k])
      return near(fluid::Side::top, y1, ys.back(), ys[ys.size() - 1 - k]);
    return {};
  }

  void check_placement() const {
    if (const std::string out = outside_fluid(); !out.empty())
      throw InvalidParameter("swimmer.beam " + out + ": must lie inside the fluid");
    if constexpr (concepts::gridded_fluid<Fluid>) {
      const auto& xs = m_fluid.grid().x_lines();
      const auto& ys = m_fluid.grid().y_lines();
      if (m_options.mode == DomainMode::half) {
        const Vector2 off = m_fluid.frame_offset();
        const double axis = m_beam.node_position(m_centre).x() - off.x();
        if (std::abs(xs.front() - axis) > 1e-12 * (xs.back() - xs.front())) {
          std::ostringstream os;
          os.precision(9);
          os << "swimmer.half_domain: grid left side x = " << xs.front() + off.x()
             << " m: must be the symmetry axis x = " << axis + off.x() << " m (the swimmer's centre)";
          throw InvalidParameter(os.str());
        }
        if (m_fluid.side_kind(fluid::Side::left) != fluid::BoundaryKind::symmetry)
          throw InvalidParameter("swimmer.half_domain: the fluid's left side must be a symmetry boundary");
      }
      const auto k = static_cast<std::size_t>(m_options.wall_clearance_elements);
      if (k > 0 && (xs.size() <= 2 * k || ys.size() <= 2 * k)) {
        std::ostringstream os;
        os << "swimmer.wall_clearance_elements = " << k << ": the grid has " << xs.size() - 1 << " x "
           << ys.size() - 1 << " elements, too few to keep the beam " << k << " elements from every side";
        throw InvalidParameter(os.str());
      }
      if (const std::string v = wall_clearance_violation(); !v.empty())
        throw InvalidParameter("swimmer.wall_clearance: " + v);
    }
  }

  // Points per lappet for even spacing: points_per_fluid_element per width of the finest fluid
  // element (x lines) the undeformed beam crosses; without a grid to measure, every node.
  [[nodiscard]] Eigen::Index automatic_points_per_lappet() const {
    double h = std::numeric_limits<double>::infinity();
    if constexpr (concepts::gridded_fluid<Fluid>) {
      const auto& xs = m_fluid.grid().x_lines();
      double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
      beam_box(x0, x1, y0, y1);
      for (std::size_t i = 0; i + 1 < xs.size(); ++i)
        if (xs[i + 1] > x0 && xs[i] < x1) h = std::min(h, xs[i + 1] - xs[i]);
    }
    if (!std::isfinite(h)) return m_options.elements_per_lappet;
    return std::max<Eigen::Index>(
        1, static_cast<Eigen::Index>(std::llround(m_options.points_per_fluid_element * m_options.lappet_length / h)));
  }

  // ---- contact and the checks of every step ---------------------------------------------

  // The closure surfaces (the symmetry line, or the body's axis for each lappet) and, for a
  // gridded fluid, a wall surface on every side with a prescribed velocity, half an element
  // beyond the clearance distance; the penalty law from options.contact.
  void build_contacts() {
    const ContactOptions& c = m_options.contact;
    if (!c.enabled) return;
    const double h = m_options.section.thickness;
    const double element = m_options.lappet_length / static_cast<double>(m_options.elements_per_lappet);
    const Eigen::Index n = m_options.elements_per_lappet;
    const auto skip = std::min<Eigen::Index>(
        n, std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::ceil(c.exclusion_thickness * h / element - 1e-9))));
    std::vector<beam::HalfPlaneContact> contacts;
    const Vector2 centre = m_beam.node_position(m_centre);
    const double gap = c.closure_gap_thickness * h;
    contacts.push_back({centre, Vector2::UnitX(), gap, m_centre + skip, m_right_tip, beam::ContactKind::closure});
    if (m_options.mode == DomainMode::full)
      contacts.push_back({centre, -Vector2::UnitX(), gap, m_left_tip, m_centre - skip, beam::ContactKind::closure});
    if constexpr (concepts::gridded_fluid<Fluid>) {
      const auto& xs = m_fluid.grid().x_lines();
      const auto& ys = m_fluid.grid().y_lines();
      const auto k = static_cast<std::size_t>(m_options.wall_clearance_elements);
      const Eigen::Index last = m_beam.node_count() - 1;
      const auto wall = [&](fluid::Side side, Vector2 point, Vector2 normal, double clearance, double next) {
        if (m_fluid.side_kind(side) != fluid::BoundaryKind::velocity) return;
        m_wall_points.push_back(point);  // grid frame; the lab position follows the frame offset
        contacts.push_back({point, normal, clearance + 0.5 * next, 0, last, beam::ContactKind::wall});
      };
      const std::size_t nx = xs.size() - 1, ny = ys.size() - 1;
      wall(fluid::Side::left, {xs.front(), 0.0}, Vector2::UnitX(), xs[k] - xs.front(), xs[k + 1] - xs[k]);
      wall(fluid::Side::right, {xs.back(), 0.0}, -Vector2::UnitX(), xs.back() - xs[nx - k],
           xs[nx - k] - xs[nx - k - 1]);
      wall(fluid::Side::bottom, {0.0, ys.front()}, Vector2::UnitY(), ys[k] - ys.front(), ys[k + 1] - ys[k]);
      wall(fluid::Side::top, {0.0, ys.back()}, -Vector2::UnitY(), ys.back() - ys[ny - k], ys[ny - k] - ys[ny - k - 1]);
    }
    const double stiffness =
        c.stiffness > 0 ? c.stiffness
                        : 1000.0 * m_options.section.bending_stiffness() /
                              (m_options.lappet_length * m_options.lappet_length * h);
    m_beam.set_contacts(std::move(contacts), beam::ContactLaw{stiffness, c.smoothing_thickness * h});
    move_contacts(Vector2::Zero());
  }

  // The surfaces where they are at the end of the coming step: a wall with the grid, displaced
  // by dt w from the current offset; the body's axis at the centre node (full domain; explicit,
  // exact for a symmetric swimmer, whose centre does not move sideways).
  void move_contacts(const Vector2& w) {
    auto& contacts = m_beam.contacts();
    if (contacts.empty()) return;
    const Vector2 offset = m_fluid.frame_offset() + m_options.time_step * w;
    const Vector2 centre = m_beam.node_position(m_centre);
    std::size_t wall = 0;
    for (beam::HalfPlaneContact& c : contacts) {
      if (c.kind == beam::ContactKind::closure) c.point = centre;
      else c.point = m_wall_points[wall++] + offset;
    }
  }

  // After a step: inside the fluid, clear of its sides, on its own side of the symmetry line.
  void check_geometry(double t) const {
    const auto fail = [&](const std::string& what) {
      throw SolverFailure("swimmer: " + what, t, m_step, std::numeric_limits<double>::quiet_NaN());
    };
    if (const std::string out = outside_fluid(); !out.empty()) fail("beam " + out + " left the fluid");
    if constexpr (concepts::gridded_fluid<Fluid>) {
      if (const std::string v = wall_clearance_violation(); !v.empty()) fail(v);
    }
    const double axis = m_beam.node_position(m_centre).x();
    for (Eigen::Index i = 0; i < m_beam.node_count(); ++i) {
      if (i == m_centre) continue;
      const double side = i > m_centre ? 1.0 : -1.0;  // right lappet: x > axis; left: x < axis
      if (side * (m_beam.node_position(i).x() - axis) < 0) {
        std::ostringstream os;
        os.precision(9);
        os << "beam node " << i << " at x = " << m_beam.node_position(i).x() << " m crossed the "
           << (m_options.mode == DomainMode::half ? "symmetry line" : "body's axis") << " x = " << axis
           << " m (the lappets passed through each other: switch contact on, or refine the step)";
        fail(os.str());
      }
    }
  }

  void record_contact() {
    const bool was_closed = m_contact.closure;
    m_contact = m_beam.contact_report();
    if (m_contact.closure && !was_closed) ++m_closures;
    if (m_contact.closure) m_closed_duration += m_options.time_step;
  }

  // Right-lappet points as (first node offset from the centre, second offset, weight of the second).
  struct LappetPoint {
    Eigen::Index a, b;
    double xi;
  };
  [[nodiscard]] std::vector<LappetPoint> lappet_points() const {
    const Eigen::Index n = m_options.elements_per_lappet;
    std::vector<LappetPoint> out;
    if (m_stride > 0) {
      const Eigen::Index s = std::min<Eigen::Index>(m_stride, n);
      for (Eigen::Index k = s;; k += s) {
        const Eigen::Index node = std::min(k, n);
        out.push_back({node, node, 0.0});
        if (k >= n) break;
      }
      return out;
    }
    const Eigen::Index m = m_points_per_lappet;
    for (Eigen::Index k = 1; k <= m; ++k) {
      // arc position in element units; k = m is the tip exactly
      const double u = static_cast<double>(k * n) / static_cast<double>(m);
      Eigen::Index e = std::min<Eigen::Index>(n - 1, static_cast<Eigen::Index>(std::floor(u)));
      double xi = u - static_cast<double>(e);
      if (xi > 1.0 - 1e-12) {  // on node e + 1
        ++e;
        xi = 0.0;
      }
      if (xi < 1e-12) out.push_back({e, e, 0.0});
      else out.push_back({e, e + 1, xi});
    }
    return out;
  }

  void build_points() {
    const std::vector<LappetPoint> right = lappet_points();
    if (m_options.mode == DomainMode::half) {
      const std::size_t g = m_points.new_beam_group();
      for (const auto& q : right) m_points.add_beam_point(g, m_centre + q.a, m_centre + q.b, q.xi);
    } else {
      // left lappet: the mirror of the right one's points, from its tip to the centre
      const std::size_t g = m_points.new_beam_group();
      for (auto it = right.rbegin(); it != right.rend(); ++it)
        m_points.add_beam_point(g, m_centre - it->a, m_centre - it->b, it->xi);
      if (m_options.collocate_centre) m_points.add_beam_point(g, m_centre, m_centre, 0.0);
      for (const auto& q : right) m_points.add_beam_point(g, m_centre + q.a, m_centre + q.b, q.xi);
    }
  }

  SwimmerOptions m_options;
  structure_type m_beam;
  Fluid m_fluid;
  Coupler m_coupler;
  Integrator m_integrator;
  Field m_field;
  Magnetization m_magnetization;
  coupling::ImmersedPointSet m_points;
  Eigen::Index m_centre = 0, m_right_tip = 0, m_left_tip = 0, m_stride = 0, m_points_per_lappet = 0;
  std::size_t m_step = 0;
  int m_last_iterations = 0;
  std::vector<Vector2> m_wall_points;  // each wall contact's plane point in the grid frame
  beam::ContactReport m_contact{};
  std::size_t m_closures = 0;
  double m_closed_duration = 0.0;
  bool m_started_coupled = false;
};

}  // namespace ephyra
