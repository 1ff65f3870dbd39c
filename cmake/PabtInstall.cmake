# Installing pabt as a CMake package: `cmake --install build --prefix P` puts
#   P/include/pabt/<layer>/...hpp      the headers (bt/, planner/, world/, executive/)
#   P/lib/libpabt_*.a                  the libraries (static)
#   P/bin/pabt                         the program
#   P/share/pabt/scenarios/            the scenario library and the robots
#   P/lib/cmake/pabt/                  pabtConfig.cmake, its version file, one targets file
#                                      per component
# so that a consumer writes `find_package(pabt REQUIRED COMPONENTS core)` and links
# `pabt::core` (docs/library.md).
#
# Include directories. Inside pabt every header includes the others by their path from the
# source root ("bt/tree.hpp"), and the build keeps it so. A consumer of the installed package
# writes <pabt/bt/tree.hpp>, which cannot collide with a header of its own or of another
# package. Installed targets therefore carry two directories: P/include (for <pabt/...>) and
# P/include/pabt (so that the installed headers' own "bt/..." includes resolve). Moving the
# sources under a pabt/ folder would give one directory, at the price of touching every
# include of the project.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PABT_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/pabt")
set(PABT_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/pabt")

# pabt_export_library(<target> NAME <name> COMPONENT <component>)
# Makes <target> available as pabt::<name>, in this build (an ALIAS) and once installed
# (in the export set of <component>, one of the components pabtConfig.cmake knows).
function(pabt_export_library target)
  cmake_parse_arguments(ARG "" "NAME;COMPONENT" "" ${ARGN})
  add_library(pabt::${ARG_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${ARG_NAME})
  install(TARGETS ${target} EXPORT pabt-${ARG_COMPONENT}-targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${PABT_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY PABT_EXPORTED_COMPONENTS ${ARG_COMPONENT})
endfunction()

# pabt_install_headers(<layer folder> [EXCLUDE <pattern>...])
# Installs the folder's headers (recursively) under include/pabt/<folder>.
function(pabt_install_headers folder)
  cmake_parse_arguments(ARG "" "" "EXCLUDE" ${ARGN})
  set(excludes)
  foreach(pattern IN LISTS ARG_EXCLUDE)
    list(APPEND excludes PATTERN "${pattern}" EXCLUDE)
  endforeach()
  install(DIRECTORY "${PABT_SOURCE_ROOT}/${folder}/"
    DESTINATION "${PABT_INSTALL_INCLUDEDIR}/${folder}"
    FILES_MATCHING PATTERN "*.hpp" ${excludes})
endfunction()

# The package files, the data and the licence; called once, after every layer.
function(pabt_install_package)
  get_property(components GLOBAL PROPERTY PABT_EXPORTED_COMPONENTS)
  list(REMOVE_DUPLICATES components)
  foreach(component IN LISTS components)
    install(EXPORT pabt-${component}-targets NAMESPACE pabt::
      FILE pabt-${component}-targets.cmake DESTINATION ${PABT_INSTALL_CMAKEDIR})
  endforeach()

  configure_package_config_file(
    "${PABT_SOURCE_ROOT}/cmake/pabtConfig.cmake.in" "${PROJECT_BINARY_DIR}/pabtConfig.cmake"
    INSTALL_DESTINATION ${PABT_INSTALL_CMAKEDIR})
  # 0.x: a minor version may break the API, so only the same minor version is compatible.
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/pabtConfigVersion.cmake"
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES
    "${PROJECT_BINARY_DIR}/pabtConfig.cmake"
    "${PROJECT_BINARY_DIR}/pabtConfigVersion.cmake"
    "${PABT_SOURCE_ROOT}/cmake/pabtWrappedDependencies.cmake"
    DESTINATION ${PABT_INSTALL_CMAKEDIR})

  install(DIRECTORY "${PABT_SOURCE_ROOT}/scenarios/"
    DESTINATION "${CMAKE_INSTALL_DATADIR}/pabt/scenarios")
  install(FILES "${PABT_SOURCE_ROOT}/LICENSE" DESTINATION "${CMAKE_INSTALL_DOCDIR}")
endfunction()
