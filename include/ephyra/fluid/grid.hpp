// Tensor-product rectangular grid of the Taylor–Hood fluid: element edges along x
// and y given as (possibly graded) coordinate lines, and helpers that build lines
// refined toward a box (the region a swimmer's lappets sweep) with geometric growth.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "ephyra/errors.hpp"
#include "ephyra/types.hpp"

namespace ephyra::fluid {

namespace detail {

inline void validate_lines(const std::vector<double>& lines, const char* name) {
  if (lines.size() < 2) {
    std::ostringstream os;
    os << name << " has " << lines.size() << " node lines: must have >= 2 (one element)";
    throw InvalidParameter(os.str());
  }
  const double length = lines.back() - lines.front();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!std::isfinite(lines[i])) {
      std::ostringstream os;
      os << name << "[" << i << "] = " << lines[i] << ": must be finite";
      throw InvalidParameter(os.str());
    }
    if (i > 0 && !(lines[i] - lines[i - 1] > 1e-12 * std::abs(length))) {
      std::ostringstream os;
      os.precision(15);
      os << name << "[" << i << "] = " << lines[i] << " after " << name << "[" << i - 1
         << "] = " << lines[i - 1] << ": node lines must be strictly increasing (no degenerate elements)";
      throw InvalidParameter(os.str());
    }
  }
}

// Sizes growing geometrically from `first` by `growth`, capped at `cap`, that fill
// `length` exactly (the whole sequence is rescaled by a factor close to 1).
inline std::vector<double> growing_sizes(double length, double first, double cap, double growth) {
  std::vector<double> sizes;
  if (length <= 0) return sizes;
  double sum = 0;
  double h = first;
  while (sum < length) {
    h = std::min(h * growth, cap);
    sizes.push_back(h);
    sum += h;
  }
  // Overshoot: either drop the last cell (if that leaves less overshoot) or shrink all.
  if (sizes.size() > 1 && (sum - length) > 0.5 * sizes.back()) {
    sum -= sizes.back();
    sizes.pop_back();
  }
  const double scale = length / sum;
  for (double& s : sizes) s *= scale;
  return sizes;
}

}  // namespace detail

