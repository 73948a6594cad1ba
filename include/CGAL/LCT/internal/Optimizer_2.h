// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_OPTIMIZER_2_H
#define CGAL_LCT_INTERNAL_OPTIMIZER_2_H
// The 2D driver Optimizer_2: Triangle_optimizer over Planar_geometry_2 (see Triangle_optimizer.h)
#include <CGAL/LCT/internal/Triangle_optimizer.h>
#endif
