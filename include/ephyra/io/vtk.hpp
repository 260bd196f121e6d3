// VTK XML output for ParaView: one unstructured-grid file (.vtu) per frame and a
// .pvd collection of (time, file). Format: "VTK XML Formats" of the VTK User's Guide
// (UnstructuredGrid, DataArray, Collection); cell type ids from vtkCellType.h.
#pragma once

#include <array>
#include <bit>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "ephyra/errors.hpp"
#include "ephyra/io/detail/xml.hpp"
#include "ephyra/types.hpp"

namespace ephyra::io {

/// \brief VTK cell type ids (the values of vtkCellType.h) for the cells ephyra writes.
/// Node order is VTK's: corners counter-clockwise, then edge midpoints (edge 0-1, 1-2,
/// 2-3, 3-0), then the centre (biquadratic quad).
enum class VtkCellType : std::uint8_t {
  vertex = 1,
  line = 3,
  poly_line = 4,
  triangle = 5,
  quad = 9,
  quadratic_triangle = 22,
  quadratic_quad = 23,
  biquadratic_quad = 28,
};

/// \brief Number of nodes of a fixed-size cell type; 0 for the variable-size poly_line.
[[nodiscard]] constexpr int nodes_per_cell(VtkCellType type) noexcept {
  switch (type) {
    case VtkCellType::vertex: return 1;
    case VtkCellType::line: return 2;
    case VtkCellType::poly_line: return 0;
    case VtkCellType::triangle: return 3;
    case VtkCellType::quad: return 4;
    case VtkCellType::quadratic_triangle: return 6;
    case VtkCellType::quadratic_quad: return 8;
    case VtkCellType::biquadratic_quad: return 9;
  }
  return -1;
}

/// \brief How DataArray values are stored in the file.
///
/// `base64` (the default) is VTK's inline binary format: each array is the base64 text of
/// a UInt64 byte count followed by the raw little/big-endian values. It keeps every bit of
/// a double, is about 2.3x smaller than 17-digit ASCII and cheaper to write, and the file
/// stays well-formed XML (the "appended raw" format is a little faster but puts raw bytes
/// inside the XML, which XML tools reject). `ascii` writes the shortest decimal that
/// round-trips exactly (std::to_chars): for reading by eye and for debugging.
enum class VtkEncoding { ascii, base64 };

/// \brief Non-owning strided view of a real (rows x cols) array:
/// value(i, c) = data[i * row_stride + c * col_stride]. Make one with io::field(array).
struct FieldView {
  const double* data = nullptr;
  index_type rows = 0;
  index_type cols = 0;
  index_type row_stride = 0;
  index_type col_stride = 0;
  [[nodiscard]] double operator()(index_type i, index_type c) const noexcept {
    return data[i * row_stride + c * col_stride];
  }
};

namespace detail {

/// Non-owning strided view of an integer array of any integer type (read as int64).
struct IndexView {
  const void* data = nullptr;
  std::int64_t (*read)(const void*, index_type) = nullptr;
  index_type rows = 0;
  index_type cols = 0;
  index_type row_stride = 0;
  index_type col_stride = 0;
  [[nodiscard]] std::int64_t operator()(index_type i, index_type c) const noexcept {
    return read(data, i * row_stride + c * col_stride);
  }
};

template <class T>
std::int64_t read_integer(const void* p, index_type k) {
  return static_cast<std::int64_t>(static_cast<const T*>(p)[k]);
}

template <class Derived>
FieldView field_view(const Eigen::DenseBase<Derived>& a) {
  static_assert(std::is_same_v<typename Derived::Scalar, double>,
                "ephyra::io: data arrays must hold double");
  static_assert(bool(Derived::Flags & Eigen::DirectAccessBit),
                "ephyra::io: pass an array that owns or views memory (Matrix, Map, Ref, block), "
                "not an expression; evaluate it into a matrix first");
  const auto& d = a.derived();
  return FieldView{d.data(), d.rows(), d.cols(), d.rowStride(), d.colStride()};
}

template <class Derived>
IndexView index_view(const Eigen::DenseBase<Derived>& a) {
  using T = typename Derived::Scalar;
  static_assert(std::is_integral_v<T>, "ephyra::io: connectivity must be an integer array");
  static_assert(bool(Derived::Flags & Eigen::DirectAccessBit),
                "ephyra::io: pass an array that owns or views memory, not an expression");
  const auto& d = a.derived();
  return IndexView{d.data(), &read_integer<T>, d.rows(), d.cols(), d.rowStride(), d.colStride()};
}

inline FieldView transposed(FieldView v) {
  std::swap(v.rows, v.cols);
  std::swap(v.row_stride, v.col_stride);
  return v;
}

inline IndexView transposed(IndexView v) {
  std::swap(v.rows, v.cols);
  std::swap(v.row_stride, v.col_stride);
  return v;
}

/// Shortest decimal text that reads back to the same double (std::to_chars, C++17).
inline std::string_view format_exact(double value, std::array<char, 32>& buffer) {
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return {buffer.data(), static_cast<std::size_t>(result.ptr - buffer.data())};
}

/// Streaming base64 encoder (RFC 4648 alphabet, '=' padding) into an ostream.
class Base64Encoder {
 public:
  explicit Base64Encoder(std::ostream& os) : m_os(os) {}

