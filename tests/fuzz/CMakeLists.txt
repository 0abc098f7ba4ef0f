# libFuzzer targets, one per reader (tests/fuzz/README.md; tests/fuzz/run.sh builds and runs
# them). Every library is instrumented (the top CMakeLists.txt adds -fsanitize=fuzzer-no-link,
# address, undefined under MAPF_FUZZ); each executable links libFuzzer's main.
set(MAPF_FUZZ_TARGETS
    movingai_map movingai_scen instance plan_json plan_text graphml
    ccbs_map ccbs_task ccbs_config ccbs_log scene obj shape_spec bench_csv)

file(GLOB MAPF_FUZZ_TARGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets/*.cpp)
add_library(mapf_fuzz_targets STATIC ${MAPF_FUZZ_TARGET_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_support.cpp)
target_link_libraries(mapf_fuzz_targets PUBLIC mapf_core mapf_geometry mapf_roadmaps mapf_tool_lib)
target_compile_definitions(mapf_fuzz_targets PRIVATE MAPF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_custom_target(mapf_fuzz)
foreach(name IN LISTS MAPF_FUZZ_TARGETS)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_main.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE MAPF_FUZZ_TARGET="${name}")
  target_link_libraries(fuzz_${name} PRIVATE mapf_fuzz_targets)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(mapf_fuzz fuzz_${name})
endforeach()
