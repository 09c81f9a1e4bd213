# OMPL as an imported target (Debian's omplConfig.cmake only sets variables). Used by the
# build and, installed next to hyperspringConfig.cmake, by find_package(hyperspring):
# the core is a static library, so its link interface names hyperspring::ompl.
# Only libompl itself is linked: OMPL_LIBRARIES also lists the Boost libraries' unversioned
# .so names, which exist only with the Boost -dev packages; libompl.so brings its own
# runtime dependencies (DT_NEEDED).
if(NOT TARGET hyperspring::ompl)
  list(GET OMPL_LIBRARIES 0 _hyperspring_ompl_library)
  add_library(hyperspring::ompl INTERFACE IMPORTED)
  set_target_properties(hyperspring::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${_hyperspring_ompl_library}")
  unset(_hyperspring_ompl_library)
endif()
