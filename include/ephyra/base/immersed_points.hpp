// Immersed point sets of the fictitious-domain coupling (Pramanik et al. 2023, Sec. II D):
// the collocation points X_i where u_fluid(X_i) = V_i is imposed, each either SOLVED (on a
// beam: X and V linear in two nodes' translations, V = G v) or PRESCRIBED (X(t), V(t) given).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "ephyra/errors.hpp"
#include "ephyra/types.hpp"

namespace ephyra::coupling {

/// \brief Position and velocity of a prescribed point at one time (lab frame, m and m/s).
struct PointMotion {
  Vector2 position = Vector2::Zero();
  Vector2 velocity = Vector2::Zero();
};

/// \brief Motion of a prescribed point: (t, reference position) -> PointMotion at time t.
using PrescribedMotion = std::function<PointMotion(double t, const Vector2& reference)>;

/// \brief A body at rest: X = reference, V = 0 (a fixed obstacle or wall).
inline PrescribedMotion at_rest() {
  return [](double, const Vector2& reference) { return PointMotion{reference, Vector2::Zero()}; };
}

/// \brief Rigid translation at constant lab-frame velocity: X = reference + velocity (t - t0).
inline PrescribedMotion translating(const Vector2& velocity, double t0 = 0.0) {
  require_finite("translating.velocity.x", velocity.x(), "m/s");
  require_finite("translating.velocity.y", velocity.y(), "m/s");
  require_finite("translating.t0", t0, "s");
  return [velocity, t0](double t, const Vector2& reference) {
    return PointMotion{reference + (t - t0) * velocity, velocity};
  };
}

/// \brief Whether a point's velocity is an unknown of the coupled step or given.
enum class PointKind { solved, prescribed };

/// \brief One collocation point. Solved points sit on a beam between nodes node_a and
/// node_b at X = (1 - xi) x_a + xi x_b, so V = (1 - xi) v_a + xi v_b (node_a == node_b,
/// xi = 0 for a point at a node); prescribed points follow their group's motion.
///
/// A solved point may sit off the centreline, at `offset` from it in the reference
/// configuration (a point of a thick body's outline): the offset turns with the interpolated
/// rotation of the cross-section, theta = (1 - xi) theta_a + xi theta_b (the rotation dofs), so
///   X = (1 - xi) x_a + xi x_b + R(theta) offset,  V = (1 - xi) v_a + xi v_b + omega x R(theta) offset,
/// omega = (1 - xi) omega_a + xi omega_b, and its force returns to the beam as the nodal forces
/// and the couple (R(theta) offset) x f shared in the same proportions.
struct ImmersedPoint {
  PointKind kind = PointKind::prescribed;
  std::size_t group = 0;          ///< the group this point was added with
  Eigen::Index node_a = 0;        ///< solved: first beam node
  Eigen::Index node_b = 0;        ///< solved: second beam node
  double xi = 0.0;                ///< solved: weight of node_b, in [0, 1]
  Vector2 offset = Vector2::Zero();     ///< solved: offset from the centreline in the reference configuration (m)
  Vector2 reference = Vector2::Zero();  ///< prescribed: reference position passed to the motion
};

/// \brief The arm R(theta) offset of a solved point at a beam configuration d (3 dofs per node:
/// x, y, rotation): its offset turned by the interpolated rotation of the cross-section.
[[nodiscard]] inline Vector2 point_arm(const ImmersedPoint& p, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * p.offset.x() - s * p.offset.y(), s * p.offset.x() + c * p.offset.y()};
}

/// \brief Lab position of a solved point on `beam` (any type with node_position and node_rotation).
template <class Beam>
[[nodiscard]] Vector2 point_position(const Beam& beam, const ImmersedPoint& p) {
  Vector2 x = (1.0 - p.xi) * beam.node_position(p.node_a) + p.xi * beam.node_position(p.node_b);
  if (!p.offset.isZero()) x += point_arm(p, (1.0 - p.xi) * beam.node_rotation(p.node_a) + p.xi * beam.node_rotation(p.node_b));
  return x;
}

