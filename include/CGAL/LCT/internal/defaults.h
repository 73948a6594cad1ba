// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_DEFAULTS_H
#define CGAL_LCT_INTERNAL_DEFAULTS_H

// The one table of the named parameters' defaults. The option structs (Optimizer_options,
// Tet_options), the named-parameter readers (options_from_np, volume_options_from_np,
// remesh_surface_impl) and the command-line tools take their defaults from here; the manual's
// table of defaults (doc/LCT_mesh_optimization/defaults.md) is checked against it by the test
// Defaults.ManualTableMatchesHeader.

#include <cstddef>

namespace CGAL {
namespace LCT {
namespace internal {
namespace defaults {

// ---- every domain (2D and surfaces; volumes override the three marked below)
constexpr double convergence_ratio = 0.02;      // mean of the largest 1/500 metric moves
constexpr double vertex_freeze_bound = 0.01;    // metric move below which a vertex freezes
constexpr bool freeze = true;
constexpr double target_edge_length = 1.;       // L (volumes: volume_target_edge_length)
constexpr double edge_length_ratio = 1.3;       // beta (volumes: volume_edge_length_ratio; the paper: 1.5)
constexpr double quality_guard = 0.3;           // (volumes: volume_quality_guard)
constexpr double flip_area_floor = 1e-8;        // relative to the bounding-box area / volume
constexpr double valence_flip_tolerance = 1.;   // < 0 disables the valence flips
constexpr double min_quality_target = 0.7;      // worst-element pass below this xi; 0 disables it
constexpr double maximum_running_time = 0.;     // seconds, 0 = none
constexpr int number_of_iterations = 0;         // outer iterations, 0 = automatic cap
constexpr int automatic_iteration_cap = 1000;   // the cap number_of_iterations = 0 means
constexpr int max_inner_iterations = 100;       // relax+flip sweeps per outer iteration
constexpr int max_regularisation_iterations = 200; // outer iterations with split/collapse
// the largest vertex count a run may reach (about 10 GB: 2D and surfaces take about 0.4 KB per
// vertex, volumes about 2 KB); a metric whose estimate exceeds it is refused before any
// allocation, and the split pass stops there
constexpr std::size_t maximum_number_of_vertices = 20000000; // (volumes: volume_maximum_number_of_vertices)
constexpr int number_of_threads = 1;              // 1: sequential; >= 2 (0: every hardware thread): the parallel schedule
constexpr int parallel_block_size = 1024;         // vertex slots per block of the parallel sweep (internal)
constexpr double post_pass_share = 0.1;            // of time_limit, kept for the worst-element pass (volumes below)
// 2D start meshes (internal): boundaries of up to this many points are inserted into the
// constrained Delaunay triangulation in their order along the loops, longer ones spatially
// sorted (build_mesh_from_polygon)
constexpr std::size_t ordered_boundary_insertion = 8192;

// ---- surfaces
constexpr double surface_geometric_tolerance = 1e-4; // relative to the bounding-box diagonal
constexpr double feature_angle = 60.;                 // degrees (surfaces and volumes)
// feature chains are continued through the weaker creases that carry them on (detect_feature_edges):
// an edge bent by at least this share of the feature angle, turning at most feature_chain_turn from
// the chain, and not meeting another chain's edge at less than feature_chain_wedge (internal;
// measured on the hand, the rocker arm, fandisk and fertility: see the manual, Surface fidelity)
constexpr double feature_chain_weak_share = 0.45;
constexpr double feature_chain_turn = 25.;  // degrees
constexpr double feature_chain_wedge = 45.; // degrees

// ---- volumes
constexpr double volume_target_edge_length = 1.07; // calibrated on Figs. 14 and 15 (see the manual)
constexpr double volume_edge_length_ratio = 1.5;
constexpr double volume_quality_guard = 0.1;
constexpr double sliver_bound = 15.;               // degrees; 0 disables the sliver pass
constexpr double volume_geometric_tolerance = 3e-3; // relative to the bounding-box diagonal
constexpr int max_ring = 7;                        // largest edge-removal ring
constexpr int sliver_rounds = 6;
constexpr double rho_bound = 1.1;                  // radius-edge pass; 0 disables it
constexpr double rho_perturbation_bound = 1.0;
constexpr double rho_pass_min_dihedral = 20.;      // degrees
constexpr double flip_move_bound = 0.01;           // metric move after which a star is re-flipped
constexpr double worst_element_bound = 25.;        // degrees; 0 disables the worst-element pass
constexpr std::size_t volume_maximum_number_of_vertices = 5000000;
constexpr double volume_post_pass_share = 0.3;     // of time_limit, kept for the sliver and worst-element passes

} // namespace defaults
} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_DEFAULTS_H
