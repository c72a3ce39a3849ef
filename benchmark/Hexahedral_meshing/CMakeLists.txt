# Benchmarks: programs that print tables (speed targets live here, never in tests).
add_executable(benchmark_pipeline benchmark_pipeline.cpp)
target_link_libraries(benchmark_pipeline PRIVATE CGAL_Hexahedral_meshing)
# the inputs are read as hexmesh reads them (examples/Hexahedral_meshing/hexmesh_input.h)
target_include_directories(benchmark_pipeline PRIVATE ${PROJECT_SOURCE_DIR}/examples/Hexahedral_meshing)
target_compile_definitions(benchmark_pipeline PRIVATE HEXAHEDRAL_MESHING_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