/// \brief Lab velocity of a solved point on `beam` (node_velocity, node_rotation, node_angular_velocity).
template <class Beam>
[[nodiscard]] Vector2 point_velocity(const Beam& beam, const ImmersedPoint& p) {
  Vector2 v = (1.0 - p.xi) * beam.node_velocity(p.node_a) + p.xi * beam.node_velocity(p.node_b);
  if (!p.offset.isZero()) {
    const Vector2 r = point_arm(p, (1.0 - p.xi) * beam.node_rotation(p.node_a) + p.xi * beam.node_rotation(p.node_b));
    const double omega = (1.0 - p.xi) * beam.node_angular_velocity(p.node_a) + p.xi * beam.node_angular_velocity(p.node_b);
    v += omega * Vector2(-r.y(), r.x());
  }
  return v;
}

/// \brief Whether x lies inside the closed polygon `outline` (vertices in order, the last joined
/// to the first; either orientation), by the crossing number of a ray in +x.
[[nodiscard]] inline bool inside_outline(const std::vector<Vector2>& outline, const Vector2& x) {
  bool inside = false;
  const std::size_t n = outline.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vector2& a = outline[i];
    const Vector2& b = outline[j];
    if ((a.y() > x.y()) != (b.y() > x.y()) && x.x() < a.x() + (x.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
  }
  return inside;
}

/// \brief Distance from x to the closed polygon `outline` (its edges, the last vertex joined to the first).
[[nodiscard]] inline double distance_to_outline(const std::vector<Vector2>& outline, const Vector2& x) {
  double d2 = std::numeric_limits<double>::infinity();
  const std::size_t n = outline.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vector2 e = outline[i] - outline[j];
    const double len2 = e.squaredNorm();
    const double t = len2 > 0 ? std::clamp((x - outline[j]).dot(e) / len2, 0.0, 1.0) : 0.0;
    d2 = std::min(d2, (x - outline[j] - t * e).squaredNorm());
  }
  return std::sqrt(d2);
}

