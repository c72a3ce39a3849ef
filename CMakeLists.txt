# Hexahedral_meshing: the package, its command line, tests and benchmarks.
cmake_minimum_required(VERSION 3.14...3.25)
project(Hexahedral_meshing CXX)

# Tests need optimisation *and* assertions: -O2 without NDEBUG (a Release build would
# remove every assert and CGAL check, a Debug build is too slow for real models).
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2" CACHE STRING "Optimised, assertions kept (no NDEBUG)" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(HEXAHEDRAL_MESHING_CCACHE ccache)
if(HEXAHEDRAL_MESHING_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # paths relative to the source tree, so that clones in other directories share the cache
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      CCACHE_NOHASHDIR=1 ${HEXAHEDRAL_MESHING_CCACHE})
  message(STATUS "Using ccache: ${HEXAHEDRAL_MESHING_CCACHE}")
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "Hexahedral_meshing needs Eigen 3.3 or later (Debian: libeigen3-dev)")
endif()

# Optional accelerators: used when present, never required.
option(HEXAHEDRAL_MESHING_USE_CHOLMOD "Use SuiteSparse CHOLMOD for sparse Cholesky when found" ON)
option(HEXAHEDRAL_MESHING_USE_TBB "Use TBB for parallel loops when found" ON)

add_library(CGAL_Hexahedral_meshing STATIC
  src/Hexahedral_meshing/core.cpp
  src/Hexahedral_meshing/tetrahedralize.cpp
  src/Hexahedral_meshing/surface_repair.cpp
  src/Hexahedral_meshing/hex_quality.cpp
  src/Hexahedral_meshing/frame_field.cpp
  src/Hexahedral_meshing/singularity_correction.cpp
  src/Hexahedral_meshing/integer_grid_map.cpp
  src/Hexahedral_meshing/hex_extraction.cpp)
target_include_directories(CGAL_Hexahedral_meshing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Every translation unit that links the library sees declarations only (see
# include/CGAL/Hexahedral_meshing/internal/config.h): Mesh_3 and friends compile once.
target_compile_definitions(CGAL_Hexahedral_meshing PUBLIC CGAL_HEXAHEDRAL_MESHING_SEPARATE_COMPILATION)
target_link_libraries(CGAL_Hexahedral_meshing PUBLIC CGAL::CGAL CGAL::Eigen3_support)

if(HEXAHEDRAL_MESHING_USE_CHOLMOD)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
  if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
    message(STATUS "CHOLMOD found: ${CHOLMOD_LIBRARY}")
    target_include_directories(CGAL_Hexahedral_meshing PUBLIC ${CHOLMOD_INCLUDE_DIR})
    target_link_libraries(CGAL_Hexahedral_meshing PUBLIC ${CHOLMOD_LIBRARY})
    target_compile_definitions(CGAL_Hexahedral_meshing PUBLIC CGAL_HEXAHEDRAL_MESHING_USE_CHOLMOD)
  else()
    message(STATUS "CHOLMOD not found: Eigen's sparse Cholesky is used (Debian: libsuitesparse-dev)")
  endif()
endif()
if(HEXAHEDRAL_MESHING_USE_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
  if(TARGET CGAL::TBB_support)
    message(STATUS "TBB found: parallel loops enabled")
    target_link_libraries(CGAL_Hexahedral_meshing PUBLIC CGAL::TBB_support)
  else()
    message(STATUS "TBB not found: sequential only (Debian: libtbb-dev)")
  endif()
endif()

include(CTest)
add_subdirectory(examples/Hexahedral_meshing)
if(BUILD_TESTING)
  add_subdirectory(test/Hexahedral_meshing)
endif()
add_subdirectory(benchmark/Hexahedral_meshing)
