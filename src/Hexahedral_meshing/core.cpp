// The light part of the package, compiled once: the compact mesh, the readers and
// writers, local refinement, feature curves, and the pipeline driver.
#define CGAL_HEXAHEDRAL_MESHING_COMPILE_TETRAHEDRAL_MESH
#define CGAL_HEXAHEDRAL_MESHING_COMPILE_IO
#define CGAL_HEXAHEDRAL_MESHING_COMPILE_PIPELINE
#define CGAL_HEXAHEDRAL_MESHING_COMPILE_LOCAL_REFINEMENT
#define CGAL_HEXAHEDRAL_MESHING_COMPILE_FEATURE_CURVES
#include <CGAL/Hexahedral_meshing/Tetrahedral_mesh.h>
#include <CGAL/Hexahedral_meshing/IO/surface_io.h>
#include <CGAL/Hexahedral_meshing/IO/tet_io.h>
#include <CGAL/Hexahedral_meshing/IO/hex_io.h>
#include <CGAL/Hexahedral_meshing/IO/frame_field_io.h>
#include <CGAL/Hexahedral_meshing/IO/singularity_graph_io.h>
#include <CGAL/Hexahedral_meshing/IO/integer_grid_map_io.h>
#include <CGAL/Hexahedral_meshing/pipeline.h>
#include <CGAL/Hexahedral_meshing/local_refinement.h>
#include <CGAL/Hexahedral_meshing/feature_curves.h>
