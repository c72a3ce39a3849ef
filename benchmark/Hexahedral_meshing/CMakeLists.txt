# Benchmarks: programs that print tables (speed targets live here, never in tests).
add_executable(benchmark_pipeline benchmark_pipeline.cpp)
target_link_libraries(benchmark_pipeline PRIVATE CGAL_Hexahedral_meshing)
target_compile_definitions(benchmark_pipeline PRIVATE HEXAHEDRAL_MESHING_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
