// A beam structure: a chain of 2-node elements of any beam_model along a polyline, with
// supports, loads, a static Newton solver with load stepping, modal analysis and the
// velocity-form transient step (Chung & Hulbert 1993) that the fluid coupler drives.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCore>

#include "ephyra/beam/contact.hpp"
#include "ephyra/beam/detail/banded_ldlt.hpp"
#include "ephyra/base/beam_loads.hpp"
#include "ephyra/base/beam_section.hpp"
#include "ephyra/concepts/beam.hpp"
#include "ephyra/concepts/integrator.hpp"
#include "ephyra/errors.hpp"
#include "ephyra/io/checkpoint.hpp"
#include "ephyra/base/velocity_form.hpp"
#include "ephyra/types.hpp"

namespace ephyra::beam {

/// \brief Kinematic support of a node.
enum class Support {
  free,      ///< no constraint
  clamped,   ///< x, y and theta fixed
  symmetry,  ///< on a vertical symmetry line: x and theta fixed, y free (zero slope)
  pinned     ///< x and y fixed, theta free
};

/// \brief Outcome of BeamStructure::solve_static.
struct StaticSolution {
  int load_steps = 0;           ///< converged load increments
  int bisections = 0;           ///< increments halved after a failed Newton iteration
  int iterations = 0;           ///< Newton iterations, all increments
  int max_step_iterations = 0;  ///< most Newton iterations in one increment
  double residual = 0;          ///< final max-norm of the free residual (N or N m)
  /// Negative eigenvalues of the tangent (material + geometric + load stiffness, contacts) at
  /// the equilibrium found, from the inertia of its LDL^T (Sylvester): 0 for a stable
  /// equilibrium; >= 1 for an unstable one, e.g. the straight branch past a buckling load, to
  /// which Newton converges as readily as to the stable one.
  Eigen::Index negative_eigenvalues = 0;
  bool singular_tangent = false;  ///< the tangent is singular there (a bifurcation or limit point)
  [[nodiscard]] bool stable() const { return negative_eigenvalues == 0 && !singular_tangent; }
};

/// \brief Outcome of one transient step.
struct StepResult {
  int iterations = 0;   ///< Newton iterations (Jacobian factorisations)
  double residual = 0;  ///< final max-norm of the residual (N or N m)
};

/// \brief Natural angular frequencies (rad/s, ascending; negative = sqrt of |omega^2| of an
///        unstable mode) and mode shapes (columns, all dofs, M-normalised on free dofs).
struct ModalResult {
  Vector angular_frequencies;
  Matrix mode_shapes;
};

/// \brief A chain of beam elements of type Element along a polyline of reference nodes.
///
/// Global dofs: 3 per node, (x, y, theta) of node i at 3i, 3i+1, 3i+2 (dof_index). x, y are
/// CURRENT positions, theta the rotation of the cross-section from the reference; the
/// configuration vector d therefore starts at (X_i, Y_i, 0). Element e joins nodes e, e+1.
///
/// External loads: nodal dead forces/moments, a dead distributed force per element (N/m of
/// reference length), and one distributed couple m(t, s, theta) per unit reference length,
/// s the reference arc length from node 0 and theta the lab-frame material angle; its load
/// stiffness enters every tangent. Contacts (beam/contact.hpp): rigid half-planes that chosen
/// nodes must keep a gap from, by a smoothed penalty whose stiffness enters every tangent too.
///
/// Constrained dofs are eliminated symmetrically: their rows and columns of every tangent or
/// Jacobian are replaced by those of the identity; the static residual there is zero, the
/// transient residual is the velocity itself (prescribed velocity 0), so a Newton update
/// drives it to zero in one iteration.
///
/// A transient step as a coupler drives it (do_step is exactly this loop):
///
///     s.begin_step(integrator, integrator.weights(dt), t_n);   // predictors d_hat, a_hat
///     v = s.velocity();                                        // guess
///     loop: s.evaluate(v, r);        // r(v); J = w_m c_a M + w_f c_d (K_t + K_load) kept inside
///           (add the fluid's nodal forces into r at free dofs, its terms into the system)
///           test max|r| against tol * s.residual_scale() and s.residual_floor()
///           s.factorize_jacobian(); s.solve_jacobian(r); v -= r;   (or the sparse copy of J)
///     s.commit_step(v);              // d, v, a of t_n + dt; elements commit
///
/// Node i's current position and velocity are node_position(i), node_velocity(i); during a
/// step the position at the guess v is d_hat + c_d v (predicted_configuration()). Nothing in
/// evaluate/factorize/solve/commit allocates once the residual vector is sized.
template <concepts::beam_model Element>
class BeamStructure {
 public:
  using element_type = Element;
  using element_state_type = typename Element::element_state;
  using element_vector = typename Element::element_vector;
  using element_matrix = typename Element::element_matrix;
  /// Distributed couple per unit reference length, (t, s, theta) -> {m, dm/dtheta}.
  using couple_function = std::function<DistributedCouple(double, double, double)>;

  static constexpr Eigen::Index dofs_per_node = 3;
  static constexpr Eigen::Index bandwidth = 5;

