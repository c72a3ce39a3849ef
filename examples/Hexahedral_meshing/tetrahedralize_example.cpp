// Reads a closed surface, meshes its volume with tetrahedra (sharp features kept) and
// writes the tet mesh: the first stage of the package, through its named-parameter API.
//
//   tetrahedralize_example [surface.off] [out.mesh]

#include <CGAL/Hexahedral_meshing/tetrahedralize.h>
#include <CGAL/Hexahedral_meshing/IO/surface_io.h>
#include <CGAL/Hexahedral_meshing/IO/tet_io.h>

#include <iostream>

namespace HM = CGAL::Hexahedral_meshing;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : "data/sphere.off";
  const std::string output = argc > 2 ? argv[2] : "sphere.tets.mesh";
  try
  {
    HM::Triangle_soup surface = HM::IO::read_surface(input);
    HM::Tetrahedral_mesh tets =
      HM::tetrahedralize(surface, HM::parameters::tet_size(0.05).feature_angle(30.).random_seed(0u));
    const HM::Tetrahedral_mesh_check check = HM::check_tetrahedral_mesh(tets);
    std::cout << tets.number_of_cells() << " tets, " << tets.number_of_vertices() << " vertices, "
              << tets.feature_edges.size() << " feature edges; boundary Euler characteristic "
              << check.euler_characteristic << "\n";
    HM::IO::write_tetrahedral_mesh(output, tets);
    return check.valid ? 0 : 1;
  }
  catch(const HM::Error& e)
  {
    std::cerr << e.what() << "\n";
    return HM::is_input_error(e.code()) ? 2 : 3;
  }
}
