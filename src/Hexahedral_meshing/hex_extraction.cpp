// Hex extraction from an integer-grid map, compiled once.
#define CGAL_HEXAHEDRAL_MESHING_COMPILE_HEX_EXTRACTION
#include <CGAL/Hexahedral_meshing/hex_extraction.h>
#include <CGAL/Hexahedral_meshing/post_processing.h>
