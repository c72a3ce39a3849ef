// Hex quality metrics and validity checks (AABB tree, Hausdorff distance), compiled once.
#define CGAL_HEXAHEDRAL_MESHING_COMPILE_HEX_QUALITY
#include <CGAL/Hexahedral_meshing/hex_quality.h>
