// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_IO_VTU_H
#define CGAL_LCT_IO_VTU_H

#include <CGAL/LCT/Exceptions.h>

#include <array>
#include <cstddef>
#include <fstream>
#include <locale>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCT {
namespace IO {

namespace internal {

inline std::string vtu_xml_escape(const std::string& s)
{
  std::string r;
  for(char c : s) {
    switch(c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      case '\'': r += "&apos;"; break;
      default:
        r += (static_cast<unsigned char>(c) < 32) ? '_' : c;
    }
  }
  return r;
}

} // namespace internal

/*!
  \ingroup PkgLCTIO
  Writes an ASCII VTK XML UnstructuredGrid (`.vtu`) file. Points are 3D (pad z = 0 for 2D
  meshes); each cell is a triangle (3 indices, VTK type 5) or a tetrahedron (4 indices, VTK type
  10), with 0-based point indices. Each scalar field is written as a Float64 `DataArray` and must
  have one value per cell (`cell_scalars`) or per point (`point_scalars`).
  \throws Invalid_input_error if a cell has a size other than 3 or 4, a point index is out of
  range, or a field's size does not match.
  \throws File_format_error(filename, 0, "cannot open for writing") when the file cannot be written.
*/
inline void write_vtu(const std::string& filename,
                      const std::vector<std::array<double, 3>>& points,
                      const std::vector<std::vector<int>>& cells,
                      const std::vector<std::pair<std::string, std::vector<double>>>& cell_scalars = {},
                      const std::vector<std::pair<std::string, std::vector<double>>>& point_scalars = {})
{
  const std::size_t np = points.size();
  for(std::size_t i = 0; i < cells.size(); ++i) {
    const std::vector<int>& c = cells[i];
    if(c.size() != 3 && c.size() != 4)
      throw Invalid_input_error("write_vtu: cell " + std::to_string(i) + " has " + std::to_string(c.size()) +
                                " vertices (3 or 4 expected)");
    for(int v : c)
      if(v < 0 || static_cast<std::size_t>(v) >= np)
        throw Invalid_input_error("write_vtu: cell " + std::to_string(i) + " has point index " +
                                  std::to_string(v) + " out of range (" + std::to_string(np) + " points)");
  }
  for(const auto& f : cell_scalars)
    if(f.second.size() != cells.size())
      throw Invalid_input_error("write_vtu: cell field '" + f.first + "' has " + std::to_string(f.second.size()) +
                                " values for " + std::to_string(cells.size()) + " cells");
  for(const auto& f : point_scalars)
    if(f.second.size() != np)
      throw Invalid_input_error("write_vtu: point field '" + f.first + "' has " + std::to_string(f.second.size()) +
                                " values for " + std::to_string(np) + " points");

  std::ofstream out(filename, std::ios::out | std::ios::trunc);
  if(!out)
    throw File_format_error(filename, 0, "cannot open for writing");
  out.imbue(std::locale::classic());
  out.precision(17);

  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << np << "\" NumberOfCells=\"" << cells.size() << "\">\n";

  auto write_fields = [&out](const char* tag, const std::vector<std::pair<std::string, std::vector<double>>>& fields) {
    if(fields.empty())
      return;
    out << "      <" << tag << " Scalars=\"" << internal::vtu_xml_escape(fields.front().first) << "\">\n";
    for(const auto& f : fields) {
      out << "        <DataArray type=\"Float64\" Name=\"" << internal::vtu_xml_escape(f.first)
          << "\" NumberOfComponents=\"1\" format=\"ascii\">\n";
      for(std::size_t i = 0; i < f.second.size(); ++i)
        out << (i % 8 == 0 ? "          " : " ") << f.second[i] << ((i % 8 == 7 || i + 1 == f.second.size()) ? "\n" : "");
      out << "        </DataArray>\n";
    }
    out << "      </" << tag << ">\n";
  };
  write_fields("PointData", point_scalars);
  write_fields("CellData", cell_scalars);

  out << "      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for(const auto& p : points)
    out << "          " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  out << "        </DataArray>\n"
      << "      </Points>\n"
      << "      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for(const auto& c : cells) {
    out << "         ";
    for(int v : c)
      out << ' ' << v;
    out << '\n';
  }
  out << "        </DataArray>\n"
      << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  long long offset = 0;
  for(std::size_t i = 0; i < cells.size(); ++i) {
    offset += static_cast<long long>(cells[i].size());
    out << (i % 16 == 0 ? "          " : " ") << offset << ((i % 16 == 15 || i + 1 == cells.size()) ? "\n" : "");
  }
  out << "        </DataArray>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for(std::size_t i = 0; i < cells.size(); ++i)
    out << (i % 32 == 0 ? "          " : " ") << (cells[i].size() == 3 ? 5 : 10)
        << ((i % 32 == 31 || i + 1 == cells.size()) ? "\n" : "");
  out << "        </DataArray>\n"
      << "      </Cells>\n"
      << "    </Piece>\n"
      << "  </UnstructuredGrid>\n"
      << "</VTKFile>\n";
  out.flush();
  if(!out)
    throw File_format_error(filename, 0, "write error");
}

} // namespace IO
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_IO_VTU_H
