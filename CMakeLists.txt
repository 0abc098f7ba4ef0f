cmake_minimum_required(VERSION 3.16)
project(mapf VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The static libraries also link into the Python module (python/), a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(MAPF_WERROR "Treat warnings as errors (on in CI)" OFF)
option(MAPF_BUILD_TESTS "Build the GoogleTest suite" ON)

# Aggregates with default member initializers are often initialised partly, on purpose.
add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
if(MAPF_WERROR)
  add_compile_options(-Werror)
endif()

# lib/: the model, file formats, validation and the discrete and continuous solvers.
# Only the standard library and tinyxml2 (GraphML / Continuous-CBS XML) are needed here.
find_package(tinyxml2 REQUIRED)
find_package(Threads REQUIRED)
file(GLOB_RECURSE MAPF_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lib/*.cpp)
add_library(mapf_core STATIC ${MAPF_CORE_SOURCES})
target_include_directories(mapf_core PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(mapf_core PUBLIC tinyxml2::tinyxml2 Threads::Threads)

# geometry/: shapes and swept-volume conflicts (FCL, libccd, Eigen, CGAL).
file(GLOB_RECURSE MAPF_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/geometry/*.cpp)
if(MAPF_GEOMETRY_SOURCES)
  find_package(Eigen3 REQUIRED NO_MODULE)
  find_package(fcl REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)
  find_package(CGAL REQUIRED)  # convex hulls in 3D (geometry/convex_hull.cpp)
  add_library(mapf_geometry STATIC ${MAPF_GEOMETRY_SOURCES})
  target_include_directories(mapf_geometry PUBLIC ${CMAKE_SOURCE_DIR}/geometry)
  target_link_libraries(mapf_geometry PUBLIC mapf_core Eigen3::Eigen fcl PkgConfig::CCD CGAL::CGAL)
  # bench/geometry.sh: pair queries per second and roadmap annotation time (not part of ctest).
  add_executable(mapf_geometry_bench ${CMAKE_SOURCE_DIR}/bench/geometry_bench.cpp)
  target_link_libraries(mapf_geometry_bench PRIVATE mapf_geometry)
endif()

# roadmaps/: scenes and OMPL roadmap builders.
file(GLOB_RECURSE MAPF_ROADMAP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/roadmaps/*.cpp)
if(MAPF_ROADMAP_SOURCES)
  find_package(ompl REQUIRED)
  find_package(yaml-cpp REQUIRED)  # scene files (roadmaps/scene.cpp)
  add_library(mapf_roadmaps STATIC ${MAPF_ROADMAP_SOURCES})
  target_include_directories(mapf_roadmaps PUBLIC ${CMAKE_SOURCE_DIR}/roadmaps)
  target_include_directories(mapf_roadmaps SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})  # OMPL's headers warn under -Wpedantic
  # libompl alone: Debian's omplConfig also lists boost .so links (filesystem) that only
  # boost's -dev packages install; libompl.so records its own dependencies.
  list(GET OMPL_LIBRARIES 0 MAPF_OMPL_LIBRARY)
  target_link_libraries(mapf_roadmaps PUBLIC mapf_core mapf_geometry ${MAPF_OMPL_LIBRARY} yaml-cpp)
endif()

# tools/: the `mapf` command.
# Every tools/*.cpp but main.cpp goes into mapf_tool_lib, which the tests link too.
file(GLOB_RECURSE MAPF_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/*.cpp)
list(REMOVE_ITEM MAPF_TOOL_SOURCES ${CMAKE_SOURCE_DIR}/tools/main.cpp)
add_library(mapf_tool_lib STATIC ${MAPF_TOOL_SOURCES})
target_include_directories(mapf_tool_lib PUBLIC ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(mapf_tool_lib PUBLIC mapf_core)
if(TARGET mapf_geometry)
  # mapf validate checks plans of shaped agents with geometry/shaped_validation.
  target_link_libraries(mapf_tool_lib PUBLIC mapf_geometry)
endif()
if(TARGET mapf_roadmaps)
  # mapf roadmap / render / demo and the --scene problem option.
  target_link_libraries(mapf_tool_lib PUBLIC mapf_roadmaps)
endif()
add_executable(mapf ${CMAKE_SOURCE_DIR}/tools/main.cpp)
target_link_libraries(mapf PRIVATE mapf_tool_lib)
if(TARGET mapf_geometry)
  target_link_libraries(mapf PRIVATE mapf_geometry)
  # main() registers the geometry module's shaped agents with CCBS (geometry/ccbs_shapes.hpp).
  target_compile_definitions(mapf PRIVATE MAPF_HAVE_GEOMETRY=1)
endif()
if(TARGET mapf_roadmaps)
  target_link_libraries(mapf PRIVATE mapf_roadmaps)
endif()

if(MAPF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE MAPF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  add_executable(mapf_tests ${MAPF_TEST_SOURCES})
  target_include_directories(mapf_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(mapf_tests PRIVATE mapf_core mapf_tool_lib GTest::gtest GTest::gtest_main)
  if(TARGET mapf_geometry)
    target_link_libraries(mapf_tests PRIVATE mapf_geometry)
  endif()
  if(TARGET mapf_roadmaps)
    target_link_libraries(mapf_tests PRIVATE mapf_roadmaps)
  endif()
  # Tests find data/benchmarks (the bundled sample) and the mapf binary through these.
  target_compile_definitions(mapf_tests PRIVATE
    MAPF_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    MAPF_BINARY="$<TARGET_FILE:mapf>")
  add_dependencies(mapf_tests mapf)
  gtest_discover_tests(mapf_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endif()

# bench/fetch-data.sh against a file:// mirror made from data/benchmarks (no network).
if(MAPF_BUILD_TESTS)
  add_test(NAME FetchData.FileMirrorOfTheBundledSample
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/fetch_data_test.sh ${CMAKE_SOURCE_DIR})
endif()

# python/: the Python bindings (`import mapf`, pybind11); docs/python.md.
option(MAPF_PYTHON "Build the Python bindings" OFF)
if(MAPF_PYTHON)
  add_subdirectory(python)
endif()
