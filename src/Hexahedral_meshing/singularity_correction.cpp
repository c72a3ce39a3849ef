// The singularity correction (zigzag removal, compound split, re-smoothing), compiled once.
#define CGAL_HEXAHEDRAL_MESHING_COMPILE_SINGULARITY_CORRECTION
#include <CGAL/Hexahedral_meshing/singularity_correction.h>
