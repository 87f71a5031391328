# The Python module `quadgrasp` (pybind11 over the library): built into build/python, so
# `PYTHONPATH=build/python /usr/bin/python3 -c "import quadgrasp"` works from the build tree,
# and installed where Debian's python3 finds it.
if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
  # Debian's interpreter: the one python3-numpy and python3-pybind11 belong to (a python3
  # earlier on PATH, e.g. pyenv's, lacks them).
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(QUADGRASP_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
file(GLOB QUADGRASP_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation, whose serial link of the whole library takes minutes.
pybind11_add_module(quadgrasp_python NO_EXTRAS ${QUADGRASP_PYTHON_SOURCES})
target_link_libraries(quadgrasp_python PRIVATE quadgrasp)
target_compile_options(quadgrasp_python PRIVATE ${QUADGRASP_WARNINGS})
set_target_properties(quadgrasp_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${QUADGRASP_PYTHON_DIR}/quadgrasp)

# The pure-Python part (exceptions' docs, .npz export) and the type stub, copied beside the
# extension at build time.
file(GLOB QUADGRASP_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/quadgrasp/*)
foreach(f ${QUADGRASP_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(TARGET quadgrasp_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${QUADGRASP_PYTHON_DIR}/quadgrasp/${name})
endforeach()

# Debian's python3 looks in /usr/lib/python3/dist-packages for the system prefix and in
# <prefix>/lib/python3.X/dist-packages for others (/usr/local).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(QUADGRASP_PYTHON_INSTALL_DIR lib/python3/dist-packages)
else()
  set(QUADGRASP_PYTHON_INSTALL_DIR
      lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(QUADGRASP_PYTHON_INSTALL_DIR ${QUADGRASP_PYTHON_INSTALL_DIR} CACHE STRING
    "Where `cmake --install` puts the Python package (relative to the prefix)")
install(TARGETS quadgrasp_python LIBRARY DESTINATION ${QUADGRASP_PYTHON_INSTALL_DIR}/quadgrasp)
install(FILES ${QUADGRASP_PYTHON_FILES} DESTINATION ${QUADGRASP_PYTHON_INSTALL_DIR}/quadgrasp)

if(QUADGRASP_BUILD_TESTS)
  # Exit 5 is pytest's "no tests collected": reported as skipped, not failed.
  add_test(NAME python.pytest
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES
    LABELS python TIMEOUT 900 SKIP_RETURN_CODE 5
    ENVIRONMENT "PYTHONPATH=${QUADGRASP_PYTHON_DIR};QUADGRASP_CLI=$<TARGET_FILE:quadgrasp_cli>;QUADGRASP_SOURCE_DIR=${PROJECT_SOURCE_DIR};QUADGRASP_SHARED_MESH_DIR=${PROJECT_SOURCE_DIR}/../shared/data/meshes")
endif()
