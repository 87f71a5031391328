cmake_minimum_required(VERSION 3.25)
project(quadgrasp VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the planner is meant to run online.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(QUADGRASP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(QUADGRASP_BUILD_BENCHMARKS "Build the Google Benchmark binary" ON)
option(QUADGRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QUADGRASP_WERROR "Treat warnings as errors" OFF)
option(QUADGRASP_FUZZ "Build the libFuzzer targets in fuzz/ (requires clang)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(Qhull REQUIRED)
find_package(fcl REQUIRED)
# Embree 3: the bounding-volume hierarchy of the ray and closest-point queries (src/geometry).
find_package(embree 3 REQUIRED)
find_package(mujoco REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
# Boost.Math (header-only): quadrature, root bracketing.
find_package(Boost 1.74 REQUIRED)

set(QUADGRASP_WARNINGS -Wall -Wextra -Wpedantic)
if(QUADGRASP_WERROR)
  list(APPEND QUADGRASP_WARNINGS -Werror)
endif()
if(QUADGRASP_FUZZ)
  # Instrument the library for coverage-guided fuzzing; the targets add the fuzzer main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(QUADGRASP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The library: one folder per pipeline stage under src/, public headers under include/quadgrasp/.
file(GLOB_RECURSE QUADGRASP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER QUADGRASP_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(quadgrasp ${QUADGRASP_SOURCES})
add_library(quadgrasp::quadgrasp ALIAS quadgrasp)
target_include_directories(quadgrasp PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(quadgrasp PRIVATE ${QUADGRASP_WARNINGS})
target_compile_definitions(quadgrasp PRIVATE QUADGRASP_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/quadgrasp")
target_link_libraries(quadgrasp
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE Boost::headers assimp::assimp Qhull::qhull_r fcl embree mujoco::mujoco yaml-cpp)
# Gripper presets: data/grippers/<name>.yaml stay the single source; their text is embedded
# into the library at configure time so `--gripper franka` works from any install location.
file(GLOB QUADGRASP_GRIPPER_PRESETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/grippers/*.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${QUADGRASP_GRIPPER_PRESETS})
set(QUADGRASP_PRESET_ENTRIES "")
foreach(preset_file ${QUADGRASP_GRIPPER_PRESETS})
  get_filename_component(preset_name ${preset_file} NAME_WE)
  file(READ ${preset_file} preset_text)
  string(APPEND QUADGRASP_PRESET_ENTRIES
    "    {\"${preset_name}\", R\"quadgrasp_yaml(${preset_text})quadgrasp_yaml\"},\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/gripper_presets.inc
  CONTENT "// Generated from data/grippers/*.yaml by CMakeLists.txt: do not edit.\n@QUADGRASP_PRESET_ENTRIES@"
  @ONLY)
target_include_directories(quadgrasp PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_target_properties(quadgrasp PROPERTIES VERSION ${PROJECT_VERSION} EXPORT_NAME quadgrasp)

# The command-line program: a thin layer over the library.
file(GLOB QUADGRASP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(quadgrasp_cli ${QUADGRASP_CLI_SOURCES})
set_target_properties(quadgrasp_cli PROPERTIES OUTPUT_NAME quadgrasp)
target_compile_options(quadgrasp_cli PRIVATE ${QUADGRASP_WARNINGS})
target_link_libraries(quadgrasp_cli PRIVATE quadgrasp CLI11::CLI11)

# Data the program ships (gripper presets, the demo model): found next to the build tree or
# in the install prefix.
target_compile_definitions(quadgrasp PRIVATE QUADGRASP_SOURCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

install(TARGETS quadgrasp quadgrasp_cli EXPORT quadgraspTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/quadgrasp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/quadgrasp)
install(EXPORT quadgraspTargets NAMESPACE quadgrasp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quadgrasp)
configure_package_config_file(cmake/quadgraspConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/quadgraspConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quadgrasp)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/quadgraspConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/quadgraspConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/quadgraspConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quadgrasp)

if(QUADGRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(QUADGRASP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(QUADGRASP_FUZZ)
  add_subdirectory(fuzz)
endif()