  void put(const void* bytes, std::size_t count) {
    const auto* p = static_cast<const unsigned char*>(bytes);
    for (std::size_t k = 0; k < count; ++k) {
      m_triple[m_filled++] = p[k];
      if (m_filled == 3) {
        encode_triple();
        if (m_out_size == m_out.size()) {
          m_os.write(m_out.data(), static_cast<std::streamsize>(m_out_size));
          m_out_size = 0;
        }
      }
    }
  }

  template <class T>
  void put_value(T value) {
    put(&value, sizeof(T));
  }

  /// Pads the last group and writes out what is buffered.
  void finish() {
    if (m_filled > 0) {
      const std::size_t filled = m_filled;
      for (std::size_t k = filled; k < 3; ++k) m_triple[k] = 0;
      encode_triple();
      for (std::size_t k = filled + 1; k < 4; ++k) m_out[m_out_size - 4 + k] = '=';
    }
    m_os.write(m_out.data(), static_cast<std::streamsize>(m_out_size));
    m_out_size = 0;
  }

 private:
  void encode_triple() {
    static constexpr char alphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const unsigned v = (unsigned(m_triple[0]) << 16) | (unsigned(m_triple[1]) << 8) | m_triple[2];
    m_out[m_out_size++] = alphabet[(v >> 18) & 63];
    m_out[m_out_size++] = alphabet[(v >> 12) & 63];
    m_out[m_out_size++] = alphabet[(v >> 6) & 63];
    m_out[m_out_size++] = alphabet[v & 63];
    m_filled = 0;
  }

