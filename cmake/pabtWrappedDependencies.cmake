# OMPL and Bullet come without a usable imported target (OMPL's config sets variables only;
# Bullet's CONFIG mode gives relative paths, so it is found in module mode). pabt's libraries
# link these two wrappers instead. The build and the installed pabtConfig.cmake both create
# them from this file, from the OMPL and Bullet found on the machine at hand, so that an
# installed pabt does not carry the build machine's library paths.

# After find_package(ompl): pabt::wrapped_ompl. Debian's OMPL_LIBRARIES also names three Boost
# libraries that only the libboost-*-dev packages ship; libompl.so already links them, so only
# libompl is kept. Extra arguments (GLOBAL) go to add_library.
function(pabt_wrap_ompl)
  if(TARGET pabt::wrapped_ompl)
    return()
  endif()
  set(libraries ${OMPL_LIBRARIES})
  list(FILTER libraries INCLUDE REGEX "libompl")
  add_library(pabt::wrapped_ompl INTERFACE IMPORTED ${ARGN})
  set_target_properties(pabt::wrapped_ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${libraries}")
endfunction()

# After find_package(Bullet MODULE): pabt::wrapped_bullet (single precision, as Debian's).
function(pabt_wrap_bullet)
  if(TARGET pabt::wrapped_bullet)
    return()
  endif()
  add_library(pabt::wrapped_bullet INTERFACE IMPORTED ${ARGN})
  set_target_properties(pabt::wrapped_bullet PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${BULLET_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${BULLET_LIBRARIES}")
endfunction()
