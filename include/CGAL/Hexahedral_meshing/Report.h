// Copyright (c) 2026 The Hexahedral_meshing developers.
// This file is part of the Hexahedral_meshing package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The run report (`PREFIX.report.json`): what every stage did, how long it took, the
// quality of the result.  Fields a stage did not fill are written as null.

#ifndef CGAL_HEXAHEDRAL_MESHING_REPORT_H
#define CGAL_HEXAHEDRAL_MESHING_REPORT_H

#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Hexahedral_meshing {
namespace internal {

// `x` with `digits` decimals, for the progress lines and the logs
inline std::string fixed(double x, int digits)
{
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << x;
  return s.str();
}

} // namespace internal

/// \ingroup PkgHexahedralMeshingRef
/// Counts of the singularity graph (paper Table 1).
struct Singularity_counts
{
  long singular_edges = 0, admissible = 0, compound = 0, zigzag_inner = 0, zigzag_surface = 0;
  /// surface edges whose fan turns the normal axis over (inadmissible, not compound)
  long fold = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// What the correction stage did.
struct Correction_counts
{
  long zigzag_removals = 0, compound_splits = 0, cells_added = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// Figures of the integer-grid map.
struct Map_counts
{
  long integer_variables = 0, flipped_cells = 0;
  long cut_facets = 0, patches = 0, free_variables = 0, rounding_steps = 0;
  double seconds = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// Quality summary of the hex mesh (see `Hex_quality`).
struct Quality_summary
{
  double sj_min = 0, sj_mean = 0, edge_ratio_mean = 0, dihedral_min_deg = 0, dihedral_max_deg = 0;
  double hausdorff_rel = std::nan(""), regular_vertex_fraction = 0;
};

/// \ingroup PkgHexahedralMeshingRef
/// The report of a run; `to_json()` gives the documented JSON (README, "Report").
struct Report
{
  std::string input;
  /// the last stage requested (`--stop-after`)
  std::string stop_after;
  std::optional<long> tets, tet_vertices;
  /// (stage name, wall-clock seconds), in order
  std::vector<std::pair<std::string, double> > stages;
  std::optional<Singularity_counts> singularities_before, singularities_after;
  std::optional<Correction_counts> correction;
  std::optional<Map_counts> map;
  std::optional<long> hexes, hex_vertices;
  std::optional<Quality_summary> quality;
  /// true only when a hex mesh was produced and passed every validity check
  bool valid = false;
  /// why no valid hex mesh was produced (empty on success)
  std::vector<std::string> errors;
  /// what was changed or is worth knowing (repairs, reoriented cells...)
  std::vector<std::string> warnings;
  /// extra named figures of the stages (e.g. "tet_feature_edges"), written under "details"
  std::vector<std::pair<std::string, double> > details;

  std::string to_json() const
  {
    std::string s = "{\n";
    field(s, "input", quote(input));
    field(s, "stop_after", quote(stop_after));
    field(s, "tets", number(tets));
    field(s, "tet_vertices", number(tet_vertices));
    {
      std::string a = "[";
      for(std::size_t i = 0; i < stages.size(); ++i)
        a += std::string(i ? ", " : "") + "{\"name\": " + quote(stages[i].first) + ", \"seconds\": " +
             number(stages[i].second) + "}";
      field(s, "stages", a + "]");
    }
    field(s, "singularities_before", singularities(singularities_before));
    field(s, "singularities_after", singularities(singularities_after));
    field(s, "correction", correction ? "{\"zigzag_removals\": " + number(correction->zigzag_removals) +
                                          ", \"compound_splits\": " + number(correction->compound_splits) +
                                          ", \"cells_added\": " + number(correction->cells_added) + "}"
                                      : "null");
    field(s, "map", map ? "{\"integer_variables\": " + number(map->integer_variables) +
                            ", \"flipped_cells\": " + number(map->flipped_cells) +
                            ", \"cut_facets\": " + number(map->cut_facets) +
                            ", \"patches\": " + number(map->patches) +
                            ", \"free_variables\": " + number(map->free_variables) +
                            ", \"rounding_steps\": " + number(map->rounding_steps) +
                            ", \"seconds\": " + number(map->seconds) + "}"
                        : "null");
    field(s, "hexes", number(hexes));
    field(s, "hex_vertices", number(hex_vertices));
    if(quality)
    {
      const Quality_summary& q = *quality;
      field(s, "quality", "{\"sj_min\": " + number(q.sj_min) + ", \"sj_mean\": " + number(q.sj_mean) +
                            ", \"edge_ratio_mean\": " + number(q.edge_ratio_mean) +
                            ", \"dihedral_min_deg\": " + number(q.dihedral_min_deg) +
                            ", \"dihedral_max_deg\": " + number(q.dihedral_max_deg) +
                            ", \"hausdorff_rel\": " + number(q.hausdorff_rel) +
                            ", \"regular_vertex_fraction\": " + number(q.regular_vertex_fraction) + "}");
    }
    else
      field(s, "quality", "null");
    field(s, "valid", valid ? "true" : "false");
    field(s, "errors", strings(errors));
    field(s, "warnings", strings(warnings));
    {
      std::string d = "{";
      for(std::size_t i = 0; i < details.size(); ++i)
        d += std::string(i ? ", " : "") + quote(details[i].first) + ": " + number(details[i].second);
      field(s, "details", d + "}", true);
    }
    return s + "}\n";
  }

  static std::string quote(const std::string& x)
  {
    std::string q = "\"";
    for(unsigned char c : x)
    {
      if(c == '"' || c == '\\') { q += '\\'; q += char(c); }
      else if(c == '\n') q += "\\n";
      else if(c == '\t') q += "\\t";
      else if(c < 0x20)
      {
        static const char* hex = "0123456789abcdef";
        q += "\\u00";
        q += hex[c >> 4];
        q += hex[c & 15];
      }
      else q += char(c);
    }
    return q + "\"";
  }
  /// a JSON number; NaN and infinities (not representable in JSON) become null
  static std::string number(double x)
  {
    if(!std::isfinite(x)) return "null";
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof(buf), x);
    return std::string(buf, r.ptr);
  }
  static std::string number(long x) { return std::to_string(x); }
  static std::string number(const std::optional<long>& x) { return x ? std::to_string(*x) : "null"; }

private:
  static void field(std::string& s, const char* name, const std::string& value, bool last = false)
  {
    s += "  \"";
    s += name;
    s += "\": " + value + (last ? "\n" : ",\n");
  }
  static std::string strings(const std::vector<std::string>& v)
  {
    std::string a = "[";
    for(std::size_t i = 0; i < v.size(); ++i) a += std::string(i ? ", " : "") + quote(v[i]);
    return a + "]";
  }
  static std::string singularities(const std::optional<Singularity_counts>& c)
  {
    if(!c) return "null";
    return "{\"singular_edges\": " + number(c->singular_edges) + ", \"admissible\": " + number(c->admissible) +
           ", \"compound\": " + number(c->compound) + ", \"zigzag_inner\": " + number(c->zigzag_inner) +
           ", \"zigzag_surface\": " + number(c->zigzag_surface) + ", \"fold\": " + number(c->fold) + "}";
  }
};

} // namespace Hexahedral_meshing
} // namespace CGAL

#endif // CGAL_HEXAHEDRAL_MESHING_REPORT_H