  std::ostream& m_os;
  std::array<unsigned char, 3> m_triple{};
  std::size_t m_filled = 0;
  std::array<char, 4096> m_out{};  // a multiple of 4, flushed whenever full
  std::size_t m_out_size = 0;
};

/// Writes one DataArray element of n_values values produced by value(k) (k in [0, n)).
/// `vtk_type` is "Float64", "Int64" or "UInt8"; T is the matching C++ type.
template <class T, class Producer>
void write_data_array(std::ostream& os, VtkEncoding encoding, std::string_view vtk_type,
                      std::string_view name, int components, index_type n_values,
                      Producer&& value, bool field_data = false) {
  os << "        <DataArray type=\"" << vtk_type << "\" Name=\"" << xml_escape(name) << '"';
  if (components > 1) os << " NumberOfComponents=\"" << components << '"';
  if (field_data) os << " NumberOfTuples=\"" << n_values / components << '"';
  if (encoding == VtkEncoding::base64) {
    os << " format=\"binary\">\n          ";
    Base64Encoder enc(os);
    enc.put_value(static_cast<std::uint64_t>(n_values) * sizeof(T));
    for (index_type k = 0; k < n_values; ++k) enc.put_value(static_cast<T>(value(k)));
    enc.finish();
    os << '\n';
  } else {
    os << " format=\"ascii\">\n";
    std::array<char, 32> buffer{};
    const index_type per_line = components > 1 ? components : 6;
    for (index_type k = 0; k < n_values; ++k) {
      if (k % per_line == 0) os << "          ";
      if constexpr (std::is_floating_point_v<T>) {
        os << format_exact(static_cast<double>(value(k)), buffer);
      } else {
        os << static_cast<long long>(value(k));
      }
      os << ((k % per_line == per_line - 1 || k + 1 == n_values) ? '\n' : ' ');
    }
  }
  os << "        </DataArray>\n";
}

[[noreturn]] inline void throw_io(const std::string& what, const std::filesystem::path& path) {
  throw std::runtime_error("ephyra::io: " + what + " '" + path.string() + "'");
}

}  // namespace detail

/// \brief Builder and writer of one VTK XML unstructured-grid file (.vtu).
///
/// The writer holds non-owning views of the caller's arrays (nothing large is copied):
/// every array passed to it must stay alive and unchanged until write() returns. Arrays
/// are Eigen matrices, maps, blocks or Refs of double (any strides, either storage order),
/// laid out with one row per point/cell (n x c) or one column per point/cell (c x n,
/// e.g. Eigen::Matrix2Xd); when both readings fit, one row per point wins. A plain
/// temporary matrix is rejected at compile time, because it would dangle.
///
/// Points are 2D (z = 0 is written) or 3D. Data arrays have 1, 2 or 3 components;
/// 2-component vectors are written as 3 (z = 0) so ParaView treats them as vectors.
/// Every DataArray is Float64 (data), Int64 (connectivity, offsets) or UInt8 (types).
///
/// Typical frame of a run (grid nodes n x 2, Q2 cells n_cells x 9 in VTK order):
/// \code
///   io::VtuWriter frame;
///   frame.set_points(nodes).set_cells(cells, io::VtkCellType::biquadratic_quad).set_time(t)
///        .add_point_data("velocity", velocity)      // n x 2 (written as 3 components)
///        .add_point_data("pressure", pressure);     // n
///   const auto file = io::frame_file_name("fluid", k);
///   frame.write(out_dir / file);
///   pvd.add(t, out_dir / file);                      // io::PvdCollection pvd(out_dir / "fluid.pvd")
/// \endcode
class VtuWriter {
 public:
  /// \brief The nodes: n x 2, n x 3, 2 x n or 3 x n array of coordinates in m.
  template <class Derived>
  VtuWriter& set_points(const Eigen::DenseBase<Derived>& points) {
    auto v = detail::field_view(points);
    if (!(v.cols == 2 || v.cols == 3) && (v.rows == 2 || v.rows == 3)) v = detail::transposed(v);
    if (!(v.cols == 2 || v.cols == 3)) {
      throw InvalidParameter("vtu points: array is " + std::to_string(v.rows) + " x " +
                             std::to_string(v.cols) + ": must be n x 2, n x 3, 2 x n or 3 x n");
    }
    m_points = v;
    m_has_points = true;
    return *this;
  }

  /// \brief Cells of one fixed-size type: an integer array of node indices with one row
  /// (or one column) per cell, in VTK node order, e.g. n_cells x 9 for biquadratic quads.
  template <class Derived>
  VtuWriter& set_cells(const Eigen::DenseBase<Derived>& connectivity, VtkCellType type) {
    const int k = nodes_per_cell(type);
    if (k <= 0) {
      throw InvalidParameter("vtu cells: poly_line has no fixed node count: use set_mixed_cells "
                             "or set_polyline");
    }
    auto v = detail::index_view(connectivity);
    if (v.cols != k && v.rows == k) v = detail::transposed(v);
    if (v.cols != k) {
      throw InvalidParameter("vtu cells: connectivity is " + std::to_string(v.rows) + " x " +
                             std::to_string(v.cols) + ": must be n_cells x " + std::to_string(k) +
                             " (or " + std::to_string(k) + " x n_cells) for this cell type");
    }
    m_cells = CellMode::uniform;
    m_connectivity = v;
    m_uniform_type = type;
    return *this;
  }