  /// \brief Chain through the reference nodes (at least 2, consecutive nodes distinct).
  BeamStructure(const std::vector<Vector2>& reference_nodes, const BeamSection& section,
                Element element = Element{})
      : m_element(std::move(element)), m_section(section) {
    section.validate();
    require_at_least("beam_structure.node_count", static_cast<long long>(reference_nodes.size()), 2);
    for (const Vector2& X : reference_nodes) {
      require_finite("beam_structure.node.x", X.x(), "m");
      require_finite("beam_structure.node.y", X.y(), "m");
    }
    const auto n = static_cast<Eigen::Index>(reference_nodes.size());
    m_reference = reference_nodes;
    m_arc_length.assign(reference_nodes.size(), 0.0);
    m_states.reserve(reference_nodes.size() - 1);
    for (Eigen::Index e = 0; e + 1 < n; ++e) {
      const double length = (reference_nodes[e + 1] - reference_nodes[e]).norm();
      require_positive("beam_structure.element_length", length, "m");
      m_min_element_length = (e == 0) ? length : std::min(m_min_element_length, length);
      m_arc_length[e + 1] = m_arc_length[e] + length;
      m_states.push_back(m_element.make_state(reference_nodes[e], reference_nodes[e + 1], section));
    }
    m_support.assign(reference_nodes.size(), Support::free);
    m_constrained.assign(static_cast<std::size_t>(dofs_per_node * n), 0);
    m_distributed_force.assign(m_states.size(), Vector2::Zero());
    m_element_mass.assign(m_states.size(), element_matrix::Zero());
    const Eigen::Index ndof = dofs_per_node * n;
    m_state.resize(ndof);
    for (Eigen::Index i = 0; i < n; ++i) m_state.d.segment<2>(3 * i) = reference_nodes[i];
    m_nodal_load.setZero(ndof);
    for (Vector* w : {&m_d_hat, &m_a_hat, &m_d_new, &m_d_eval, &m_a_eval, &m_f_int, &m_f_ext,
                      &m_inertia, &m_work, &m_correction, &m_v_iterate, &m_d_start})
      w->setZero(ndof);
    m_jacobian.resize(ndof, bandwidth);
    m_factor.resize(ndof, bandwidth);
  }

  /// \brief Straight beam of `elements` equal elements from `start` to `end`.
  [[nodiscard]] static BeamStructure straight(const Vector2& start, const Vector2& end, int elements,
                                              const BeamSection& section, Element element = Element{}) {
    require_at_least("beam_structure.elements", elements, 1);
    require_positive("beam_structure.length", (end - start).norm(), "m");
    std::vector<Vector2> nodes(static_cast<std::size_t>(elements) + 1);
    for (int i = 0; i <= elements; ++i) nodes[i] = start + (end - start) * (double(i) / elements);
    return BeamStructure(nodes, section, std::move(element));
  }

  // ---- sizes, indices, geometry -------------------------------------------------------
  [[nodiscard]] Eigen::Index node_count() const { return static_cast<Eigen::Index>(m_reference.size()); }
  [[nodiscard]] Eigen::Index element_count() const { return static_cast<Eigen::Index>(m_states.size()); }
  [[nodiscard]] Eigen::Index dof_count() const { return dofs_per_node * node_count(); }
  /// \brief Global index of component c of node i: 3 i + c.
  [[nodiscard]] static constexpr Eigen::Index dof_index(Eigen::Index node, NodalDof c) {
    return dofs_per_node * node + static_cast<Eigen::Index>(c);
  }
  [[nodiscard]] const Vector2& reference_position(Eigen::Index node) const { return m_reference[check_node(node)]; }
  /// \brief Reference arc length of a node from node 0 (m).
  [[nodiscard]] double reference_arc_length(Eigen::Index node) const { return m_arc_length[check_node(node)]; }
  /// \brief Total reference length (m).
  [[nodiscard]] double reference_length() const { return m_arc_length.back(); }
  [[nodiscard]] const BeamSection& section() const { return m_section; }
  [[nodiscard]] const Element& element() const { return m_element; }
  [[nodiscard]] const element_state_type& state(Eigen::Index e) const { return m_states[e]; }

  // ---- current state ----------------------------------------------------------------------
  [[nodiscard]] Vector2 node_position(Eigen::Index node) const { return m_state.d.segment<2>(3 * check_node(node)); }
  [[nodiscard]] double node_rotation(Eigen::Index node) const { return m_state.d(3 * check_node(node) + 2); }
  [[nodiscard]] Vector2 node_velocity(Eigen::Index node) const { return m_state.v.segment<2>(3 * check_node(node)); }
  [[nodiscard]] double node_angular_velocity(Eigen::Index node) const { return m_state.v(3 * check_node(node) + 2); }
  /// \brief Configuration d (positions and rotations), velocity v, acceleration a (all dofs).
  [[nodiscard]] const Vector& configuration() const { return m_state.d; }
  [[nodiscard]] const Vector& velocity() const { return m_state.v; }
  [[nodiscard]] const Vector& acceleration() const { return m_state.a; }
  /// \brief Overwrite the state (initial conditions); sizes must be dof_count().
  void set_configuration(const Vector& d) { check_size("configuration", d); m_state.d = d; }
  void set_velocity(const Vector& v) { check_size("velocity", v); m_state.v = v; }
  void set_acceleration(const Vector& a) { check_size("acceleration", a); m_state.a = a; }
  /// \brief Time of the current state (s); used by solve_static for the couple.
  [[nodiscard]] double time() const { return m_time; }
  void set_time(double t) { require_finite("beam_structure.time", t, "s"); m_time = t; }
  /// \brief Number of committed transient steps.
  [[nodiscard]] std::size_t step_count() const { return m_step_count; }

  // ---- checkpoint ---------------------------------------------------------------------------
  /// \brief Writes what the next step depends on: d, v, a, the time and the step count (the
  /// reference configuration, supports, loads and contacts belong to the configuration, which
  /// the reader rebuilds the same way).
  void write_state(io::StateWriter& w) const {
    w.write("beam.dofs", static_cast<std::uint64_t>(dof_count()));
    w.write("beam.d", m_state.d);
    w.write("beam.v", m_state.v);
    w.write("beam.a", m_state.a);
    w.write("beam.time", m_time);
    w.write("beam.steps", static_cast<std::uint64_t>(m_step_count));
  }
  /// \brief Restores what write_state wrote into a beam of the same configuration.
  /// \throws io::CheckpointMismatch when the dof count or a record differs.
  void read_state(io::StateReader& r) {
    r.require_equal("beam.dofs", static_cast<std::uint64_t>(dof_count()));
    r.read("beam.d", m_state.d);
    r.read("beam.v", m_state.v);
    r.read("beam.a", m_state.a);
    m_time = r.read_double("beam.time");
    m_step_count = static_cast<std::size_t>(r.read_count("beam.steps"));
  }

