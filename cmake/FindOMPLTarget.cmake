# OMPL 1.5.2's CMake config only sets OMPL_INCLUDE_DIRS / OMPL_LIBRARIES; wrap them in an
# imported target so consumers (and our exported package) can link `ompl::ompl`.
if(NOT TARGET ompl::ompl)
  find_package(ompl 1.5 REQUIRED CONFIG)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
