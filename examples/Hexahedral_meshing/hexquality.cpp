// hexquality: validity and quality of any hex mesh (.mesh or .vtk), as JSON on stdout.
//
//   hexquality MESH [--reference SURFACE] [--per-hex] [--output OUT.vtk|OUT.mesh]
//
// The figures are those of the `hexmesh` report (scaled Jacobian as Verdict defines it,
// dihedral angles, edge ratio, Hausdorff distance to SURFACE, regular interior vertices);
// --per-hex adds the scaled Jacobian of every hex; --output writes the mesh again (VTK:
// with the scaled Jacobian as cell data, for ParaView).  Exit 0 if the mesh is valid, 3 if not,
// 2 on bad input.

#include <CGAL/Hexahedral_meshing/hex_quality.h>
#include <CGAL/Hexahedral_meshing/Report.h>
#include <CGAL/Hexahedral_meshing/IO/hex_io.h>
#include <CGAL/Hexahedral_meshing/IO/surface_io.h>

#include <iostream>
#include <string>

namespace HM = CGAL::Hexahedral_meshing;

int main(int argc, char** argv)
{
  std::string mesh_file, reference_file, output_file;
  bool per_hex = false;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "-h" || a == "--help")
    {
      std::cout << "Usage: hexquality MESH [--reference SURFACE] [--per-hex] [--output OUT.vtk|OUT.mesh]\n";
      return 0;
    }
    if(a == "--per-hex") per_hex = true;
    else if(a == "--reference" && i + 1 < argc) reference_file = argv[++i];
    else if(a == "--output" && i + 1 < argc) output_file = argv[++i];
    else if(!a.empty() && a[0] != '-' && mesh_file.empty()) mesh_file = a;
    else
    {
      std::cerr << "hexquality: unexpected argument '" << a << "' (see --help)\n";
      return 2;
    }
  }
  if(mesh_file.empty())
  {
    std::cerr << "hexquality: no mesh given (see --help)\n";
    return 2;
  }
  try
  {
    const HM::Hex_mesh mesh = HM::IO::read_hex_mesh(mesh_file);
    HM::Triangle_soup reference;
    if(!reference_file.empty()) reference = HM::IO::read_surface(reference_file);
    const HM::Hex_mesh_check check = HM::check_hex_mesh(mesh);
    const HM::Hex_quality q = HM::evaluate_hex_quality(mesh, reference_file.empty() ? nullptr : &reference);
    typedef HM::Report R;
    std::string s = "{\n  \"mesh\": " + R::quote(mesh_file) + ",\n";
    s += "  \"hexes\": " + std::to_string(q.hexes) + ",\n  \"vertices\": " + std::to_string(q.vertices) + ",\n";
    s += "  \"valid\": " + std::string(check.valid ? "true" : "false") + ",\n";
    s += "  \"problems\": [";
    for(std::size_t i = 0; i < check.problems.size(); ++i) s += (i ? ", " : "") + R::quote(check.problems[i]);
    s += "],\n  \"inverted_hexes\": " + std::to_string(check.inverted_hexes) + ",\n";
    s += "  \"sj_min\": " + R::number(q.sj_min) + ",\n  \"sj_mean\": " + R::number(q.sj_mean) + ",\n";
    s += "  \"sj_below_0_3\": " + R::number(q.sj_below_0_3) + ",\n";
    s += "  \"edge_ratio_mean\": " + R::number(q.edge_ratio_mean) + ",\n";
    s += "  \"dihedral_min_deg\": " + R::number(q.dihedral_min_deg) + ",\n";
    s += "  \"dihedral_max_deg\": " + R::number(q.dihedral_max_deg) + ",\n";
    s += "  \"hausdorff_rel\": " + R::number(q.hausdorff_rel) + ",\n";
    s += "  \"regular_vertex_fraction\": " + R::number(q.regular_vertex_fraction) + ",\n";
    s += "  \"singular_interior_edges\": " + std::to_string(q.singular_interior_edges);
    if(per_hex)
    {
      s += ",\n  \"scaled_jacobian\": [";
      for(std::size_t i = 0; i < q.scaled_jacobians.size(); ++i)
        s += (i ? ", " : "") + R::number(q.scaled_jacobians[i]);
      s += "]";
    }
    if(!output_file.empty())
      HM::IO::write_hex_mesh(output_file, mesh, {{"scaled_jacobian", q.scaled_jacobians}});
    std::cout << s << "\n}\n";
    return check.valid ? 0 : 3;
  }
  catch(const HM::Error& e)
  {
    std::cerr << "hexquality: " << e.what() << "\n";
    return HM::is_input_error(e.code()) ? 2 : 3;
  }
}
