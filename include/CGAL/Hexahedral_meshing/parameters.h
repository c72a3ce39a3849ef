// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Package-local named parameters that mix with CGAL's.

#ifndef CGAL_HEXAHEDRAL_MESHING_PARAMETERS_H
#define CGAL_HEXAHEDRAL_MESHING_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Hexahedral_meshing {

namespace internal_np {
#define CGAL_HM_add_named_parameter(X, Y) enum X { Y };
#include <CGAL/Hexahedral_meshing/internal/parameters_interface.h>
#undef CGAL_HM_add_named_parameter
} // namespace internal_np

/// A named-parameter pack that is also a `CGAL::Named_function_parameters`, so that
/// `CGAL::parameters::get_parameter()` finds both the package's parameters and CGAL's.
/// Package parameters chain (`tet_size(0.02).feature_angle(45)`) and may be followed by
/// CGAL ones (`.verbose(true)`); once a CGAL parameter is in the chain, only CGAL
/// parameters can follow (a limit of CGAL 5.5's closed parameter list).
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  typedef CGAL::Named_function_parameters<T, Tag, Base> CGAL_base;
  typedef Named_parameters<T, Tag, Base> self;

  Named_parameters(const T& v) : CGAL_base(v) {}
  Named_parameters(const T& v, const Base& b) : CGAL_base(v, b) {}

#define CGAL_HM_add_named_parameter(X, Y)                                  \
  template <typename K>                                                    \
  Named_parameters<K, internal_np::X, self> Y(const K& k) const            \
  {                                                                        \
    return Named_parameters<K, internal_np::X, self>(k, *this);            \
  }
#include <CGAL/Hexahedral_meshing/internal/parameters_interface.h>
#undef CGAL_HM_add_named_parameter
};

namespace parameters {

using CGAL::parameters::Default_named_parameters;
using CGAL::parameters::default_values;
using CGAL::parameters::get_parameter;
using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter_reference;
using CGAL::parameters::is_default_parameter;

#define CGAL_HM_add_named_parameter(X, Y)                                  \
  template <typename K>                                                    \
  Named_parameters<K, internal_np::X> Y(const K& k)                        \
  {                                                                        \
    return Named_parameters<K, internal_np::X>(k);                         \
  }
#include <CGAL/Hexahedral_meshing/internal/parameters_interface.h>
#undef CGAL_HM_add_named_parameter

} // namespace parameters
} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_PARAMETERS_H
