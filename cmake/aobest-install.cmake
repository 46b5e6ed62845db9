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

if(TARGET aobest_bullet)
    install(TARGETS aobest_bullet EXPORT aobest-bullet-targets)
    install(EXPORT aobest-bullet-targets
        NAMESPACE aobest::
        FILE aobest-bullet-targets.cmake
        DESTINATION "${AOBEST_CMAKE_INSTALL_DIR}")
    install(FILES
        "${PROJECT_SOURCE_DIR}/cmake/aobest-bullet.cmake"
        "${PROJECT_SOURCE_DIR}/cmake/aobest-bullet-config.cmake"
        DESTINATION "${AOBEST_CMAKE_INSTALL_DIR}")
endif()

if(TARGET aobest_simbody)
    install(TARGETS aobest_simbody EXPORT aobest-simbody-targets)
    install(EXPORT aobest-simbody-targets
        NAMESPACE aobest::
        FILE aobest-simbody-targets.cmake
        DESTINATION "${AOBEST_CMAKE_INSTALL_DIR}")
    install(FILES
        "${PROJECT_SOURCE_DIR}/cmake/aobest-simbody.cmake"
        "${PROJECT_SOURCE_DIR}/cmake/aobest-simbody-config.cmake"
        DESTINATION "${AOBEST_CMAKE_INSTALL_DIR}")
endif()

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
