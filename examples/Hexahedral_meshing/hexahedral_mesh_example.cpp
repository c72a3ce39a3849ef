// Reads a closed triangle surface into a CGAL::Surface_mesh and meshes its volume with
// hexahedra in one call; writes the hexes for ParaView and prints the report's figures.
//
//   hexahedral_mesh_example [surface.off] [out.vtk]
//
// Exit status: 0 a valid hex mesh, 1 the surface could not be read, 3 no valid hex mesh
// (the report's errors say why).

#include <CGAL/hexahedral_meshing.h>
#include <CGAL/Hexahedral_meshing/IO/hex_io.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>

namespace HM = CGAL::Hexahedral_meshing;
typedef CGAL::Surface_mesh<HM::Point_3> Surface_mesh;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : "data/sphere.off";
  const std::string output = argc > 2 ? argv[2] : "sphere.hex.vtk";
  Surface_mesh surface;
  if(!CGAL::IO::read_polygon_mesh(input, surface) || surface.is_empty())
  {
    std::cerr << input << ": cannot read a surface mesh\n";
    return 1;
  }
  HM::Hex_mesh hexes;
  const HM::Report report = HM::hexahedral_mesh(
    surface, hexes,
    HM::parameters::hex_size(0.05).tet_size(0.03).progress_callback(
      [](const std::string& stage, double seconds, const std::string& summary) {
        std::cout << stage << " (" << seconds << " s): " << summary << "\n";
      }));
  if(!report.valid)
  {
    for(const std::string& e : report.errors) std::cerr << e << "\n";
    return 3;
  }
  std::cout << hexes.number_of_hexes() << " hexes, " << hexes.number_of_vertices() << " vertices";
  if(report.quality)
    std::cout << ", scaled Jacobian min " << report.quality->sj_min << " mean " << report.quality->sj_mean;
  std::cout << "\n";
  HM::IO::write_hex_mesh(output, hexes);
  return 0;
}
