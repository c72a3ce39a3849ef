// The integer-grid map (cut, elimination, solve, greedy rounding), compiled once.
#define CGAL_HEXAHEDRAL_MESHING_COMPILE_INTEGER_GRID_MAP
#include <CGAL/Hexahedral_meshing/integer_grid_map.h>
