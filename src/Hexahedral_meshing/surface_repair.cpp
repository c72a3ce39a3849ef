// Surface checks and repair: Polygon_mesh_processing and Alpha_wrap_3, compiled once.
#define CGAL_HEXAHEDRAL_MESHING_COMPILE_SURFACE_REPAIR
#include <CGAL/Hexahedral_meshing/surface_repair.h>
