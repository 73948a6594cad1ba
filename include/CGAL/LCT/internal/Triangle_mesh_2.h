// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TRIANGLE_MESH_2_H
#define CGAL_LCT_INTERNAL_TRIANGLE_MESH_2_H
// The 2D working mesh: Triangle_mesh<2> (see Triangle_mesh.h)
#include <CGAL/LCT/internal/Triangle_mesh.h>
#endif
