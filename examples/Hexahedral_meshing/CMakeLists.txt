# The command line and the API examples.  Built from the top-level CMakeLists.txt.
add_executable(hexmesh hexmesh.cpp)
target_link_libraries(hexmesh PRIVATE CGAL_Hexahedral_meshing)
target_compile_definitions(hexmesh PRIVATE HEXAHEDRAL_MESHING_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_executable(hexquality hexquality.cpp)
target_link_libraries(hexquality PRIVATE CGAL_Hexahedral_meshing)

add_executable(hexahedral_mesh_example hexahedral_mesh_example.cpp)
target_link_libraries(hexahedral_mesh_example PRIVATE CGAL_Hexahedral_meshing)

add_executable(tetrahedralize_example tetrahedralize_example.cpp)
target_link_libraries(tetrahedralize_example PRIVATE CGAL_Hexahedral_meshing)
if(BUILD_TESTING)
  add_test(NAME example_tetrahedralize
           COMMAND tetrahedralize_example ${PROJECT_SOURCE_DIR}/data/sphere.off sphere.tets.mesh
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # the one call on a Surface_mesh: the sphere must give a valid mesh (exit code 0)
  add_test(NAME example_hexahedral_mesh
           COMMAND hexahedral_mesh_example ${PROJECT_SOURCE_DIR}/data/sphere.off sphere.hex.vtk
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
