# The Python bindings: the package `mapf` (python/mapf/*.py) around the extension module
# mapf._mapf (python/src/*.cpp, pybind11). docs/python.md describes the API.
#
# In the build tree the package is assembled in <build>/python/mapf, so
#   PYTHONPATH=<build>/python python3 -c "import mapf"
# works without installing; `cmake --install` copies it to <prefix>/${MAPF_PYTHON_INSTALL_DIR}.
#
# Debian: python3-dev, python3-pybind11 (pybind11-dev gives /usr/lib/cmake/pybind11),
# python3-numpy; python3-pytest for the tests. Pass -DPython3_EXECUTABLE=/usr/bin/python3 when
# another python3 comes first on PATH (pyenv, conda): the module is built for that interpreter.

find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)  # after Python3: pybind11 then uses the same interpreter

foreach(lib mapf_core mapf_geometry mapf_roadmaps)
  if(NOT TARGET ${lib})
    message(FATAL_ERROR "MAPF_PYTHON needs the library target ${lib}")
  endif()
endforeach()

set(MAPF_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/mapf)

file(GLOB MAPF_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation (slow to link, and the libraries are not built with it).
pybind11_add_module(mapf_python MODULE NO_EXTRAS ${MAPF_PYTHON_SOURCES})
set_target_properties(mapf_python PROPERTIES
  OUTPUT_NAME _mapf
  LIBRARY_OUTPUT_DIRECTORY ${MAPF_PYTHON_PACKAGE_DIR})
target_link_libraries(mapf_python PRIVATE mapf_core mapf_geometry mapf_roadmaps)
target_compile_definitions(mapf_python PRIVATE MAPF_VERSION="${PROJECT_VERSION}")
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  # The static libraries' symbols stay inside the module (only PyInit__mapf is exported).
  target_link_options(mapf_python PRIVATE "LINKER:--exclude-libs,ALL")
endif()

# The pure-Python part of the package, copied next to the module at build time.
file(GLOB MAPF_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mapf/*.py)
set(MAPF_PYTHON_COPIES)
foreach(file ${MAPF_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${MAPF_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${MAPF_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${file}
    COMMENT "Copying python/mapf/${name}")
  list(APPEND MAPF_PYTHON_COPIES ${MAPF_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(mapf_python_files ALL DEPENDS ${MAPF_PYTHON_COPIES})
add_dependencies(mapf_python mapf_python_files)

# Where `cmake --install` puts the package, relative to the prefix: the directory that
# interpreter searches for that prefix. Debian's python3 searches
# <prefix>/lib/python3.X/dist-packages for /usr/local (and /usr); other builds of Python use
# <prefix>/lib/python3.X/site-packages.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
    "import sysconfig; d = 'dist-packages' if 'deb_system' in sysconfig.get_scheme_names() else 'site-packages'; print('lib/python' + sysconfig.get_python_version() + '/' + d)"
  OUTPUT_VARIABLE MAPF_PYTHON_DEFAULT_INSTALL_DIR
  OUTPUT_STRIP_TRAILING_WHITESPACE
  COMMAND_ERROR_IS_FATAL ANY)
set(MAPF_PYTHON_INSTALL_DIR "${MAPF_PYTHON_DEFAULT_INSTALL_DIR}" CACHE STRING
    "Directory of the installed Python package mapf, relative to CMAKE_INSTALL_PREFIX")
install(TARGETS mapf_python LIBRARY DESTINATION ${MAPF_PYTHON_INSTALL_DIR}/mapf COMPONENT python)
install(FILES ${MAPF_PYTHON_FILES} DESTINATION ${MAPF_PYTHON_INSTALL_DIR}/mapf COMPONENT python)

if(MAPF_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, pytest"
                  RESULT_VARIABLE MAPF_PYTHON_TEST_MODULES ERROR_QUIET)
  if(NOT MAPF_PYTHON_TEST_MODULES EQUAL 0)
    message(FATAL_ERROR "the Python tests need numpy and pytest for ${Python3_EXECUTABLE} "
                        "(Debian: python3-numpy python3-pytest; pick another interpreter with "
                        "-DPython3_EXECUTABLE=/usr/bin/python3), or -DMAPF_BUILD_TESTS=OFF")
  endif()
  # One ctest test per test file, run against the build tree's package. No bytecode or
  # pytest cache is written into the source tree.
  set(MAPF_PYTHON_TEST_ENV "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "PYTHONDONTWRITEBYTECODE=1")
  file(GLOB MAPF_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test ${MAPF_PYTHON_TESTS})
    get_filename_component(name ${test} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(python.${name} PROPERTIES LABELS python ENVIRONMENT "${MAPF_PYTHON_TEST_ENV}")
  endforeach()

  # The installed package: `cmake --install --component python` into a prefix in the build
  # tree, then a plain interpreter with only that prefix on its path solves and validates.
  set(MAPF_PYTHON_TEST_PREFIX ${CMAKE_CURRENT_BINARY_DIR}/install-test)
  add_test(NAME python.install
           COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${MAPF_PYTHON_TEST_PREFIX}
                   --component python)
  set_tests_properties(python.install PROPERTIES LABELS python FIXTURES_SETUP mapf_python_installed)
  add_test(NAME python.installed
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_installed.py
                   ${MAPF_PYTHON_TEST_PREFIX} ${CMAKE_SOURCE_DIR}/data
           WORKING_DIRECTORY ${MAPF_PYTHON_TEST_PREFIX})
  set_tests_properties(python.installed PROPERTIES
    LABELS python FIXTURES_REQUIRED mapf_python_installed
    ENVIRONMENT "PYTHONPATH=${MAPF_PYTHON_TEST_PREFIX}/${MAPF_PYTHON_INSTALL_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
