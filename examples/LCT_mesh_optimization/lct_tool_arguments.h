// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef LCT_TOOL_ARGUMENTS_H
#define LCT_TOOL_ARGUMENTS_H

// Numbers on the command lines of the tools (lct_mesh_2, lct_remesh_surface, lct_mesh_3,
// lct_adapt): the whole argument must be a finite number; counts must be whole numbers in range
// (2.5 or 1e30 is refused, not truncated or converted with undefined behaviour). And the time
// left of the progress lines.

#include <CGAL/LCT/Exceptions.h>

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <string>

namespace lct_tool {

inline double parse_number(const std::string& s, const std::string& what)
{
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if(s.empty() || end == s.c_str() || *end != '\0' || !std::isfinite(v))
    throw CGAL::LCT::Invalid_input_error(what + ": '" + s + "' is not a number");
  return v;
}

/// a whole number in [lo, hi]
inline long long parse_count(const std::string& s, const std::string& what, long long lo, long long hi = 1000000000000000LL)
{
  const double v = parse_number(s, what);
  if(!(v >= double(lo) && v <= double(hi)) || v != std::floor(v))
    throw CGAL::LCT::Invalid_input_error(what + " must be a whole number in [" + std::to_string(lo) + ", " +
                                         std::to_string(hi) + "], not '" + s + "'");
  return (long long)v;
}

/// ", ~S s left" for a progress line (Iteration_info::seconds_left; nothing while unknown)
inline std::string time_left(double s)
{
  if(!(s >= 0)) return "";
  std::ostringstream o;
  if(s >= 120) o << ", ~" << std::llround(s / 60) << " min left";
  else if(s >= 10) o << ", ~" << std::llround(s) << " s left";
  else o << ", ~" << std::fixed << std::setprecision(1) << s << " s left";
  return o.str();
}

} // namespace lct_tool

#endif // LCT_TOOL_ARGUMENTS_H