/// \brief Points filling the inside of a closed outline, for a closed body whose enclosed fluid
/// should be held too (collocation on the outline alone lets fluid pass between its points): the
/// nodes of a square lattice of `spacing`, through the outline's vertex centroid, that lie
/// inside the outline and at least `margin` from it (so that they keep clear of the outline's
/// own points). Add them to the body's group with its outline; a spacing of one fluid element
/// keeps them within what the velocity space can honour (one point per element against the
/// element's four velocity nodes of its own). Returns them row by row (y, then x, ascending).
/// \throws InvalidParameter for fewer than three vertices or a spacing or margin that is not
///         finite and > 0 (margin >= 0).
[[nodiscard]] inline std::vector<Vector2> fill_closed_outline(const std::vector<Vector2>& outline, double spacing,
                                                              double margin) {
  require_at_least("fill_closed_outline.vertices", static_cast<long long>(outline.size()), 3);
  require_positive("fill_closed_outline.spacing", spacing, "m");
  require_non_negative("fill_closed_outline.margin", margin, "m");
  Vector2 centroid = Vector2::Zero(), lo = outline.front(), hi = outline.front();
  for (const Vector2& v : outline) {
    require_finite("fill_closed_outline.vertex.x", v.x(), "m");
    require_finite("fill_closed_outline.vertex.y", v.y(), "m");
    centroid += v;
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  centroid /= static_cast<double>(outline.size());
  const auto first = [&](double low, double c) { return static_cast<long long>(std::floor((low - c) / spacing)); };
  const auto last = [&](double high, double c) { return static_cast<long long>(std::ceil((high - c) / spacing)); };
  std::vector<Vector2> out;
  for (long long j = first(lo.y(), centroid.y()); j <= last(hi.y(), centroid.y()); ++j)
    for (long long i = first(lo.x(), centroid.x()); i <= last(hi.x(), centroid.x()); ++i) {
      const Vector2 x = centroid + spacing * Vector2(static_cast<double>(i), static_cast<double>(j));
      if (inside_outline(outline, x) && distance_to_outline(outline, x) >= margin) out.push_back(x);
    }
  return out;
}

/// \brief An ordered set of immersed points in groups (one rigid body, one beam, ...).
///
/// The order of the points is the order of the multipliers: point i owns multiplier
/// entries 2i (x) and 2i+1 (y) of the coupler's multiplier vector (N/m, force ON the fluid).
class ImmersedPointSet {
 public:
  /// \brief Adds a group of prescribed points (reference positions, one motion for all);
  /// returns the group index.
  std::size_t add_prescribed(const std::vector<Vector2>& reference_positions, PrescribedMotion motion) {
    if (!motion) throw InvalidParameter("immersed_points.motion: empty motion function");
    require_at_least("immersed_points.prescribed_count", static_cast<long long>(reference_positions.size()), 1);
    const std::size_t g = new_group(PointKind::prescribed, std::move(motion));
    for (const Vector2& X : reference_positions) {
      require_finite("immersed_points.reference.x", X.x(), "m");
      require_finite("immersed_points.reference.y", X.y(), "m");
      ImmersedPoint p;
      p.kind = PointKind::prescribed;
      p.group = g;
      p.reference = X;
      m_points.push_back(p);
    }
    m_groups[g].count = reference_positions.size();
    return g;
  }

  /// \brief Adds a group of solved points at the beam nodes first, first + stride, ...,
  /// up to and including `last` (always included); returns the group index.
  std::size_t add_beam_nodes(Eigen::Index first, Eigen::Index last, Eigen::Index stride = 1) {
    require_at_least("immersed_points.first_node", first, 0);
    require_at_least("immersed_points.last_node", last, first);
    require_at_least("immersed_points.stride", stride, 1);
    const std::size_t g = new_group(PointKind::solved, {});
    std::size_t count = 0;
    for (Eigen::Index n = first;; n += stride) {
      if (n > last) n = last;
      ImmersedPoint p;
      p.kind = PointKind::solved;
      p.group = g;
      p.node_a = p.node_b = n;
      m_points.push_back(p);
      ++count;
      if (n == last) break;
    }
    m_groups[g].count = count;
    return g;
  }

  /// \brief Adds one solved point between two beam nodes (X = (1 - xi) x_a + xi x_b, plus the
  /// turned `offset` of a point off the centreline, ImmersedPoint) to group `group` (a solved
  /// group from add_beam_nodes, or new_beam_group()).
  void add_beam_point(std::size_t group, Eigen::Index node_a, Eigen::Index node_b, double xi,
                      const Vector2& offset = Vector2::Zero()) {
    check_group(group);
    if (m_groups[group].kind != PointKind::solved)
      throw InvalidParameter("immersed_points.group = " + std::to_string(group) + ": must be a solved (beam) group");
    require_at_least("immersed_points.node_a", node_a, 0);
    require_at_least("immersed_points.node_b", node_b, 0);
    require_in_range("immersed_points.xi", xi, 0.0, 1.0);
    require_finite("immersed_points.offset.x", offset.x(), "m");
    require_finite("immersed_points.offset.y", offset.y(), "m");
    ImmersedPoint p;
    p.kind = PointKind::solved;
    p.group = group;
    p.node_a = node_a;
    p.node_b = node_b;
    p.xi = xi;
    p.offset = offset;
    m_points.push_back(p);
    ++m_groups[group].count;
  }

  /// \brief An empty solved group, to be filled by add_beam_point.
  std::size_t new_beam_group() { return new_group(PointKind::solved, {}); }

  [[nodiscard]] std::size_t size() const { return m_points.size(); }
  [[nodiscard]] std::size_t group_count() const { return m_groups.size(); }
  [[nodiscard]] std::size_t group_size(std::size_t group) const { return m_groups[check_group(group)].count; }
  [[nodiscard]] PointKind group_kind(std::size_t group) const { return m_groups[check_group(group)].kind; }
  [[nodiscard]] const ImmersedPoint& point(std::size_t i) const { return m_points[i]; }
  [[nodiscard]] const std::vector<ImmersedPoint>& points() const { return m_points; }
  /// \brief Whether some solved point sits off the centreline (a coupler that acts on the
  /// centreline alone refuses such a set).
  [[nodiscard]] bool has_offset_points() const {
    return std::any_of(m_points.begin(), m_points.end(),
                       [](const ImmersedPoint& p) { return p.kind == PointKind::solved && !p.offset.isZero(); });
  }
  [[nodiscard]] bool has_solved_points() const {
    for (const auto& p : m_points)
      if (p.kind == PointKind::solved) return true;
    return false;
  }
  /// \brief Motion of prescribed point i at time t (lab frame).
  [[nodiscard]] PointMotion prescribed_motion(std::size_t i, double t) const {
    const ImmersedPoint& p = m_points[i];
    return m_groups[p.group].motion(t, p.reference);
  }
  /// \brief Removes every point that lies closer than `min_distance` to a point kept before it
  /// (in the set's order: the earlier group wins), given each point's position; returns how many
  /// were removed, per group, and writes one line of warning per group that lost points to
  /// `warnings` (when given). Two constraints that close impose the same velocity twice: the
  /// influence matrix is then nearly singular (its rows of nearly the same stencil) and the
  /// multipliers split one force between the pair unpredictably. A fraction of the fluid
  /// element, e.g. 0.25 h, is the usual `min_distance`.
  /// \throws InvalidParameter for a min_distance that is not finite and > 0, or positions of
  ///         the wrong count.
  std::vector<std::size_t> remove_close_points(const std::vector<Vector2>& positions, double min_distance,
                                               std::ostream* warnings = nullptr) {
    require_positive("immersed_points.min_distance", min_distance, "m");
    if (positions.size() != m_points.size()) {
      std::ostringstream os;
      os << "immersed_points.positions: " << positions.size() << " given: must be one per point (" << m_points.size()
         << ")";
      throw InvalidParameter(os.str());
    }
    std::vector<std::size_t> removed(m_groups.size(), 0);
    std::vector<ImmersedPoint> kept;
    std::vector<Vector2> kept_positions;
    kept.reserve(m_points.size());
    const double d2 = min_distance * min_distance;
    for (std::size_t i = 0; i < m_points.size(); ++i) {
      const bool close = std::any_of(kept_positions.begin(), kept_positions.end(),
                                     [&](const Vector2& q) { return (q - positions[i]).squaredNorm() < d2; });
      if (close) {
        ++removed[m_points[i].group];
        continue;
      }
      kept.push_back(m_points[i]);
      kept_positions.push_back(positions[i]);
    }
    m_points.swap(kept);
    for (std::size_t g = 0; g < m_groups.size(); ++g) {
      m_groups[g].count -= removed[g];
      if (removed[g] > 0 && warnings != nullptr)
        *warnings << "immersed points: removed " << removed[g] << " point(s) of group " << g << " within "
                  << min_distance << " m of a point kept before them\n";
    }
    return removed;
  }

  /// \brief Largest beam node index referenced (-1 if none), for checking against a beam.
  [[nodiscard]] Eigen::Index max_beam_node() const {
    Eigen::Index n = -1;
    for (const auto& p : m_points)
      if (p.kind == PointKind::solved) n = std::max({n, p.node_a, p.node_b});
    return n;
  }

 private:
  struct Group {
    PointKind kind;
    PrescribedMotion motion;
    std::size_t count = 0;
  };
  std::size_t new_group(PointKind kind, PrescribedMotion motion) {
    m_groups.push_back(Group{kind, std::move(motion), 0});
    return m_groups.size() - 1;
  }
  std::size_t check_group(std::size_t group) const {
    if (group >= m_groups.size()) {
      std::ostringstream os;
      os << "immersed_points.group = " << group << ": must be < " << m_groups.size();
      throw InvalidParameter(os.str());
    }
    return group;
  }
  std::vector<ImmersedPoint> m_points;
  std::vector<Group> m_groups;
};

/// \brief The sum of a group's entries of a point vector (2 per point, in the set's order): the
/// total force of a group's multipliers, say (zero when `values` has not 2 entries per point).
[[nodiscard]] inline Vector2 group_force(const ImmersedPointSet& points, const Vector& values, std::size_t group) {
  Vector2 f(0, 0);
  if (values.size() != 2 * static_cast<index_type>(points.size())) return f;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points.point(i).group == group) f += values.segment<2>(2 * static_cast<index_type>(i));
  return f;
}

}  // namespace ephyra::coupling
