// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
//
// The package's named parameters. Our pack is-a CGAL::Named_function_parameters and regenerates
// every chain member from CGAL's X-macro file plus ours, so CGAL's and our names mix in any order:
//   namespace lct = CGAL::LCT::parameters;
//   lct::edge_length_ratio(1.5).time_limit(10).number_of_iterations(20)
// (CGAL's X-macro file included twice below has no include guard; this file has one.)
#ifndef CGAL_LCT_NAMED_FUNCTION_PARAMETERS_H
#define CGAL_LCT_NAMED_FUNCTION_PARAMETERS_H
#include <CGAL/Named_function_parameters.h>
#define CGAL_LCT_OWN_NP(X) /* (tag type, tag value, function name): new to this package */ \
  X(edge_length_ratio_t,  edge_length_ratio,  edge_length_ratio)                         \
  X(target_edge_length_t, target_edge_length, target_edge_length)                        \
  X(relaxation_only_t,    relaxation_only,    relaxation_only)                           \
  X(quality_guard_t,      quality_guard,      quality_guard)                             \
  X(flip_area_floor_t,    flip_area_floor,    flip_area_floor)                           \
  X(number_of_vertices_t, number_of_vertices, number_of_vertices)                        \
  X(valence_flip_tolerance_t, valence_flip_tolerance, valence_flip_tolerance)           \
  X(min_quality_target_t, min_quality_target, min_quality_target)                        \
  X(feature_angle_t,      feature_angle,      feature_angle)                             \
  X(geometric_tolerance_t, geometric_tolerance, geometric_tolerance)                     \
  X(reference_mesh_t,     reference_mesh,     reference_mesh)                            \
  X(sliver_bound_t,       sliver_bound,       sliver_bound)                              \
  X(target_complexity_t,  target_complexity,  target_complexity)                         \
  X(interpolation_error_t, interpolation_error, interpolation_error)                     \
  X(norm_exponent_t,      norm_exponent,      norm_exponent)                             \
  X(minimum_size_t,       minimum_size,       minimum_size)                              \
  X(maximum_size_t,       maximum_size,       maximum_size)                              \
  X(maximum_anisotropy_t, maximum_anisotropy, maximum_anisotropy)                        \
  X(gradation_t,          gradation,          gradation)                                 \
  X(maximum_number_of_vertices_t, maximum_number_of_vertices, maximum_number_of_vertices) \
  X(number_of_threads_t,  number_of_threads,  number_of_threads)
#if CGAL_VERSION_NR < CGAL_VERSION_NUMBER(6,0,0)   // CGAL 6 defines these, same tag names
#  define CGAL_LCT_MESH_3_NP(X) X(convergence_ratio_t, convergence_ratio, convergence) \
     X(vertex_freeze_bound_t, vertex_freeze_bound, freeze_bound) X(freeze_t, freeze, do_freeze)
#  define CGAL_LCT_MESH_3_ALIASES(X) /* 6.0 names of 5.5 tags */ X(maximum_running_time_t, \
     maximum_running_time, time_limit) X(number_of_iterations_t, number_of_iterations, max_iteration_number)
#else
#  define CGAL_LCT_MESH_3_NP(X)
#  define CGAL_LCT_MESH_3_ALIASES(X)
#endif
// CGAL 6's parameters_interface.h also uses these four macro names
#define CGAL_add_named_parameter_with_compatibility(X, Y, Z) CGAL_add_named_parameter(X, Y, Z)
#define CGAL_add_extra_named_parameter_with_compatibility(X, Y, Z) CGAL_add_named_parameter(X, Y, Z)
#define CGAL_add_named_parameter_with_compatibility_cref_only(X, Y, Z) CGAL_add_named_parameter(X, Y, Z)
#define CGAL_add_named_parameter_with_compatibility_ref_only(X, Y, Z) CGAL_add_named_parameter(X, Y, Z)
namespace CGAL { namespace LCT {
namespace internal_np {
#define CGAL_LCT_TAG(X, Y, Z) enum X { Y };
CGAL_LCT_OWN_NP(CGAL_LCT_TAG) CGAL_LCT_MESH_3_NP(CGAL_LCT_TAG)
#undef CGAL_LCT_TAG
#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(6,0,0)
using CGAL::internal_np::convergence_ratio_t;   using CGAL::internal_np::convergence_ratio;
using CGAL::internal_np::vertex_freeze_bound_t; using CGAL::internal_np::vertex_freeze_bound;
using CGAL::internal_np::freeze_t;              using CGAL::internal_np::freeze;
#endif
} // namespace internal_np
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base> {
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_np;
  typedef typename Cgal_np::base base;               // CGAL's Get_param recursion uses it
  typedef Named_function_parameters self;
  Named_function_parameters() : Cgal_np() {}
  Named_function_parameters(const T& v) : Cgal_np(v) {}
  Named_function_parameters(const T& v, const Base& b) : Cgal_np(v, b) {}
#define CGAL_LCT_MEMBER(NS, X, Z) template <typename K> Named_function_parameters<K, NS::X, self> \
  Z(const K& k) const { return Named_function_parameters<K, NS::X, self>(k, *this); }
#define CGAL_add_named_parameter(X, Y, Z) CGAL_LCT_MEMBER(CGAL::internal_np, X, Z)
#include <CGAL/STL_Extension/internal/parameters_interface.h>  // X-macro file, no include guard
  CGAL_LCT_MESH_3_ALIASES(CGAL_add_named_parameter)
#undef CGAL_add_named_parameter
#define CGAL_add_named_parameter(X, Y, Z) CGAL_LCT_MEMBER(LCT::internal_np, X, Z)
  CGAL_LCT_OWN_NP(CGAL_add_named_parameter) CGAL_LCT_MESH_3_NP(CGAL_add_named_parameter)
#undef CGAL_add_named_parameter
};
namespace parameters {                                // chains start here
inline Named_function_parameters<bool, CGAL::internal_np::all_default_t> default_values()
{ return Named_function_parameters<bool, CGAL::internal_np::all_default_t>(); }
#define CGAL_LCT_FREE(NS, X, Z) template <typename K> Named_function_parameters<K, NS::X> \
  Z(const K& k) { return Named_function_parameters<K, NS::X>(k); }
#define CGAL_add_named_parameter(X, Y, Z) CGAL_LCT_FREE(CGAL::internal_np, X, Z)
#include <CGAL/STL_Extension/internal/parameters_interface.h>
CGAL_LCT_MESH_3_ALIASES(CGAL_add_named_parameter)
#undef CGAL_add_named_parameter
#define CGAL_add_named_parameter(X, Y, Z) CGAL_LCT_FREE(LCT::internal_np, X, Z)
CGAL_LCT_OWN_NP(CGAL_add_named_parameter) CGAL_LCT_MESH_3_NP(CGAL_add_named_parameter)
#undef CGAL_add_named_parameter
using CGAL::parameters::choose_parameter; using CGAL::parameters::get_parameter; using CGAL::parameters::is_default_parameter;
} // namespace parameters
}} // namespace CGAL::LCT
#undef CGAL_LCT_MEMBER
#undef CGAL_LCT_FREE
#undef CGAL_add_named_parameter_with_compatibility
#undef CGAL_add_extra_named_parameter_with_compatibility
#undef CGAL_add_named_parameter_with_compatibility_cref_only
#undef CGAL_add_named_parameter_with_compatibility_ref_only

#endif // CGAL_LCT_NAMED_FUNCTION_PARAMETERS_H
