# Install rules and the exported CMake package `aobest`, with one component
# per target (core now; bullet and simbody when their engines are found).
# Downstream: find_package(aobest CONFIG REQUIRED [COMPONENTS ...]).

include(CMakePackageConfigHelpers)

set(AOBEST_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/cmake/aobest")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")

install(TARGETS aobest_core EXPORT aobest-core-targets)
install(EXPORT aobest-core-targets
    NAMESPACE aobest::
    FILE aobest-core-targets.cmake
    DESTINATION "${AOBEST_CMAKE_INSTALL_DIR}")

# A backend component: its target's export, and the files that find its
# engine again on the consumer's side.
function(aobest_install_component name)
    if(NOT TARGET aobest_${name})
        return()
    endif()
    install(TARGETS aobest_${name} EXPORT aobest-${name}-targets)
    install(EXPORT aobest-${name}-targets
        NAMESPACE aobest::
        FILE aobest-${name}-targets.cmake
        DESTINATION "${AOBEST_CMAKE_INSTALL_DIR}")
    install(FILES
        "${PROJECT_SOURCE_DIR}/cmake/aobest-${name}.cmake"
        "${PROJECT_SOURCE_DIR}/cmake/aobest-${name}-config.cmake"
        DESTINATION "${AOBEST_CMAKE_INSTALL_DIR}")
endfunction()
aobest_install_component(meshes)
aobest_install_component(bullet)
aobest_install_component(simbody)

configure_package_config_file(
    "${PROJECT_SOURCE_DIR}/cmake/aobest-config.cmake.in"
    "${PROJECT_BINARY_DIR}/aobest-config.cmake"
    INSTALL_DESTINATION "${AOBEST_CMAKE_INSTALL_DIR}")
write_basic_package_version_file(
    "${PROJECT_BINARY_DIR}/aobest-config-version.cmake"
    COMPATIBILITY SameMinorVersion
    ARCH_INDEPENDENT)
install(FILES
    "${PROJECT_BINARY_DIR}/aobest-config.cmake"
    "${PROJECT_BINARY_DIR}/aobest-config-version.cmake"
    DESTINATION "${AOBEST_CMAKE_INSTALL_DIR}")
