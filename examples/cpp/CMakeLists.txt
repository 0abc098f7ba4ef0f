# mapf's C++ examples, built against an installed mapf:
#   cmake -S examples/cpp -B build-examples -DCMAKE_PREFIX_PATH=/path/to/prefix
#   cmake --build build-examples
cmake_minimum_required(VERSION 3.16)
project(mapf_examples LANGUAGES CXX)

find_package(mapf 0.1 REQUIRED)

# The examples' default inputs are the repository's bundled data/.
get_filename_component(MAPF_EXAMPLES_DATA ${CMAKE_CURRENT_SOURCE_DIR}/../../data ABSOLUTE)

# A MovingAI grid problem with the core library alone (no FCL, OMPL or CGAL).
add_executable(grid grid.cpp)
target_link_libraries(grid PRIVATE mapf::core)
target_compile_definitions(grid PRIVATE MAPF_EXAMPLES_DATA="${MAPF_EXAMPLES_DATA}")

# The API tour of docs/library.md: every way to load a problem, rules, solvers, validation,
# plan files, shaped agents.
add_executable(tour tour.cpp)
target_link_libraries(tour PRIVATE mapf::geometry)
target_compile_definitions(tour PRIVATE MAPF_EXAMPLES_DATA="${MAPF_EXAMPLES_DATA}")

# A fleet on a geometric scene: OMPL roadmap, CCBS with shapes, validation.
add_executable(fleet fleet.cpp)
target_link_libraries(fleet PRIVATE mapf::roadmaps)
target_compile_definitions(fleet PRIVATE MAPF_EXAMPLES_DATA="${MAPF_EXAMPLES_DATA}")
