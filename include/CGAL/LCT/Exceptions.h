// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_EXCEPTIONS_H
#define CGAL_LCT_EXCEPTIONS_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTRef
  Thrown when user input is invalid: a NaN or non-SPD metric tensor, an inverted or degenerate
  input element, a self-intersecting or open boundary polygon, an empty or zero-area domain, an
  unknown metric name. The message names the offending element.
*/
class Invalid_input_error : public std::invalid_argument
{
public:
  explicit Invalid_input_error(const std::string& what) : std::invalid_argument(what) {}
};

/*!
  \ingroup PkgLCTRef
  Thrown when a file cannot be opened or is malformed (truncated, bad keyword, count mismatch,
  index out of range). The message names the file and, where known, the line.
*/
class File_format_error : public Invalid_input_error
{
public:
  File_format_error(const std::string& file, long line, const std::string& what)
    : Invalid_input_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what),
      m_file(file), m_line(line)
  {}
  const std::string& file() const { return m_file; }
  /// 1-based line number, or 0 when unknown
  long line() const { return m_line; }

private:
  std::string m_file;
  long m_line;
};

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_EXCEPTIONS_H
