// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_RETURN_CODE_NAME_H
#define CGAL_LCT_INTERNAL_RETURN_CODE_NAME_H

// The name of a Mesh_optimization_return_code, for the reports of the benchmarks and the Python module.

#include <CGAL/Mesh_optimization_return_code.h>

namespace CGAL {
namespace LCT {
namespace internal {

inline const char* return_code_name(Mesh_optimization_return_code rc)
{
  switch(rc) {
  case BOUND_REACHED: return "BOUND_REACHED";
  case TIME_LIMIT_REACHED: return "TIME_LIMIT_REACHED";
  case CANT_IMPROVE_ANYMORE: return "CANT_IMPROVE_ANYMORE";
  case CONVERGENCE_REACHED: return "CONVERGENCE_REACHED";
  case MAX_ITERATION_NUMBER_REACHED: return "MAX_ITERATION_NUMBER_REACHED";
  case ALL_VERTICES_FROZEN: return "ALL_VERTICES_FROZEN";
  default: return "MESH_OPTIMIZATION_UNKNOWN_ERROR";
  }
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_RETURN_CODE_NAME_H
