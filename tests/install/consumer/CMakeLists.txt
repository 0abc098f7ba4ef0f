# Part of tests/install/test_install.sh: after find_package(mapf), every dependency a mapf
# target names must be a target that mapfConfig.cmake found. (A missing find_dependency
# leaves a bare name such as "yaml-cpp" or "fcl" that the linker may resolve by luck on one
# machine and not on the next.) mapf::core must not bring FCL, OMPL or CGAL.
cmake_minimum_required(VERSION 3.16)
project(mapf_package_check LANGUAGES CXX)

# SameMajorVersion: 0.1 is found, 1.0 is not.
find_package(mapf 1.0 QUIET)
if(mapf_FOUND)
  message(SEND_ERROR "find_package(mapf 1.0) accepted version ${mapf_VERSION}")
endif()
find_package(mapf 0.1 REQUIRED)

set(problems FALSE)

foreach(target mapf::core mapf::geometry mapf::roadmaps)
  if(NOT TARGET ${target})
    message(SEND_ERROR "find_package(mapf) does not define ${target}")
    set(problems TRUE)
    continue()
  endif()
  get_target_property(deps ${target} INTERFACE_LINK_LIBRARIES)
  foreach(dep IN LISTS deps)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
    if(NOT TARGET "${dep}")
      message(SEND_ERROR "${target} links '${dep}', which is not a target after find_package(mapf)")
      set(problems TRUE)
    endif()
    if(target STREQUAL "mapf::core" AND dep MATCHES "fcl|ompl|CGAL|Eigen|ccd|CCD|yaml|mapf::")
      message(SEND_ERROR "mapf::core links '${dep}': the core library must not need it")
      set(problems TRUE)
    endif()
  endforeach()
endforeach()
if(NOT problems)
  message(STATUS "mapf ${mapf_VERSION}: every target's dependencies are found")
endif()
