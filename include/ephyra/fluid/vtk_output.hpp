// VTK XML output of the fluid: one ASCII .vtu (UnstructuredGrid, VTK_BIQUADRATIC_QUAD
// cells = type 28) per frame with velocity, pressure and vorticity, and a .pvd collection
// that lists the frames with their times, so a run opens in ParaView as an animation.
// A small fluid-specific writer (the general io/ writer was not available when written).
#pragma once

#include <array>
#include <cstddef>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "ephyra/errors.hpp"
#include "ephyra/types.hpp"

namespace ephyra::fluid {

namespace detail {

inline void write_biquadratic_vtu(const std::string& path, const std::vector<double>& px,
                                  const std::vector<double>& py,
                                  const std::vector<std::array<index_type, 9>>& cells,
                                  const std::vector<double>& ux, const std::vector<double>& uy,
                                  const std::vector<double>& pressure,
                                  const std::vector<double>& vorticity, double time) {
  std::ofstream out(path);
  if (!out) throw InvalidParameter("fluid.write_vtu path = \"" + path + "\": cannot open for writing");
  out.precision(17);
  const std::size_t np = px.size();
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <FieldData>\n"
      << "      <DataArray type=\"Float64\" Name=\"TIME\" NumberOfTuples=\"1\" format=\"ascii\">" << time
      << "</DataArray>\n"
      << "    </FieldData>\n"
      << "    <Piece NumberOfPoints=\"" << np << "\" NumberOfCells=\"" << cells.size() << "\">\n"
      << "      <PointData Vectors=\"velocity\" Scalars=\"pressure\">\n"
      << "        <DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < np; ++k) out << ux[k] << ' ' << uy[k] << " 0\n";
  out << "        </DataArray>\n"
      << "        <DataArray type=\"Float64\" Name=\"pressure\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < np; ++k) out << pressure[k] << '\n';
  out << "        </DataArray>\n"
      << "        <DataArray type=\"Float64\" Name=\"vorticity\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < np; ++k) out << vorticity[k] << '\n';
  out << "        </DataArray>\n"
      << "      </PointData>\n"
      << "      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < np; ++k) out << px[k] << ' ' << py[k] << " 0\n";
  out << "        </DataArray>\n"
      << "      </Points>\n"
      << "      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& c : cells) {
    for (std::size_t k = 0; k < 9; ++k) out << c[k] << (k + 1 < 9 ? ' ' : '\n');
  }
  out << "        </DataArray>\n"
      << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t e = 0; e < cells.size(); ++e) out << 9 * (e + 1) << '\n';
  out << "        </DataArray>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t e = 0; e < cells.size(); ++e) out << "28\n";
  out << "        </DataArray>\n"
      << "      </Cells>\n"
      << "    </Piece>\n"
      << "  </UnstructuredGrid>\n"
      << "</VTKFile>\n";
  if (!out) throw InvalidParameter("fluid.write_vtu path = \"" + path + "\": write failed");
}

}  // namespace detail

/// \brief A ParaView collection (.pvd) of frames; the file is rewritten on every add so
/// that a run stopped early still opens.
class PvdCollection {
 public:
  explicit PvdCollection(std::string path) : m_path(std::move(path)) {}

  /// \brief Registers a frame file (path as written into the .pvd, usually relative to it).
  void add(double time, const std::string& file) {
    m_frames.emplace_back(time, file);
    write();
  }
  [[nodiscard]] std::size_t size() const { return m_frames.size(); }
  [[nodiscard]] const std::string& path() const { return m_path; }

  void write() const {
    std::ofstream out(m_path);
    if (!out) throw InvalidParameter("pvd path = \"" + m_path + "\": cannot open for writing");
    out.precision(17);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const auto& [t, f] : m_frames)
      out << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
    out << "  </Collection>\n"
        << "</VTKFile>\n";
  }

 private:
  std::string m_path;
  std::vector<std::pair<double, std::string>> m_frames;
};

}  // namespace ephyra::fluid