  /// \brief Cells of mixed types in VTK's own layout: all node indices back to back,
  /// offsets[c] = one past the last node of cell c, types[c] = VTK cell type id.
  VtuWriter& set_mixed_cells(std::span<const std::int64_t> connectivity,
                             std::span<const std::int64_t> offsets,
                             std::span<const std::uint8_t> types) {
    if (offsets.size() != types.size()) {
      throw InvalidParameter("vtu mixed cells: offsets has " + std::to_string(offsets.size()) +
                             " entries and types " + std::to_string(types.size()) +
                             ": must be equal (one per cell)");
    }
    std::int64_t previous = 0;
    for (std::size_t c = 0; c < offsets.size(); ++c) {
      if (offsets[c] <= previous || offsets[c] > static_cast<std::int64_t>(connectivity.size())) {
        throw InvalidParameter("vtu mixed cells: offsets[" + std::to_string(c) + "] = " +
                               std::to_string(offsets[c]) +
                               ": must increase and not exceed the connectivity size " +
                               std::to_string(connectivity.size()));
      }
      previous = offsets[c];
    }
    if (!offsets.empty() && offsets.back() != static_cast<std::int64_t>(connectivity.size())) {
      throw InvalidParameter("vtu mixed cells: last offset = " + std::to_string(offsets.back()) +
                             ": must equal the connectivity size " +
                             std::to_string(connectivity.size()));
    }
    m_cells = CellMode::mixed;
    m_mixed_connectivity = connectivity;
    m_mixed_offsets = offsets;
    m_mixed_types = types;
    return *this;
  }

  /// \brief One VTK_POLY_LINE through all points in their order (a beam's centreline).
  VtuWriter& set_polyline() {
    m_cells = CellMode::polyline;
    return *this;
  }

  /// \brief One VTK_VERTEX per point (a point cloud, e.g. coupling points).
  VtuWriter& set_vertices() {
    m_cells = CellMode::vertices;
    return *this;
  }

  /// \brief Simulation time, written as the field "TimeValue" that ParaView reads.
  VtuWriter& set_time(double time) {
    require_finite("vtu time", time, "s");
    m_time = time;
    m_has_time = true;
    return *this;
  }

  /// \brief Point data: n_points x c or c x n_points (c = 1, 2, 3), or a vector of n_points.
  template <class Derived>
  VtuWriter& add_point_data(std::string name, const Eigen::DenseBase<Derived>& values) {
    m_point_data.push_back({std::move(name), detail::field_view(values)});
    return *this;
  }

  /// \brief Point data from contiguous interleaved values (x0, y0, x1, y1, ...).
  VtuWriter& add_point_data(std::string name, std::span<const double> values, int components = 1) {
    m_point_data.push_back({std::move(name), interleaved(values, components, "point data")});
    return *this;
  }

  /// \brief Point data from a view made by io::field().
  VtuWriter& add_point_data(std::string name, FieldView values) {
    m_point_data.push_back({std::move(name), values});
    return *this;
  }

  /// \brief Cell data: n_cells x c or c x n_cells (c = 1, 2, 3), or a vector of n_cells.
  template <class Derived>
  VtuWriter& add_cell_data(std::string name, const Eigen::DenseBase<Derived>& values) {
    m_cell_data.push_back({std::move(name), detail::field_view(values)});
    return *this;
  }

  /// \brief Cell data from a view made by io::field().
  VtuWriter& add_cell_data(std::string name, FieldView values) {
    m_cell_data.push_back({std::move(name), values});
    return *this;
  }