  // ---- supports ---------------------------------------------------------------------------
  void set_support(Eigen::Index node, Support s) {
    m_support[check_node(node)] = s;
    const bool fx = s == Support::clamped || s == Support::symmetry || s == Support::pinned;
    const bool fy = s == Support::clamped || s == Support::pinned;
    const bool ft = s == Support::clamped || s == Support::symmetry;
    m_constrained[3 * node] = fx;
    m_constrained[3 * node + 1] = fy;
    m_constrained[3 * node + 2] = ft;
  }
  /// \brief Moves a supported node with a prescribed motion instead of holding it: its
  /// constrained dofs (x, y, theta of a clamp; x, y of a pin; x, theta on a symmetry line) take
  /// the velocities velocity(t) = (v_x, v_y, omega) (lab frame, m/s and rad/s) at every step's
  /// end, and their positions follow by the integrator's own update, d = d_hat + c_d v (exact
  /// for a velocity that is constant or linear in time with Newmark's trapezoidal positions).
  /// A beam clamped to a rigid body that translates or turns: velocity(t) is the body's velocity
  /// at the clamp point and its angular velocity. The node's velocity is set to velocity(time())
  /// at once. An empty function holds the node again.
  /// \throws InvalidParameter when the node has no support.
  void set_support_motion(Eigen::Index node, std::function<Vector3(double)> velocity) {
    if (m_support[check_node(node)] == Support::free)
      throw InvalidParameter("beam_structure.support_motion: node " + std::to_string(node) +
                             " has no support: set_support(node, Support::clamped) first");
    if (m_support_motion.size() != m_support.size()) m_support_motion.resize(m_support.size());
    m_support_motion[static_cast<std::size_t>(node)] = std::move(velocity);
    m_has_support_motion = std::any_of(m_support_motion.begin(), m_support_motion.end(),
                                       [](const auto& f) { return static_cast<bool>(f); });
    prescribe_support_velocities(m_time, m_state.v);
  }
  [[nodiscard]] Support support(Eigen::Index node) const { return m_support[check_node(node)]; }
  [[nodiscard]] bool is_constrained(Eigen::Index dof) const { return m_constrained[dof] != 0; }

  // ---- loads --------------------------------------------------------------------------------
  /// \brief Dead force (N) and moment (N m) at a node (replaces earlier values there).
  void set_nodal_load(Eigen::Index node, const Vector2& force, double moment = 0) {
    check_node(node);
    require_finite("beam_structure.nodal_force.x", force.x(), "N");
    require_finite("beam_structure.nodal_force.y", force.y(), "N");
    require_finite("beam_structure.nodal_moment", moment, "N m");
    m_nodal_load.segment<2>(3 * node) = force;
    m_nodal_load(3 * node + 2) = moment;
  }
  /// \brief All nodal dead loads (3 per node), for callers that update them every step.
  [[nodiscard]] Vector& nodal_loads() { return m_nodal_load; }
  [[nodiscard]] const Vector& nodal_loads() const { return m_nodal_load; }
  /// \brief Dead distributed force (N/m of reference length, lab frame) on every element.
  void set_distributed_force(const Vector2& p) {
    for (Eigen::Index e = 0; e < element_count(); ++e) set_distributed_force(e, p);
  }
  void set_distributed_force(Eigen::Index element, const Vector2& p) {
    require_in_range("beam_structure.element", double(element), 0.0, double(element_count() - 1));
    require_finite("beam_structure.distributed_force.x", p.x(), "N/m");
    require_finite("beam_structure.distributed_force.y", p.y(), "N/m");
    m_distributed_force[element] = p;
  }
  /// \brief Distributed couple per unit reference length: a callable (t, s, theta) or
  ///        (s, theta) returning DistributedCouple (m and dm/dtheta).
  template <class Couple>
  void set_distributed_couple(Couple couple) {
    if constexpr (std::is_invocable_r_v<DistributedCouple, const Couple&, double, double, double>) {
      m_couple = std::move(couple);
    } else {
      static_assert(std::is_invocable_r_v<DistributedCouple, const Couple&, double, double>,
                    "a distributed couple is a callable (t, s, theta) or (s, theta) -> DistributedCouple");
      m_couple = [c = std::move(couple)](double, double s, double theta) { return c(s, theta); };
    }
  }
  void clear_distributed_couple() { m_couple = nullptr; }
  /// \brief The distributed couple (t, s, theta) -> {m, dm/dtheta}; empty when none is set.
  [[nodiscard]] const couple_function& distributed_couple() const { return m_couple; }
  /// \brief Removes every load (nodal, distributed force, couple).
  void clear_loads() {
    m_nodal_load.setZero();
    std::fill(m_distributed_force.begin(), m_distributed_force.end(), Vector2::Zero());
    m_couple = nullptr;
  }

