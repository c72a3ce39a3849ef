# The command line and the API examples.  Built from the top-level CMakeLists.txt.
add_executable(hexmesh hexmesh.cpp)
target_link_libraries(hexmesh PRIVATE CGAL_Hexahedral_meshing)
target_compile_definitions(hexmesh PRIVATE HEXAHEDRAL_MESHING_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_executable(hexquality hexquality.cpp)
target_link_libraries(hexquality PRIVATE CGAL_Hexahedral_meshing)