  /// \brief Cell data from contiguous interleaved values.
  VtuWriter& add_cell_data(std::string name, std::span<const double> values, int components = 1) {
    m_cell_data.push_back({std::move(name), interleaved(values, components, "cell data")});
    return *this;
  }

  // A plain temporary matrix would be destroyed before write(): refuse it.
  template <class S, int R, int C, int O, int MR, int MC>
  VtuWriter& set_points(Eigen::Matrix<S, R, C, O, MR, MC>&&) = delete;
  template <class S, int R, int C, int O, int MR, int MC>
  VtuWriter& set_cells(Eigen::Matrix<S, R, C, O, MR, MC>&&, VtkCellType) = delete;
  template <class S, int R, int C, int O, int MR, int MC>
  VtuWriter& add_point_data(std::string, Eigen::Matrix<S, R, C, O, MR, MC>&&) = delete;
  template <class S, int R, int C, int O, int MR, int MC>
  VtuWriter& add_cell_data(std::string, Eigen::Matrix<S, R, C, O, MR, MC>&&) = delete;

  /// \brief Number of points (0 before set_points).
  [[nodiscard]] index_type point_count() const noexcept { return m_has_points ? m_points.rows : 0; }

  /// \brief Number of cells implied by the cell description.
  [[nodiscard]] index_type cell_count() const noexcept {
    switch (m_cells) {
      case CellMode::none: return 0;
      case CellMode::uniform: return m_connectivity.rows;
      case CellMode::mixed: return static_cast<index_type>(m_mixed_offsets.size());
      case CellMode::polyline: return point_count() > 0 ? 1 : 0;
      case CellMode::vertices: return point_count();
    }
    return 0;
  }

  /// \brief Checks every array against the points and cells; throws InvalidParameter.
  void validate() const {
    if (!m_has_points) throw InvalidParameter("vtu: no points set (call set_points first)");
    const index_type n_points = point_count();
    const index_type n_cells = cell_count();
    if (m_cells == CellMode::uniform) {
      for (index_type c = 0; c < m_connectivity.rows; ++c) {
        for (index_type k = 0; k < m_connectivity.cols; ++k) check_node(m_connectivity(c, k), c);
      }
    } else if (m_cells == CellMode::mixed) {
      std::int64_t begin = 0;
      for (std::size_t c = 0; c < m_mixed_offsets.size(); ++c) {
        const auto type = static_cast<VtkCellType>(m_mixed_types[c]);
        const std::int64_t count = m_mixed_offsets[c] - begin;
        const int k = nodes_per_cell(type);
        if (k > 0 && count != k) {
          throw InvalidParameter("vtu mixed cells: cell " + std::to_string(c) + " of type " +
                                 std::to_string(int(m_mixed_types[c])) + " has " +
                                 std::to_string(count) + " nodes: must have " + std::to_string(k));
        }
        for (std::int64_t j = begin; j < m_mixed_offsets[c]; ++j) {
          check_node(m_mixed_connectivity[static_cast<std::size_t>(j)], static_cast<index_type>(c));
        }
        begin = m_mixed_offsets[c];
      }
    }
    check_arrays(m_point_data, n_points, "point data", "points");
    check_arrays(m_cell_data, n_cells, "cell data", "cells");
  }

  /// \brief Writes the .vtu file (validate() first). Throws std::runtime_error when the
  /// file cannot be written.
  void write(const std::filesystem::path& path, VtkEncoding encoding = VtkEncoding::base64) const {
    validate();
    std::ofstream os(path, std::ios::binary | std::ios::trunc);
    if (!os) detail::throw_io("cannot open for writing", path);
    write_to(os, encoding);
    os.close();
    if (!os) detail::throw_io("failed while writing", path);
  }

