# The command line and the API examples.  Built from the top-level CMakeLists.txt.
add_executable(hexmesh hexmesh.cpp)
target_link_libraries(hexmesh PRIVATE CGAL_Hexahedral_meshing)
target_compile_definitions(hexmesh PRIVATE HEXAHEDRAL_MESHING_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_executable(hexquality hexquality.cpp)
target_link_libraries(hexquality PRIVATE CGAL_Hexahedral_meshing)

add_executable(tetrahedralize_example tetrahedralize_example.cpp)
target_link_libraries(tetrahedralize_example PRIVATE CGAL_Hexahedral_meshing)
if(BUILD_TESTING)
  add_test(NAME example_tetrahedralize
           COMMAND tetrahedralize_example ${PROJECT_SOURCE_DIR}/data/sphere.off sphere.tets.mesh
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
