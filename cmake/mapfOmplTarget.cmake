# mapf::ompl: OMPL as mapf links it. Included by the build (after find_package(ompl)) and by
# the installed mapfConfig.cmake (after find_dependency(ompl)), so both link OMPL alike.
#
# OMPL 1.5's omplConfig (Debian 12) defines variables, not a target. Its OMPL_LIBRARIES also
# lists boost .so files (filesystem) that only boost's -dev packages install; libompl.so
# records its own dependencies, so its first entry (libompl itself) is enough. The include
# directories of an imported target are system headers for their users: OMPL's headers warn
# under -Wpedantic.
if(NOT TARGET mapf::ompl)
  add_library(mapf::ompl INTERFACE IMPORTED)
  if(TARGET ompl::ompl)  # OMPL versions that export a target
    set_property(TARGET mapf::ompl PROPERTY INTERFACE_LINK_LIBRARIES ompl::ompl)
  else()
    list(GET OMPL_LIBRARIES 0 _mapf_ompl_library)
    set_target_properties(mapf::ompl PROPERTIES
      INTERFACE_LINK_LIBRARIES "${_mapf_ompl_library}"
      INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}")
    unset(_mapf_ompl_library)
  endif()
endif()