  /// \brief Writes the .vtu document to a stream (validate() first).
  void write_to(std::ostream& os, VtkEncoding encoding = VtkEncoding::base64) const {
    validate();
    const index_type n_points = point_count();
    const index_type n_cells = cell_count();
    const char* order = std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
    os << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"" << order
       << "\" header_type=\"UInt64\">\n"
       << "  <UnstructuredGrid>\n";
    if (m_has_time) {
      os << "    <FieldData>\n";
      detail::write_data_array<double>(os, encoding, "Float64", "TimeValue", 1, 1,
                                       [&](index_type) { return m_time; }, true);
      os << "    </FieldData>\n";
    }
    os << "    <Piece NumberOfPoints=\"" << n_points << "\" NumberOfCells=\"" << n_cells << "\">\n";
    write_arrays(os, encoding, "PointData", m_point_data, n_points);
    write_arrays(os, encoding, "CellData", m_cell_data, n_cells);

    os << "      <Points>\n";
    const FieldView p = m_points;
    detail::write_data_array<double>(os, encoding, "Float64", "Points", 3, 3 * n_points,
                                     [&](index_type k) {
                                       const index_type i = k / 3, c = k % 3;
                                       return c < p.cols ? p(i, c) : 0.0;
                                     });
    os << "      </Points>\n";

    os << "      <Cells>\n";
    write_cells(os, encoding, n_points);
    os << "      </Cells>\n";
    os << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  }

 private:
  enum class CellMode { none, uniform, mixed, polyline, vertices };
  struct NamedArray {
    std::string name;
    FieldView view;
  };

  static FieldView interleaved(std::span<const double> values, int components, const char* what) {
    if (components < 1 || components > 3) {
      throw InvalidParameter(std::string("vtu ") + what + ": components = " +
                             std::to_string(components) + ": must be in [1, 3]");
    }
    if (values.size() % static_cast<std::size_t>(components) != 0) {
      throw InvalidParameter(std::string("vtu ") + what + ": " + std::to_string(values.size()) +
                             " values: must be a multiple of components = " +
                             std::to_string(components));
    }
    return FieldView{values.data(), static_cast<index_type>(values.size()) / components, components,
                    components, 1};
  }

  void check_node(std::int64_t node, index_type cell) const {
    if (node < 0 || node >= point_count()) {
      throw InvalidParameter("vtu cells: cell " + std::to_string(cell) + " refers to node " +
                             std::to_string(node) + ": must be in [0, " +
                             std::to_string(point_count()) + ")");
    }
  }

  static void check_arrays(const std::vector<NamedArray>& arrays, index_type n, const char* what,
                           const char* entity) {
    for (std::size_t a = 0; a < arrays.size(); ++a) {
      const auto& arr = arrays[a];
      if (arr.name.empty()) throw InvalidParameter(std::string("vtu ") + what + ": empty name");
      for (std::size_t b = 0; b < a; ++b) {
        if (arrays[b].name == arr.name) {
          throw InvalidParameter(std::string("vtu ") + what + " '" + arr.name +
                                 "': name used twice");
        }
      }
      FieldView v = arr.view;
      if (v.rows != n && v.cols == n && v.rows >= 1 && v.rows <= 3) v = detail::transposed(v);
      if (v.rows != n || v.cols < 1 || v.cols > 3) {
        throw InvalidParameter(std::string("vtu ") + what + " '" + arr.name + "' is " +
                               std::to_string(arr.view.rows) + " x " +
                               std::to_string(arr.view.cols) + ": must be " + std::to_string(n) +
                               " x c or c x " + std::to_string(n) + " with c in [1, 3] (" +
                               std::to_string(n) + " " + entity + ")");
      }
    }
  }

  static void write_arrays(std::ostream& os, VtkEncoding encoding, const char* tag,
                           const std::vector<NamedArray>& arrays, index_type n) {
    if (arrays.empty()) return;
    os << "      <" << tag << ">\n";
    for (const auto& arr : arrays) {
      FieldView v = arr.view;
      if (v.rows != n) v = detail::transposed(v);
      const int written = v.cols == 2 ? 3 : static_cast<int>(v.cols);
      detail::write_data_array<double>(os, encoding, "Float64", arr.name, written, written * n,
                                       [&](index_type k) {
                                         const index_type i = k / written, c = k % written;
                                         return c < v.cols ? v(i, c) : 0.0;
                                       });
    }
    os << "      </" << tag << ">\n";
  }