  // ---- contact ------------------------------------------------------------------------------
  /// \brief Replaces the contact surfaces and their penalty law (beam/contact.hpp).
  void set_contacts(std::vector<HalfPlaneContact> contacts, const ContactLaw& law) {
    if (!contacts.empty()) law.validate();
    for (const HalfPlaneContact& c : contacts) {
      c.validate();
      require_in_range("contact.last_node", double(c.last_node), 0.0, double(node_count() - 1));
    }
    m_contacts = std::move(contacts);
    m_contact_law = law;
  }
  /// \brief The contact surfaces, to move them between steps (a wall that travels with a grid);
  /// keep their normals unit vectors and their node ranges inside the structure.
  [[nodiscard]] std::vector<HalfPlaneContact>& contacts() { return m_contacts; }
  [[nodiscard]] const std::vector<HalfPlaneContact>& contacts() const { return m_contacts; }
  [[nodiscard]] const ContactLaw& contact_law() const { return m_contact_law; }
  /// \brief Which contacts the current configuration presses on.
  [[nodiscard]] ContactReport contact_report() const {
    ContactReport r;
    for (const HalfPlaneContact& c : m_contacts)
      for (Eigen::Index i = c.first_node; i <= c.last_node; ++i) {
        const double p = c.penetration(m_state.d.template segment<2>(3 * i));
        if (p <= 0) continue;
        r.max_penetration = std::max(r.max_penetration, p);
        (c.kind == ContactKind::closure ? r.closure : r.wall) = true;
      }
    return r;
  }
  /// \brief Energy stored in the contact penalties at the current configuration (J/m).
  [[nodiscard]] double contact_energy() const {
    double e = 0;
    for (const HalfPlaneContact& c : m_contacts)
      for (Eigen::Index i = c.first_node; i <= c.last_node; ++i)
        e += m_contact_law.stiffness * m_contact_law.energy(c.penetration(m_state.d.template segment<2>(3 * i)));
    return e;
  }

  // ---- statics ------------------------------------------------------------------------------
  /// \brief Static equilibrium f_int(d) = f_ext(d, time()) by Newton's method, the loads ramped
  ///        linearly from 0 to full in `load_steps` equal increments; elements commit after
  ///        each converged increment.
  ///
  /// An increment whose Newton iteration fails (max_iterations reached, non-finite or singular)
  /// is restarted from its start with half the load increment, at most `max_bisections` times
  /// in the whole solve (a very slender beam's first linear iterate can stretch it enough to
  /// throw Newton out of its basin when the increment is large). Converged when
  /// max|r_free| <= max(tolerance * (largest of max|f_int| with reactions and max|f_ext|),
  /// residual_floor()), or when
  /// a correction is below tolerance * reference_length() in position and tolerance in
  /// rotation. Velocity and acceleration are left untouched. The result says whether the
  /// equilibrium found is stable (StaticSolution::negative_eigenvalues).
  /// \throws SolverFailure (time = time(), step = increment) when bisection is exhausted.
  StaticSolution solve_static(int load_steps = 10, double tolerance = 1e-10, int max_iterations = 30,
                              int max_bisections = 10) {
    require_at_least("solve_static.load_steps", load_steps, 1);
    require_positive("solve_static.tolerance", tolerance);
    require_at_least("solve_static.max_iterations", max_iterations, 1);
    require_at_least("solve_static.max_bisections", max_bisections, 0);
    StaticSolution out;
    Vector& d = m_state.d;
    double done = 0.0, increment = 1.0 / load_steps;
    while (done < 1.0) {
      const double lambda = (done + 1.5 * increment >= 1.0) ? 1.0 : done + increment;
      m_d_start = d;
      const int it = newton_static(lambda, tolerance, max_iterations, out.residual);
      if (it < 0) {
        d = m_d_start;
        if (out.bisections == max_bisections)
          throw SolverFailure("beam static Newton did not converge (load factor " + std::to_string(lambda) +
                                  ", " + std::to_string(max_bisections) + " bisections used)",
                              m_time, static_cast<std::size_t>(out.load_steps + 1), out.residual);
        ++out.bisections;
        increment *= 0.5;
        continue;
      }
      ++out.load_steps;
      out.iterations += it;
      out.max_step_iterations = std::max(out.max_step_iterations, it);
      commit_elements(d);
      done = lambda;
    }
    // the inertia of the tangent at the equilibrium: is it stable?
    (void)assemble(d, 1.0, m_time, false, 0.0, 1.0, m_work, &m_jacobian);
    apply_identity_rows(m_jacobian);
    m_factor = m_jacobian;
    out.singular_tangent = !m_factor.factorize();
    out.negative_eigenvalues = out.singular_tangent ? 0 : m_factor.negative_pivots();
    return out;
  }

  /// \brief The static residual at a configuration d (all dofs, not necessarily the current
  /// one): r = f_int(d) - f_ext(d, time()) with the loads, the couple and the contacts at full
  /// value, zero at the constrained dofs; and, when `tangent` is given, dr/dd = K_t + K_load
  /// there (the symmetric band, identity rows and columns at the constrained dofs; its pattern
  /// is created on the first call). For a solver that finds the static equilibrium together
  /// with other unknowns (coupling::solve_steady_fsi). Returns the force scale (the largest of
  /// max|f_int| with reactions and max|f_ext|).
  double static_residual(const Vector& d, Vector& r, SparseMatrix* tangent = nullptr) {
    check_size("static configuration", d);
    if (r.size() != dof_count()) r.resize(dof_count());
    const double scale = assemble_static(d, 1.0, r);
    if (tangent) copy_jacobian(*tangent);
    return scale;
  }

  /// \brief Takes d as a static equilibrium found outside solve_static: the configuration,
  /// zero velocity and acceleration, and the elements commit to d.
  void accept_static_configuration(const Vector& d) {
    check_size("static configuration", d);
    m_state.d = d;
    m_state.v.setZero();
    m_state.a.setZero();
    commit_elements(m_state.d);
  }

  /// \brief Internal force f_int(d) at the current configuration (all dofs; allocates).
  [[nodiscard]] Vector internal_force() const {
    Vector f = Vector::Zero(dof_count());
    element_vector fe;
    for (Eigen::Index e = 0; e < element_count(); ++e) {
      fe.setZero();
      m_element.add_internal_force(m_states[e], m_state.d.template segment<6>(3 * e), fe);
      f.template segment<6>(3 * e) += fe;
    }
    return f;
  }

