// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERPOLATED_METRIC_FIELD_2_H
#define CGAL_LCT_INTERPOLATED_METRIC_FIELD_2_H

// `Interpolated_metric_field_2` is `Interpolated_metric_field<2>`, defined with the 3D instance
#include <CGAL/LCT/Interpolated_metric_field.h>

#endif // CGAL_LCT_INTERPOLATED_METRIC_FIELD_2_H