  void write_cells(std::ostream& os, VtkEncoding encoding, index_type n_points) const {
    using detail::write_data_array;
    switch (m_cells) {
      case CellMode::none:
        write_data_array<std::int64_t>(os, encoding, "Int64", "connectivity", 1, 0,
                                       [](index_type) { return 0; });
        write_data_array<std::int64_t>(os, encoding, "Int64", "offsets", 1, 0,
                                       [](index_type) { return 0; });
        write_data_array<std::uint8_t>(os, encoding, "UInt8", "types", 1, 0,
                                       [](index_type) { return 0; });
        break;
      case CellMode::uniform: {
        const auto& c = m_connectivity;
        const index_type k = c.cols;
        write_data_array<std::int64_t>(os, encoding, "Int64", "connectivity", 1, c.rows * k,
                                       [&](index_type j) { return c(j / k, j % k); });
        write_data_array<std::int64_t>(os, encoding, "Int64", "offsets", 1, c.rows,
                                       [&](index_type j) { return (j + 1) * k; });
        const auto type = static_cast<std::uint8_t>(m_uniform_type);
        write_data_array<std::uint8_t>(os, encoding, "UInt8", "types", 1, c.rows,
                                       [&](index_type) { return type; });
        break;
      }
      case CellMode::mixed:
        write_data_array<std::int64_t>(
            os, encoding, "Int64", "connectivity", 1,
            static_cast<index_type>(m_mixed_connectivity.size()),
            [&](index_type j) { return m_mixed_connectivity[static_cast<std::size_t>(j)]; });
        write_data_array<std::int64_t>(
            os, encoding, "Int64", "offsets", 1, static_cast<index_type>(m_mixed_offsets.size()),
            [&](index_type j) { return m_mixed_offsets[static_cast<std::size_t>(j)]; });
        write_data_array<std::uint8_t>(
            os, encoding, "UInt8", "types", 1, static_cast<index_type>(m_mixed_types.size()),
            [&](index_type j) { return m_mixed_types[static_cast<std::size_t>(j)]; });
        break;
      case CellMode::polyline: {
        const index_type n_cells = n_points > 0 ? 1 : 0;
        write_data_array<std::int64_t>(os, encoding, "Int64", "connectivity", 1, n_points,
                                       [](index_type j) { return j; });
        write_data_array<std::int64_t>(os, encoding, "Int64", "offsets", 1, n_cells,
                                       [&](index_type) { return n_points; });
        write_data_array<std::uint8_t>(os, encoding, "UInt8", "types", 1, n_cells, [](index_type) {
          return static_cast<std::uint8_t>(VtkCellType::poly_line);
        });
        break;
      }
      case CellMode::vertices:
        write_data_array<std::int64_t>(os, encoding, "Int64", "connectivity", 1, n_points,
                                       [](index_type j) { return j; });
        write_data_array<std::int64_t>(os, encoding, "Int64", "offsets", 1, n_points,
                                       [](index_type j) { return j + 1; });
        write_data_array<std::uint8_t>(os, encoding, "UInt8", "types", 1, n_points, [](index_type) {
          return static_cast<std::uint8_t>(VtkCellType::vertex);
        });
        break;
    }
  }

