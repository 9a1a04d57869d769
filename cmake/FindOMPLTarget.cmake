# OMPL 1.5.2's CMake config only sets OMPL_INCLUDE_DIRS / OMPL_LIBRARIES; wrap them in an
# imported target so consumers (and our exported package) can link `ompl::ompl`.
#
# The config names some libraries by absolute path (Boost's serialization, filesystem, system)
# that libompl-dev does not pull in; a missing one would only fail at link time with "No rule to
# make target". Check each here and stop with the file and the Debian package that provides it.
if(NOT TARGET ompl::ompl)
  find_package(ompl 1.5 REQUIRED CONFIG)
  foreach(_ompl_lib IN LISTS OMPL_LIBRARIES)
    if(IS_ABSOLUTE "${_ompl_lib}")
      set(_ompl_file "${_ompl_lib}")
    else()
      find_library(_ompl_found_${_ompl_lib} NAMES ${_ompl_lib})
      set(_ompl_file "${_ompl_found_${_ompl_lib}}")
    endif()
    if(NOT EXISTS "${_ompl_file}")
      get_filename_component(_ompl_name "${_ompl_lib}" NAME_WE)
      string(REGEX REPLACE "^lib" "" _ompl_name "${_ompl_name}")
      string(REPLACE "_" "-" _ompl_name "${_ompl_name}")
      message(FATAL_ERROR "OMPL links ${_ompl_lib}, which is missing: install Debian's "
        "lib${_ompl_name}-dev (scripts/deps does)")
    endif()
  endforeach()
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
