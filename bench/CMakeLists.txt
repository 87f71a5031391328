find_package(benchmark REQUIRED)
file(GLOB QUADGRASP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(quadgrasp_bench ${QUADGRASP_BENCH_SOURCES})
target_compile_options(quadgrasp_bench PRIVATE ${QUADGRASP_WARNINGS})
target_compile_definitions(quadgrasp_bench PRIVATE
  QUADGRASP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  QUADGRASP_SHARED_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes")
# The generated test objects (tests/support/revolved.hpp, header-only).
target_include_directories(quadgrasp_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(quadgrasp_bench PRIVATE quadgrasp benchmark::benchmark benchmark::benchmark_main
  quadgrasp_program_allocator)

# The decomposition measurements of docs/validation.md (a report, not a benchmark).
add_executable(quadgrasp_decomposition_report ${CMAKE_CURRENT_SOURCE_DIR}/decomposition_report.cpp)
target_compile_options(quadgrasp_decomposition_report PRIVATE ${QUADGRASP_WARNINGS})
target_link_libraries(quadgrasp_decomposition_report PRIVATE quadgrasp)

# The per-stage times of segment() in docs/profile.md (a report, not a benchmark): it calls
# the segmentation's internal stage functions (src/segmentation/cluster.hpp).
add_executable(quadgrasp_segmentation_stages ${CMAKE_CURRENT_SOURCE_DIR}/segmentation_stages.cpp)
target_compile_options(quadgrasp_segmentation_stages PRIVATE ${QUADGRASP_WARNINGS})
target_include_directories(quadgrasp_segmentation_stages PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quadgrasp_segmentation_stages PRIVATE quadgrasp)