  FieldView m_points{};
  bool m_has_points = false;
  CellMode m_cells = CellMode::none;
  detail::IndexView m_connectivity{};
  VtkCellType m_uniform_type = VtkCellType::vertex;
  std::span<const std::int64_t> m_mixed_connectivity{};
  std::span<const std::int64_t> m_mixed_offsets{};
  std::span<const std::uint8_t> m_mixed_types{};
  double m_time = 0.0;
  bool m_has_time = false;
  std::vector<NamedArray> m_point_data;
  std::vector<NamedArray> m_cell_data;
};

/// \brief A non-owning view of an Eigen array (any strides, either storage order), for
/// write_polyline_vtu's field list and VtuWriter's FieldView overloads.
template <class Derived>
[[nodiscard]] FieldView field(const Eigen::DenseBase<Derived>& values) {
  return detail::field_view(values);
}

/// \brief Writes a beam centreline as one VTK_POLY_LINE with node data.
/// \param positions node positions, n x 2 (or 2 x n, n x 3, 3 x n), in m
/// \param node_data {name, io::field(array)} pairs of node fields, e.g. {"velocity", field(v)}
/// \param time simulation time in s (written as "TimeValue")
template <class Derived>
void write_polyline_vtu(const std::filesystem::path& path, const Eigen::DenseBase<Derived>& positions,
                        std::initializer_list<std::pair<std::string, FieldView>> node_data = {},
                        double time = 0.0, VtkEncoding encoding = VtkEncoding::base64) {
  VtuWriter writer;
  writer.set_points(positions).set_polyline().set_time(time);
  for (const auto& [name, view] : node_data) writer.add_point_data(name, view);
  writer.write(path, encoding);
}

/// \brief A ParaView collection (.pvd) of (time, dataset file) entries.
///
/// The whole file is rewritten on every add(), to a temporary file that then replaces the
/// old one, so the collection on disk is complete, well-formed XML after each add — an
/// aborted run still opens in ParaView with every frame written so far.
class PvdCollection {
 public:
  /// \brief Starts an empty collection at `path` (written immediately).
  explicit PvdCollection(std::filesystem::path path) : m_path(std::move(path)) { flush(); }

  /// \brief Adds a dataset at `time` and rewrites the file. `dataset` is stored relative
  /// to the .pvd's folder when it lies inside it (ParaView resolves entries that way).
  void add(double time, const std::filesystem::path& dataset) {
    require_finite("pvd time", time, "s");
    std::filesystem::path file = dataset;
    if (file.has_parent_path()) {
      const auto base = m_path.has_parent_path() ? m_path.parent_path() : std::filesystem::path(".");
      std::error_code ec;
      const auto rel = std::filesystem::proximate(dataset, base, ec);
      if (!ec) file = rel;
    }
    m_entries.push_back({time, file.generic_string()});
    flush();
  }

  /// \brief Number of datasets listed.
  [[nodiscard]] std::size_t size() const noexcept { return m_entries.size(); }

  /// \brief The .pvd file's path.
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return m_path; }

  /// \brief The collection document as text.
  [[nodiscard]] std::string to_string() const {
    std::ostringstream os;
    std::array<char, 32> buffer{};
    os << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"Collection\" version=\"1.0\">\n"
       << "  <Collection>\n";
    for (const auto& e : m_entries) {
      os << "    <DataSet timestep=\"" << detail::format_exact(e.time, buffer)
         << "\" part=\"0\" file=\"" << detail::xml_escape(e.file) << "\"/>\n";
    }
    os << "  </Collection>\n</VTKFile>\n";
    return os.str();
  }

 private:
  struct Entry {
    double time;
    std::string file;
  };

  void flush() const {
    std::filesystem::path tmp = m_path;
    tmp += ".tmp";
    {
      std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
      if (!os) detail::throw_io("cannot open for writing", tmp);
      os << to_string();
      os.close();
      if (!os) detail::throw_io("failed while writing", tmp);
    }
    std::error_code ec;
    std::filesystem::rename(tmp, m_path, ec);
    if (ec) detail::throw_io("cannot replace (" + ec.message() + ")", m_path);
  }

  std::filesystem::path m_path;
  std::vector<Entry> m_entries;
};

/// \brief "prefix_000042.vtu": zero-padded frame file names that sort in time order.
[[nodiscard]] inline std::string frame_file_name(std::string_view prefix, std::size_t frame,
                                                 std::string_view extension = ".vtu") {
  std::string digits = std::to_string(frame);
  if (digits.size() < 6) digits.insert(0, 6 - digits.size(), '0');
  return std::string(prefix) + "_" + digits + std::string(extension);
}

}  // namespace ephyra::io