  // ---- modal analysis ------------------------------------------------------------------------
  /// \brief The `count` lowest modes of the structure linearised about the current
  ///        configuration and loads: K_t phi = omega^2 M phi on the free dofs (dense, for a
  ///        few hundred dofs), K_t including the load stiffness of the couple.
  [[nodiscard]] ModalResult modal_analysis(Eigen::Index count) const {
    const Eigen::Index n = dof_count();
    Matrix K = Matrix::Zero(n, n), M = Matrix::Zero(n, n);
    element_vector fe;
    element_matrix ke, me;
    for (Eigen::Index e = 0; e < element_count(); ++e) {
      const auto q = m_state.d.template segment<6>(3 * e);
      ke.setZero();
      me.setZero();
      fe.setZero();
      m_element.add_tangent(m_states[e], q, ke);
      m_element.add_mass(m_states[e], me);
      if (m_couple) {
        const auto couple = [&](double s, double th) { return m_couple(m_time, s, th); };
        m_element.add_distributed_couple(m_states[e], q, m_arc_length[e], couple, fe, ke);
      }
      K.block<6, 6>(3 * e, 3 * e) += ke;
      M.block<6, 6>(3 * e, 3 * e) += me;
    }
    std::vector<Eigen::Index> free;
    for (Eigen::Index i = 0; i < n; ++i)
      if (!m_constrained[i]) free.push_back(i);
    const auto nf = static_cast<Eigen::Index>(free.size());
    require_in_range("modal_analysis.count", double(count), 1.0, double(nf));
    Matrix Kf(nf, nf), Mf(nf, nf);
    for (Eigen::Index a = 0; a < nf; ++a)
      for (Eigen::Index b = 0; b < nf; ++b) {
        Kf(a, b) = 0.5 * (K(free[a], free[b]) + K(free[b], free[a]));
        Mf(a, b) = M(free[a], free[b]);
      }
    Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> solver(Kf, Mf);
    if (solver.info() != Eigen::Success)
      throw SolverFailure("beam modal analysis: generalized eigensolver failed", m_time, m_step_count, 0.0);
    ModalResult out;
    out.angular_frequencies.resize(count);
    out.mode_shapes = Matrix::Zero(n, count);
    for (Eigen::Index j = 0; j < count; ++j) {
      const double w2 = solver.eigenvalues()(j);
      out.angular_frequencies(j) = w2 >= 0 ? std::sqrt(w2) : -std::sqrt(-w2);
      for (Eigen::Index a = 0; a < nf; ++a) out.mode_shapes(free[a], j) = solver.eigenvectors()(a, j);
    }
    return out;
  }

  /// \brief The `count` lowest natural angular frequencies (rad/s).
  [[nodiscard]] Vector natural_angular_frequencies(Eigen::Index count) const {
    return modal_analysis(count).angular_frequencies;
  }

  // ---- transient: the velocity-form step -----------------------------------------------------
  /// \brief Sets a so that M a = f_ext(t) - f_int(d) on the free dofs (zero on constrained).
  void initialize_acceleration(double t) {
    const double scale = assemble(m_state.d, 1.0, t, false, 0.0, 0.0, m_work, nullptr);
    (void)scale;
    m_factor.set_zero();
    assemble_mass(m_factor);
    apply_identity_rows(m_factor);
    if (!m_factor.factorize()) throw SolverFailure("beam: singular mass matrix", t, m_step_count, 0.0);
    m_state.a = -m_work;
    for (Eigen::Index i = 0; i < dof_count(); ++i)
      if (m_constrained[i]) m_state.a(i) = 0.0;
    m_factor.solve_in_place(m_state.a);
  }

  /// \brief Starts the step t_n -> t_n + dt: stores the weights (from integrator.weights(dt))
  ///        and computes the predictors d_hat, a_hat so that d_{n+1} = d_hat + c_d v,
  ///        a_{n+1} = a_hat + c_a v. Forces are evaluated at t_n + w_f dt.
  template <concepts::integrator_model Integrator>
  void begin_step(const Integrator& integrator, const time::VelocityFormWeights& w, double t_n) {
    require_finite("begin_step.t_n", t_n, "s");
    m_weights = w;
    m_t_n = t_n;
    integrator.predict_second_order(w, m_state.d, m_state.v, m_state.a, m_d_hat, m_a_hat);
    if (m_has_support_motion) {
      m_v_prescribed.setZero(dof_count());
      prescribe_support_velocities(t_n + w.dt, m_v_prescribed);
    }
    // element masses are constant within a step (they may change at commit, e.g. in an
    // updated-Lagrangian frame): compute them once here
    for (Eigen::Index e = 0; e < element_count(); ++e) {
      m_element_mass[e].setZero();
      m_element.add_mass(m_states[e], m_element_mass[e]);
    }
  }

  /// \brief Residual of the velocity-form balance at the velocity guess v_new (overwrites):
  ///   r = M [w_m a_{n+1} + (1 - w_m) a_n] + f_int(d_w) - f_ext(d_w, t_n + w_f dt),
  ///   d_w = w_f d_{n+1} + (1 - w_f) d_n; r_c = v_c on constrained dofs.
  ///   Also assembles (internally) J = dr/dv = w_m c_a M + w_f c_d (K_t + K_load), identity on
  ///   constrained rows/cols; factorize_jacobian() / solve_jacobian() use it. No allocation.
  void evaluate(const Vector& v_new, Vector& residual) {
    const time::VelocityFormWeights& w = m_weights;
    m_d_new = m_d_hat + w.c_d * v_new;
    m_d_eval = w.w_f * m_d_new + (1.0 - w.w_f) * m_state.d;
    m_a_eval = w.w_m * (m_a_hat + w.c_a * v_new) + (1.0 - w.w_m) * m_state.a;
    m_residual_scale = assemble(m_d_eval, 1.0, w.force_time(m_t_n), true, w.mass_factor(),
                                w.stiffness_factor(), residual, &m_jacobian);
    for (Eigen::Index i = 0; i < dof_count(); ++i)
      if (m_constrained[i]) residual(i) = m_has_support_motion ? v_new(i) - m_v_prescribed(i) : v_new(i);
    apply_identity_rows(m_jacobian);
  }

