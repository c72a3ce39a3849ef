// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Build configuration shared by every header of the package.

#ifndef CGAL_HEXAHEDRAL_MESHING_INTERNAL_CONFIG_H
#define CGAL_HEXAHEDRAL_MESHING_INTERNAL_CONFIG_H

// The package is header-only.  Its heavy stages (Mesh_3, PMP repair, the sparse solves)
// are ordinary functions on fixed types, so a project may compile each of them once:
//
//  - header-only (default): every function is `inline` and defined where it is included;
//  - separate compilation: define CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION everywhere
//    and compile each `src/Hexahedral_meshing/<stage>.cpp` once (it defines
//    CGAL_HEXAHEDRAL_MESHING_COMPILE_<STAGE> before including its header).  Every other
//    translation unit then only sees declarations, so e.g. Mesh_3 is instantiated once.
//
// Each stage header tests `CGAL_HM_IMPLEMENT(<STAGE>)`-style guards written out by hand:
//   #if !defined(CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION) ||
//       defined(CGAL_HEXAHEDRAL_MESHING_COMPILE_<STAGE>)
#ifdef CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION
#  define CGAL_HM_INLINE
#else
#  define CGAL_HM_INLINE inline
#endif

#endif // CGAL_HEXAHEDRAL_MESHING_INTERNAL_CONFIG_H
