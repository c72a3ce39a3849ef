// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The fixed geometric kernel of the package's core (the manual's "Introduction"): predicates are exact,
// constructions are doubles.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_KERNEL_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_KERNEL_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace CGAL {
namespace Hexahedral_meshing {

/// The kernel of the core: exact predicates, inexact (double) constructions.
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef Kernel::Vector_3 Vector_3;

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_KERNEL_H