  /// \brief As evaluate(v_new, residual), and copies the Jacobian into `jacobian` (sparse,
  ///        full symmetric band; its pattern is created on the first call, reused after).
  void evaluate(const Vector& v_new, Vector& residual, SparseMatrix& jacobian) {
    evaluate(v_new, residual);
    copy_jacobian(jacobian);
  }

  /// \brief Max-norm of the largest force term of the last evaluate() (inertia, internal,
  ///        external; reactions included): the scale of a relative residual test.
  [[nodiscard]] double residual_scale() const { return m_residual_scale; }

  /// \brief Rounding floor of the residual (N): nodal forces cannot be resolved below about
  ///        eps |x|max (EA/L_e + 12 EI/L_e^3), eps the machine epsilon, |x|max the largest
  ///        coordinate (plus the beam length) and L_e the shortest element, because chord
  ///        lengths and angles come from differences of coordinates of size |x|. solve_static
  ///        and do_step accept a residual below it; a coupler's Newton should too.
  [[nodiscard]] double residual_floor() const {
    double x = reference_length();
    for (Eigen::Index i = 0; i < node_count(); ++i)
      x = std::max({x, std::abs(m_state.d(3 * i)), std::abs(m_state.d(3 * i + 1))});
    const double Le = m_min_element_length;
    return std::numeric_limits<double>::epsilon() * x *
           (m_section.axial_stiffness() / Le + 12.0 * m_section.bending_stiffness() / (Le * Le * Le));
  }

  /// \brief Adds `value` to entry (i, j) and (j, i) of the Jacobian of the last evaluate()
  /// (once, on the diagonal), before factorize_jacobian(): how a coupler whose forces depend on
  /// the step's velocity enters them into the Newton matrix (a local drag, say). Both dofs must
  /// be free and within the band, |i - j| <= bandwidth; the matrix stays symmetric.
  /// \throws InvalidParameter for a constrained dof or one outside the band.
  void add_to_jacobian(Eigen::Index i, Eigen::Index j, double value) {
    require_in_range("beam_structure.jacobian_row", double(i), 0.0, double(dof_count() - 1));
    require_in_range("beam_structure.jacobian_column", double(j), 0.0, double(dof_count() - 1));
    if (std::abs(i - j) > bandwidth)
      throw InvalidParameter("beam_structure.add_to_jacobian(" + std::to_string(i) + ", " + std::to_string(j) +
                             "): must be within the band |i - j| <= " + std::to_string(bandwidth));
    if (m_constrained[static_cast<std::size_t>(i)] || m_constrained[static_cast<std::size_t>(j)])
      throw InvalidParameter("beam_structure.add_to_jacobian(" + std::to_string(i) + ", " + std::to_string(j) +
                             "): constrained dofs keep their identity rows");
    m_jacobian.add_lower(std::max(i, j), std::min(i, j), value);
  }

  /// \brief LDL^T of the Jacobian of the last evaluate(). \throws SolverFailure if singular.
  void factorize_jacobian() {
    m_factor = m_jacobian;
    if (!m_factor.factorize())
      throw SolverFailure("beam: singular step Jacobian", m_t_n + m_weights.dt, m_step_count + 1, 0.0);
  }
  /// \brief x <- J^{-1} x with the last factorize_jacobian() (in place, no allocation).
  void solve_jacobian(Vector& x) const { m_factor.solve_in_place(x); }

  /// \brief Completes the step with the converged v_new: d, v, a of level n+1, elements commit.
  void commit_step(const Vector& v_new) {
    m_state.d = m_d_hat + m_weights.c_d * v_new;
    m_state.a = m_a_hat + m_weights.c_a * v_new;
    m_state.v = v_new;
    for (Eigen::Index i = 0; i < dof_count(); ++i)
      if (m_constrained[i]) {
        if (m_has_support_motion && moving_dof(i)) m_state.v(i) = m_v_prescribed(i);  // a = a_hat + c_a v as computed
        else m_state.v(i) = m_state.a(i) = 0.0;
      }
    commit_elements(m_state.d);
    m_time = m_t_n + m_weights.dt;
    ++m_step_count;
  }

  /// \brief One step t_n -> t_n + dt in vacuum (only the structure's own loads) by Newton on
  ///        v_{n+1}, starting from v_n. Converged when max|r| <= max(tolerance *
  ///        residual_scale(), residual_floor()) or the correction max|dv| <= tolerance * max|v|.
  /// \throws SolverFailure with t_n + dt, the step number and the residual.
  template <concepts::integrator_model Integrator>
  StepResult do_step(const Integrator& integrator, double t_n, double dt, double tolerance = 1e-10,
                     int max_iterations = 25) {
    begin_step(integrator, integrator.weights(dt), t_n);
    m_v_iterate = m_state.v;
    StepResult out;
    for (int it = 0;; ++it) {
      evaluate(m_v_iterate, m_work);
      const double rn = m_work.template lpNorm<Eigen::Infinity>();
      out.residual = rn;
      out.iterations = it;
      if (!std::isfinite(rn))
        throw SolverFailure("beam transient Newton: non-finite residual", t_n + dt, m_step_count + 1, rn);
      if (rn <= std::max(tolerance * m_residual_scale, residual_floor()) || rn == 0.0) break;
      if (it == max_iterations)
        throw SolverFailure("beam transient Newton did not converge in " + std::to_string(max_iterations) +
                                " iterations", t_n + dt, m_step_count + 1, rn);
      factorize_jacobian();
      m_correction = m_work;
      solve_jacobian(m_correction);
      m_v_iterate -= m_correction;
      if (m_correction.template lpNorm<Eigen::Infinity>() <=
          tolerance * m_v_iterate.template lpNorm<Eigen::Infinity>()) {
        out.iterations = it + 1;
        break;
      }
    }
    commit_step(m_v_iterate);
    return out;
  }

