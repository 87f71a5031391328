find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per folder (one per pipeline stage), so stages build and run separately.
file(GLOB QUADGRASP_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${QUADGRASP_TEST_DIRS})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(stage ${dir} NAME)
  file(GLOB stage_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT stage_sources OR stage STREQUAL "support" OR stage STREQUAL "data")
    continue()
  endif()
  add_executable(test_${stage} ${stage_sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp)
  target_include_directories(test_${stage} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_options(test_${stage} PRIVATE ${QUADGRASP_WARNINGS})
  target_compile_definitions(test_${stage} PRIVATE
    QUADGRASP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    QUADGRASP_SHARED_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes"
    QUADGRASP_CLI_PATH="$<TARGET_FILE:quadgrasp_cli>")
  target_link_libraries(test_${stage} PRIVATE quadgrasp GTest::gtest GTest::gtest_main GTest::gmock)
  add_dependencies(test_${stage} quadgrasp_cli)
  gtest_discover_tests(test_${stage} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${stage})
endforeach()
# The collision model's test compares it with FCL's own mesh collision.
target_link_libraries(test_geometry PRIVATE fcl)

# The viewer page in headless Chromium (skipped, exit 77, where chromium is absent).
add_test(NAME viewer.headless_chromium
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer/check_viewer.py
    $<TARGET_FILE:quadgrasp_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/viewer)
set_tests_properties(viewer.headless_chromium PROPERTIES LABELS viewer TIMEOUT 900
  SKIP_RETURN_CODE 77)

# The installed package works for a downstream CMake project (not in the sanitizer build,
# whose library a plain consumer cannot link).
if(NOT QUADGRASP_SANITIZE)
add_test(NAME package.find_package_consumer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/check_package.sh ${PROJECT_BINARY_DIR})
set_tests_properties(package.find_package_consumer PROPERTIES LABELS package TIMEOUT 300)
endif()
