# Tests of the package (built from the top-level CMakeLists.txt with BUILD_TESTING=ON).
# Few, fat executables: each CGAL translation unit costs 20-45 s to compile.
set(HM_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR})
# the analytic shapes and the input reading of hexmesh are the tests' fixtures too
include_directories(${PROJECT_SOURCE_DIR}/examples/Hexahedral_meshing)

add_executable(test_foundation test_foundation.cpp)
target_link_libraries(test_foundation PRIVATE CGAL_Hexahedral_meshing)
add_test(NAME foundation COMMAND test_foundation WORKING_DIRECTORY ${HM_TEST_DIR})

add_executable(test_tetrahedralize test_tetrahedralize.cpp)
target_link_libraries(test_tetrahedralize PRIVATE CGAL_Hexahedral_meshing)
target_compile_definitions(test_tetrahedralize PRIVATE HM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_test(NAME tetrahedralize COMMAND test_tetrahedralize WORKING_DIRECTORY ${HM_TEST_DIR})

# The Python tests need Debian's python3 (python3-vtk9 is installed for it, not for a
# python3 that may come first in PATH).
find_program(HM_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HM_DEBIAN_PYTHON)
  find_program(HM_DEBIAN_PYTHON python3)
endif()
# AddressSanitizer's shadow memory multiplies the resident memory and its quarantine and
# allocator caches add a fixed amount (measured: fandisk 825 MiB under ASan, 72 MiB without):
# in the sanitizer build (scripts/sanitize.sh) the test's memory bound is 4 x the estimate
# plus 1024 MiB
set(HM_MEMORY_SCALE 1)
set(HM_MEMORY_EXTRA 0)
if("${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELWITHDEBINFO}" MATCHES "sanitize=address")
  set(HM_MEMORY_SCALE 4)
  set(HM_MEMORY_EXTRA 1024)
endif()
add_test(NAME command_line
         COMMAND ${HM_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py
                 $<TARGET_FILE:hexmesh> ${CMAKE_CURRENT_SOURCE_DIR}/data/bad ${PROJECT_SOURCE_DIR}/data ${HM_MEMORY_SCALE} ${HM_MEMORY_EXTRA}
         WORKING_DIRECTORY ${HM_TEST_DIR})
add_test(NAME verdict
         COMMAND ${HM_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_verdict.py $<TARGET_FILE:hexquality> $<TARGET_FILE:hexmesh>
         WORKING_DIRECTORY ${HM_TEST_DIR})

add_executable(test_frame_field test_frame_field.cpp)
target_link_libraries(test_frame_field PRIVATE CGAL_Hexahedral_meshing)
target_compile_definitions(test_frame_field PRIVATE HM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_test(NAME frame_field COMMAND test_frame_field WORKING_DIRECTORY ${HM_TEST_DIR})

add_executable(test_correction test_correction.cpp)
target_link_libraries(test_correction PRIVATE CGAL_Hexahedral_meshing)
target_compile_definitions(test_correction PRIVATE HM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_test(NAME correction COMMAND test_correction WORKING_DIRECTORY ${HM_TEST_DIR})

add_executable(test_map test_map.cpp)
target_link_libraries(test_map PRIVATE CGAL_Hexahedral_meshing)
target_compile_definitions(test_map PRIVATE HM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_test(NAME map COMMAND test_map WORKING_DIRECTORY ${HM_TEST_DIR})

add_executable(test_hexes test_hexes.cpp)
target_link_libraries(test_hexes PRIVATE CGAL_Hexahedral_meshing)
target_compile_definitions(test_hexes PRIVATE HM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_test(NAME hexes COMMAND test_hexes WORKING_DIRECTORY ${HM_TEST_DIR})
