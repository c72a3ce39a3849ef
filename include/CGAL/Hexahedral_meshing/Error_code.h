// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Error codes and the exception every stage throws on an expected failure.

#ifndef CGAL_HEXAHEDRAL_MESHING_ERROR_CODE_H
#define CGAL_HEXAHEDRAL_MESHING_ERROR_CODE_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Hexahedral_meshing {

/// \ingroup PkgHexahedralMeshingRef
/// What went wrong.  Codes below `FIRST_STAGE_FAILURE` are problems of the input
/// (the `hexmesh` tool exits with 2), the others are failures of a stage (exit 3).
enum Error_code
{
  SUCCESS = 0,
  // --- bad input ---
  FILE_NOT_FOUND,        ///< the file cannot be opened
  UNKNOWN_FORMAT,        ///< extension or header not recognised
  PARSE_ERROR,           ///< malformed or truncated file
  INVALID_GEOMETRY,      ///< NaN or infinite coordinates, degenerate elements, zero volume
  INVALID_TOPOLOGY,      ///< indices out of range, open or non-manifold surface or tet mesh
  SELF_INTERSECTING,     ///< the surface intersects itself (see the `repair` option)
  INPUT_TOO_LARGE,       ///< the input exceeds the documented size limit
  INVALID_ARGUMENT,      ///< an option has a value out of its range
  // --- stage failures ---
  FIRST_STAGE_FAILURE = 100,
  MESHING_FAILED = FIRST_STAGE_FAILURE, ///< Mesh_3 did not produce a valid tet mesh
  REPAIR_FAILED,         ///< the surface could not be repaired
  CORRECTION_FAILED,     ///< an inadmissible singularity could not be corrected
  MAP_FAILED,            ///< no valid integer-grid map
  EXTRACTION_FAILED,     ///< hex extraction failed
  INVALID_HEX_MESH       ///< the hex mesh failed its validity checks
};

/// returns `true` if `code` describes a problem of the input rather than of a stage.
inline bool is_input_error(Error_code code)
{
  return code != SUCCESS && code < FIRST_STAGE_FAILURE;
}

/// returns a short description of `code` (a switch, so that it cannot drift from the enum).
inline const char* error_code_name(Error_code code)
{
  switch(code)
  {
  case SUCCESS:            return "success";
  case FILE_NOT_FOUND:     return "file not found";
  case UNKNOWN_FORMAT:     return "unknown format";
  case PARSE_ERROR:        return "parse error";
  case INVALID_GEOMETRY:   return "invalid geometry";
  case INVALID_TOPOLOGY:   return "invalid topology";
  case SELF_INTERSECTING:  return "self-intersecting surface";
  case INPUT_TOO_LARGE:    return "input too large";
  case INVALID_ARGUMENT:   return "invalid argument";
  case MESHING_FAILED:     return "tetrahedral meshing failed";
  case REPAIR_FAILED:      return "surface repair failed";
  case CORRECTION_FAILED:  return "singularity correction failed";
  case MAP_FAILED:         return "integer-grid map failed";
  case EXTRACTION_FAILED:  return "hex extraction failed";
  case INVALID_HEX_MESH:   return "invalid hex mesh";
  }
  return "unknown error";
}

/// \ingroup PkgHexahedralMeshingRef
/// The exception thrown by readers and stages on an expected failure.  `what()` is a
/// one-line message that names the problem (and the file, when there is one).
class Error : public std::runtime_error
{
public:
  Error(Error_code code, const std::string& message)
    : std::runtime_error(message), code_(code)
  {}
  Error_code code() const { return code_; }

private:
  Error_code code_;
};

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_ERROR_CODE_H
