// The package's only Mesh_3 translation unit (~60 s, ~3.3 GB to compile).
#define CGAL_HEXAHEDRAL_MESHING_COMPILE_TETRAHEDRALIZE
#include <CGAL/Hexahedral_meshing/tetrahedralize.h>