  /// \brief Predictors of the current step (valid after begin_step).
  [[nodiscard]] const Vector& predicted_configuration() const { return m_d_hat; }
  [[nodiscard]] const Vector& predicted_acceleration() const { return m_a_hat; }
  [[nodiscard]] const time::VelocityFormWeights& weights() const { return m_weights; }

  // ---- energies ----------------------------------------------------------------------------
  [[nodiscard]] double strain_energy() const {
    double u = 0;
    for (Eigen::Index e = 0; e < element_count(); ++e)
      u += m_element.strain_energy(m_states[e], m_state.d.template segment<6>(3 * e));
    return u;
  }
  [[nodiscard]] double kinetic_energy() const {
    double t = 0;
    element_matrix me;
    for (Eigen::Index e = 0; e < element_count(); ++e) {
      me.setZero();
      m_element.add_mass(m_states[e], me);
      const auto ve = m_state.v.template segment<6>(3 * e);
      t += 0.5 * ve.dot(me * ve);
    }
    return t;
  }

 private:
  Eigen::Index check_node(Eigen::Index node) const {
    if (node < 0 || node >= node_count())
      require_in_range("beam_structure.node", double(node), 0.0, double(node_count() - 1));
    return node;
  }
  // The moving supports' velocities at time t into v (only their constrained dofs).
  void prescribe_support_velocities(double t, Vector& v) const {
    for (std::size_t n = 0; n < m_support_motion.size(); ++n) {
      if (!m_support_motion[n]) continue;
      const Vector3 u = m_support_motion[n](t);
      for (Eigen::Index c = 0; c < 3; ++c) {
        const Eigen::Index i = 3 * static_cast<Eigen::Index>(n) + c;
        if (m_constrained[static_cast<std::size_t>(i)]) v(i) = u(c);
      }
    }
  }
  [[nodiscard]] bool moving_dof(Eigen::Index i) const {
    const auto n = static_cast<std::size_t>(i / 3);
    return n < m_support_motion.size() && static_cast<bool>(m_support_motion[n]);
  }

  void check_size(const char* what, const Vector& x) const {
    if (x.size() != dof_count())
      throw InvalidParameter(std::string("beam_structure.") + what + " size = " + std::to_string(x.size()) +
                             ": must be " + std::to_string(dof_count()));
  }

  // r = [M a_eval] + f_int(d) - lambda f_ext(d, t);  J = mass_coef M + stiffness_coef (K_t + lambda K_load).
  // Returns the force scale max(|M a|, |f_int|, |f_ext|) over all dofs.
  double assemble(const Vector& d, double lambda, double t, bool inertia, double mass_coef,
                  double stiffness_coef, Vector& r, detail::BandedSymmetricMatrix* J) {
    m_f_int.setZero();
    m_f_ext = lambda * m_nodal_load;
    m_inertia.setZero();
    if (J) J->set_zero();
    element_vector fi, fx;
    element_matrix ke;
    const auto couple = [&](double s, double th) {
      DistributedCouple c = m_couple(t, s, th);
      c.couple *= lambda;
      c.dcouple_dtheta *= lambda;
      return c;
    };
    for (Eigen::Index e = 0; e < element_count(); ++e) {
      const Eigen::Index o = 3 * e;
      const auto q = d.template segment<6>(o);
      fi.setZero();
      fx.setZero();
      ke.setZero();
      m_element.add_internal_force(m_states[e], q, fi);
      if (J) m_element.add_tangent(m_states[e], q, ke);
      m_element.add_distributed_force(m_states[e], lambda * m_distributed_force[e], fx);
      if (m_couple) m_element.add_distributed_couple(m_states[e], q, m_arc_length[e], couple, fx, ke);
      m_f_int.template segment<6>(o) += fi;
      m_f_ext.template segment<6>(o) += fx;
      if (inertia || (J && mass_coef != 0.0)) {
        const element_matrix& me = m_element_mass[e];  // cached by begin_step
        if (inertia) m_inertia.template segment<6>(o).noalias() += me * m_a_eval.template segment<6>(o);
        if (J) ke = stiffness_coef * ke + mass_coef * me;
      } else if (J) {
        ke *= stiffness_coef;
      }
      if (J)
        for (int a = 0; a < 6; ++a)
          for (int b = 0; b <= a; ++b) J->add_lower(o + a, o + b, 0.5 * (ke(a, b) + ke(b, a)));
    }
    add_contacts(d, stiffness_coef, J);
    r = m_inertia + m_f_int - m_f_ext;
    return std::max({m_inertia.template lpNorm<Eigen::Infinity>(), m_f_int.template lpNorm<Eigen::Infinity>(),
                     m_f_ext.template lpNorm<Eigen::Infinity>()});
  }