/// \brief `cells + 1` equally spaced coordinates from `lo` to `hi`.
inline std::vector<double> uniform_lines(double lo, double hi, int cells) {
  require_finite("uniform_lines.lo", lo, "m");
  require_finite("uniform_lines.hi", hi, "m");
  require_at_least("uniform_lines.cells", cells, 1);
  if (!(hi > lo)) {
    std::ostringstream os;
    os << "uniform_lines.hi = " << hi << " m: must be > uniform_lines.lo = " << lo << " m";
    throw InvalidParameter(os.str());
  }
  std::vector<double> x(static_cast<std::size_t>(cells) + 1);
  for (int i = 0; i <= cells; ++i) x[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / cells;
  x.back() = hi;
  return x;
}

/// \brief Parameters of a node-line family refined toward an interval [fine_lo, fine_hi].
///
/// Inside the interval the spacing is uniform and at most `fine_size`; outside it grows
/// geometrically by `growth` per cell up to `coarse_size`, so that the lines end exactly
/// at `lo` and `hi`.
struct GradedLineParameters {
  double lo = 0.0;            ///< domain start (m)
  double hi = 1.0;            ///< domain end (m)
  double fine_lo = 0.25;      ///< start of the refined interval (m), clamped to [lo, hi]
  double fine_hi = 0.75;      ///< end of the refined interval (m), clamped to [lo, hi]
  double fine_size = 0.05;    ///< largest spacing inside the refined interval (m)
  double coarse_size = 0.2;   ///< largest spacing anywhere (m)
  double growth = 1.2;        ///< ratio of neighbouring spacings outside, >= 1

  void validate() const {
    require_finite("graded_line.lo", lo, "m");
    require_finite("graded_line.hi", hi, "m");
    if (!(hi > lo)) {
      std::ostringstream os;
      os << "graded_line.hi = " << hi << " m: must be > graded_line.lo = " << lo << " m";
      throw InvalidParameter(os.str());
    }
    require_finite("graded_line.fine_lo", fine_lo, "m");
    require_finite("graded_line.fine_hi", fine_hi, "m");
    if (!(std::min(fine_hi, hi) > std::max(fine_lo, lo))) {
      std::ostringstream os;
      os << "graded_line.fine_hi = " << fine_hi << " m: the refined interval [" << fine_lo << ", "
         << fine_hi << "] must overlap [" << lo << ", " << hi << "] with positive length";
      throw InvalidParameter(os.str());
    }
    require_positive("graded_line.fine_size", fine_size, "m");
    require_positive("graded_line.coarse_size", coarse_size, "m");
    if (coarse_size < fine_size) {
      std::ostringstream os;
      os << "graded_line.coarse_size = " << coarse_size << " m: must be >= fine_size = " << fine_size << " m";
      throw InvalidParameter(os.str());
    }
    require_in_range("graded_line.growth", growth, 1.0, 10.0);
  }
};

/// \brief Node lines refined toward [fine_lo, fine_hi] with geometric growth outside.
inline std::vector<double> graded_lines(const GradedLineParameters& p) {
  p.validate();
  const double a = std::max(p.fine_lo, p.lo);
  const double b = std::min(p.fine_hi, p.hi);
  const int n_fine = std::max(1, static_cast<int>(std::ceil((b - a) / p.fine_size - 1e-9)));
  const double h = (b - a) / n_fine;
  std::vector<double> x;
  const auto left = detail::growing_sizes(a - p.lo, h, p.coarse_size, p.growth);
  double pos = a;
  std::vector<double> left_lines;
  for (double s : left) {
    pos -= s;
    left_lines.push_back(pos);
  }
  for (auto it = left_lines.rbegin(); it != left_lines.rend(); ++it) x.push_back(*it);
  if (!x.empty()) x.front() = p.lo;
  for (int i = 0; i <= n_fine; ++i) x.push_back(a + (b - a) * i / n_fine);
  const auto right = detail::growing_sizes(p.hi - b, h, p.coarse_size, p.growth);
  pos = b;
  for (double s : right) {
    pos += s;
    x.push_back(pos);
  }
  x.back() = p.hi;
  return x;
}

/// \brief Index of the cell [lines[i], lines[i+1]] holding `value`, or -1 if outside.
/// A point on an interior line belongs to the cell on its right; the last line to the last cell.
inline int locate_cell(const std::vector<double>& lines, double value) {
  const double tol = 1e-12 * (lines.back() - lines.front());
  if (!(value >= lines.front() - tol) || !(value <= lines.back() + tol)) return -1;
  const auto it = std::upper_bound(lines.begin(), lines.end(), value);
  int i = static_cast<int>(it - lines.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(lines.size()) - 2);
}

/// \brief A tensor-product grid of rectangular elements, node lines per axis.
///
/// Element (i, j) spans [x_i, x_{i+1}] x [y_j, y_{j+1}]. Coordinates are those of the
/// grid's own (co-moving) frame; the fluid adds the frame offset to reach the lab frame.
class RectilinearGrid {
 public:
  RectilinearGrid() = default;
  RectilinearGrid(std::vector<double> x_lines, std::vector<double> y_lines)
      : m_x(std::move(x_lines)), m_y(std::move(y_lines)) {
    detail::validate_lines(m_x, "grid.x_lines");
    detail::validate_lines(m_y, "grid.y_lines");
  }

  /// \brief Uniform grid of nx x ny elements on [x0, x1] x [y0, y1].
  static RectilinearGrid uniform(double x0, double x1, int nx, double y0, double y1, int ny) {
    return RectilinearGrid(uniform_lines(x0, x1, nx), uniform_lines(y0, y1, ny));
  }

  [[nodiscard]] const std::vector<double>& x_lines() const { return m_x; }
  [[nodiscard]] const std::vector<double>& y_lines() const { return m_y; }
  [[nodiscard]] int elements_x() const { return static_cast<int>(m_x.size()) - 1; }
  [[nodiscard]] int elements_y() const { return static_cast<int>(m_y.size()) - 1; }
  [[nodiscard]] int num_elements() const { return elements_x() * elements_y(); }
  [[nodiscard]] double x_min() const { return m_x.front(); }
  [[nodiscard]] double x_max() const { return m_x.back(); }
  [[nodiscard]] double y_min() const { return m_y.front(); }
  [[nodiscard]] double y_max() const { return m_y.back(); }
  [[nodiscard]] double width(int i) const { return m_x[static_cast<std::size_t>(i) + 1] - m_x[static_cast<std::size_t>(i)]; }
  [[nodiscard]] double height(int j) const { return m_y[static_cast<std::size_t>(j) + 1] - m_y[static_cast<std::size_t>(j)]; }

  /// \brief Coordinate of velocity (Q2) node line k along x: even k on an element edge, odd k a midpoint.
  [[nodiscard]] double node_x(int k) const { return line_node(m_x, k); }
  [[nodiscard]] double node_y(int k) const { return line_node(m_y, k); }

  /// \brief Element column/row holding a frame-coordinate value, -1 outside.
  [[nodiscard]] int locate_x(double x) const { return locate_cell(m_x, x); }
  [[nodiscard]] int locate_y(double y) const { return locate_cell(m_y, y); }

 private:
  static double line_node(const std::vector<double>& lines, int k) {
    const auto i = static_cast<std::size_t>(k / 2);
    if (k % 2 == 0) return lines[i];
    return 0.5 * (lines[i] + lines[i + 1]);
  }
  std::vector<double> m_x;
  std::vector<double> m_y;
};

}  // namespace ephyra::fluid
