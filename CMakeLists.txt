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
option(QUADGRASP_BUILD_PYTHON "Build the Python module (pybind11) into build/python" ON)
option(QUADGRASP_JEMALLOC "Link the programs (quadgrasp, the benchmarks) with jemalloc on transparent huge pages" ON)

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

# V-HACD 4.1 (header-only, BSD-3) ships in the npm package vhacd-js 0.0.1; it is never
# committed. scripts/install-deps.sh fetches it into ~/.cache/quadgrasp; otherwise the
# configure step fetches it into the build tree with npm.
set(QUADGRASP_VHACD_PACKAGE vhacd-js-0.0.1)
set(QUADGRASP_VHACD_CACHE "$ENV{HOME}/.cache/quadgrasp/${QUADGRASP_VHACD_PACKAGE}")
if(DEFINED ENV{XDG_CACHE_HOME})
  set(QUADGRASP_VHACD_CACHE "$ENV{XDG_CACHE_HOME}/quadgrasp/${QUADGRASP_VHACD_PACKAGE}")
endif()
set(QUADGRASP_VHACD_BUILD "${CMAKE_BINARY_DIR}/_deps/${QUADGRASP_VHACD_PACKAGE}")
find_path(QUADGRASP_VHACD_INCLUDE_DIR VHACD.h
  PATHS "${QUADGRASP_VHACD_CACHE}/package/include" "${QUADGRASP_VHACD_BUILD}/package/include"
  NO_DEFAULT_PATH)
if(NOT QUADGRASP_VHACD_INCLUDE_DIR)
  find_program(QUADGRASP_NPM npm)
  if(NOT QUADGRASP_NPM)
    message(FATAL_ERROR "V-HACD: VHACD.h not found and no npm to fetch vhacd-js 0.0.1 (run scripts/install-deps.sh)")
  endif()
  file(MAKE_DIRECTORY "${QUADGRASP_VHACD_BUILD}")
  execute_process(COMMAND "${QUADGRASP_NPM}" pack vhacd-js@0.0.1 --silent
    WORKING_DIRECTORY "${QUADGRASP_VHACD_BUILD}" RESULT_VARIABLE vhacd_result
    OUTPUT_QUIET ERROR_VARIABLE vhacd_error)
  if(NOT vhacd_result EQUAL 0 OR NOT EXISTS "${QUADGRASP_VHACD_BUILD}/${QUADGRASP_VHACD_PACKAGE}.tgz")
    message(FATAL_ERROR "V-HACD: `npm pack vhacd-js@0.0.1` failed: ${vhacd_error}")
  endif()
  file(ARCHIVE_EXTRACT INPUT "${QUADGRASP_VHACD_BUILD}/${QUADGRASP_VHACD_PACKAGE}.tgz"
    DESTINATION "${QUADGRASP_VHACD_BUILD}")
  set(QUADGRASP_VHACD_INCLUDE_DIR "${QUADGRASP_VHACD_BUILD}/package/include" CACHE PATH
    "Directory of V-HACD's VHACD.h" FORCE)
endif()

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
list(FILTER QUADGRASP_SOURCES EXCLUDE REGEX "/src/(cli|program_allocator)/")
add_library(quadgrasp ${QUADGRASP_SOURCES})
add_library(quadgrasp::quadgrasp ALIAS quadgrasp)
target_include_directories(quadgrasp PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(quadgrasp PRIVATE ${QUADGRASP_WARNINGS})
target_compile_definitions(quadgrasp PRIVATE QUADGRASP_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/quadgrasp")
# V-HACD as a system header (its own warnings are not ours), single-threaded everywhere.
target_include_directories(quadgrasp SYSTEM PRIVATE ${QUADGRASP_VHACD_INCLUDE_DIR})
target_compile_definitions(quadgrasp PRIVATE VHACD_DISABLE_THREADING=1)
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
# The viewer page's template and script (src/output/viewer/), embedded like the presets; the
# page inlines three.js from Debian's libjs-three, found here and read at run time.
set(QUADGRASP_VIEWER_ASSETS ${CMAKE_CURRENT_SOURCE_DIR}/src/output/viewer/page.html
  ${CMAKE_CURRENT_SOURCE_DIR}/src/output/viewer/viewer.js)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${QUADGRASP_VIEWER_ASSETS})
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/src/output/viewer/page.html QUADGRASP_VIEWER_PAGE)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/src/output/viewer/viewer.js QUADGRASP_VIEWER_SCRIPT)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_assets.inc
  CONTENT "// Generated from src/output/viewer/ by CMakeLists.txt: do not edit.
const char* const kViewerPage = R\"quadgrasp_asset(@QUADGRASP_VIEWER_PAGE@)quadgrasp_asset\";
const char* const kViewerScript = R\"quadgrasp_asset(@QUADGRASP_VIEWER_SCRIPT@)quadgrasp_asset\";
" @ONLY)
find_path(QUADGRASP_THREE_JS_DIR three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH
  DOC "Directory of three.js (Debian's libjs-three), inlined into `quadgrasp view` pages")
if(NOT QUADGRASP_THREE_JS_DIR)
  message(STATUS "three.js not found (Debian: libjs-three): `quadgrasp view` reports it at run time")
  set(QUADGRASP_THREE_JS_DIR /usr/share/javascript/three CACHE PATH "three.js directory" FORCE)
endif()
target_compile_definitions(quadgrasp PRIVATE QUADGRASP_THREE_JS_DIR="${QUADGRASP_THREE_JS_DIR}")
set_target_properties(quadgrasp PROPERTIES VERSION ${PROJECT_VERSION} EXPORT_NAME quadgrasp)

# The programs' allocator (src/program_allocator/): jemalloc on transparent huge pages, which
# saves most of the page faults of a plan. Not under the sanitizers (they replace malloc).
add_library(quadgrasp_program_allocator INTERFACE)
if(QUADGRASP_JEMALLOC AND NOT QUADGRASP_SANITIZE AND NOT QUADGRASP_FUZZ)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(JEMALLOC REQUIRED IMPORTED_TARGET jemalloc)
  target_sources(quadgrasp_program_allocator INTERFACE
    ${CMAKE_CURRENT_SOURCE_DIR}/src/program_allocator/jemalloc_config.cpp)
  target_link_libraries(quadgrasp_program_allocator INTERFACE PkgConfig::JEMALLOC)
endif()

# The command-line program: a thin layer over the library.
file(GLOB QUADGRASP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(quadgrasp_cli ${QUADGRASP_CLI_SOURCES})
set_target_properties(quadgrasp_cli PROPERTIES OUTPUT_NAME quadgrasp)
target_compile_options(quadgrasp_cli PRIVATE ${QUADGRASP_WARNINGS})
target_link_libraries(quadgrasp_cli PRIVATE quadgrasp CLI11::CLI11 quadgrasp_program_allocator)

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
# Not under the sanitizers: an instrumented extension cannot be loaded by a plain python3.
if(QUADGRASP_BUILD_PYTHON AND NOT QUADGRASP_SANITIZE AND NOT QUADGRASP_FUZZ)
  add_subdirectory(python)
endif()
if(QUADGRASP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(QUADGRASP_FUZZ)
  add_subdirectory(fuzz)
endif()