  // Penalty forces of the contacts at d into m_f_ext, their stiffness k psi' n n^T (times
  // stiffness_coef, like every tangent term) into J.
  void add_contacts(const Vector& d, double stiffness_coef, detail::BandedSymmetricMatrix* J) {
    const double k = m_contact_law.stiffness;
    for (const HalfPlaneContact& c : m_contacts)
      for (Eigen::Index i = c.first_node; i <= c.last_node; ++i) {
        const double p = c.penetration(d.template segment<2>(3 * i));
        if (p <= 0) continue;
        m_f_ext.template segment<2>(3 * i) += (k * m_contact_law.force(p)) * c.normal;
        if (J) {
          const double kt = stiffness_coef * k * m_contact_law.slope(p);
          const Vector2& n = c.normal;
          J->add_lower(3 * i, 3 * i, kt * n.x() * n.x());
          J->add_lower(3 * i + 1, 3 * i, kt * n.y() * n.x());
          J->add_lower(3 * i + 1, 3 * i + 1, kt * n.y() * n.y());
        }
      }
  }

  void assemble_mass(detail::BandedSymmetricMatrix& M) const {
    element_matrix me;
    for (Eigen::Index e = 0; e < element_count(); ++e) {
      me.setZero();
      m_element.add_mass(m_states[e], me);
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b <= a; ++b) M.add_lower(3 * e + a, 3 * e + b, me(a, b));
    }
  }

  void apply_identity_rows(detail::BandedSymmetricMatrix& A) const {
    for (Eigen::Index i = 0; i < dof_count(); ++i)
      if (m_constrained[i]) A.set_identity_row(i);
  }

  // The static residual f_int(d) - lambda f_ext(d, time()) into r (zero at constrained dofs)
  // and its tangent into m_jacobian (identity rows there); returns the force scale.
  double assemble_static(const Vector& d, double lambda, Vector& r) {
    const double scale = assemble(d, lambda, m_time, false, 0.0, 1.0, r, &m_jacobian);
    for (Eigen::Index i = 0; i < dof_count(); ++i)
      if (m_constrained[i]) r(i) = 0.0;
    apply_identity_rows(m_jacobian);
    return scale;
  }

  // Newton iterations for the load factor lambda from the current d; returns the number of
  // iterations, or -1 on failure (the caller restores d and bisects).
  int newton_static(double lambda, double tolerance, int max_iterations, double& residual) {
    Vector& d = m_state.d;
    for (int it = 0;; ++it) {
      const double scale = assemble_static(d, lambda, m_work);
      const double rn = m_work.template lpNorm<Eigen::Infinity>();
      residual = rn;
      if (!std::isfinite(rn)) return -1;
      if (rn <= std::max(tolerance * scale, residual_floor()) || rn == 0.0) return it;
      if (it == max_iterations) return -1;
      m_factor = m_jacobian;
      if (!m_factor.factorize()) return -1;
      m_correction = m_work;
      m_factor.solve_in_place(m_correction);
      d -= m_correction;
      if (small_configuration_change(m_correction, tolerance)) return it + 1;
    }
  }

  bool small_configuration_change(const Vector& delta, double tolerance) const {
    double dp = 0, dt = 0;
    for (Eigen::Index i = 0; i < node_count(); ++i) {
      dp = std::max({dp, std::abs(delta(3 * i)), std::abs(delta(3 * i + 1))});
      dt = std::max(dt, std::abs(delta(3 * i + 2)));
    }
    return dp <= tolerance * reference_length() && dt <= tolerance;
  }

  void commit_elements(const Vector& d) {
    for (Eigen::Index e = 0; e < element_count(); ++e) m_element.commit(m_states[e], d.template segment<6>(3 * e));
  }

  void copy_jacobian(SparseMatrix& J) const {
    const Eigen::Index n = dof_count();
    Eigen::Index expected = 0;
    for (Eigen::Index j = 0; j < n; ++j) expected += std::min(n - 1, j + bandwidth) - std::max<Eigen::Index>(0, j - bandwidth) + 1;
    if (J.rows() != n || J.cols() != n || J.nonZeros() != expected || !J.isCompressed()) {
      std::vector<Triplet> t;
      t.reserve(static_cast<std::size_t>(expected));
      for (Eigen::Index j = 0; j < n; ++j)
        for (Eigen::Index i = std::max<Eigen::Index>(0, j - bandwidth); i <= std::min(n - 1, j + bandwidth); ++i)
          t.emplace_back(int(i), int(j), 1.0);
      J.resize(n, n);
      J.setFromTriplets(t.begin(), t.end());
      J.makeCompressed();
    }
    for (Eigen::Index j = 0; j < n; ++j)
      for (SparseMatrix::InnerIterator it(J, j); it; ++it) it.valueRef() = m_jacobian(it.row(), j);
  }

  Element m_element;
  BeamSection m_section;
  std::vector<Vector2> m_reference;
  std::vector<double> m_arc_length;
  std::vector<element_state_type> m_states;
  std::vector<Support> m_support;
  std::vector<char> m_constrained;
  std::vector<std::function<Vector3(double)>> m_support_motion;  // per node; empty: held
  bool m_has_support_motion = false;
  Vector m_v_prescribed;  // the moving supports' velocities at the end of the step
  std::vector<Vector2> m_distributed_force;
  std::vector<element_matrix> m_element_mass;
  Vector m_nodal_load;
  couple_function m_couple;
  std::vector<HalfPlaneContact> m_contacts;
  ContactLaw m_contact_law{};
  time::SecondOrderState m_state;
  double m_time = 0;
  double m_min_element_length = 0;
  std::size_t m_step_count = 0;
  // step workspace (sized once)
  time::VelocityFormWeights m_weights{};
  double m_t_n = 0;
  double m_residual_scale = 0;
  Vector m_d_hat, m_a_hat, m_d_new, m_d_eval, m_a_eval, m_f_int, m_f_ext, m_inertia, m_work,
      m_correction, m_v_iterate, m_d_start;
  detail::BandedSymmetricMatrix m_jacobian, m_factor;
};

}  // namespace ephyra::beam
