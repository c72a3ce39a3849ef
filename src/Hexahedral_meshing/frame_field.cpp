// The frame field (spherical harmonics, sparse CG, Gauss-Seidel on rotations) and the
// singularity graph, compiled once.
#define CGAL_HEXAHEDRAL_MESHING_COMPILE_FRAME_FIELD
#define CGAL_HEXAHEDRAL_MESHING_COMPILE_SINGULARITY_GRAPH
#include <CGAL/Hexahedral_meshing/frame_field.h>
#include <CGAL/Hexahedral_meshing/singularity_graph.h>
