# The `simbody` component of the installed aobest package: aobest::simbody,
# over Debian's Simbody. The C++20 compatibility header is generated here,
# at the consumer's configure time, from the consumer's installed Simbody,
# and put first on aobest::simbody's include path (see aobest-simbody.cmake).
include("${CMAKE_CURRENT_LIST_DIR}/aobest-simbody.cmake")
aobest_find_simbody()
if(AOBEST_SIMBODY_FOUND)
    include("${CMAKE_CURRENT_LIST_DIR}/aobest-simbody-targets.cmake")
    set_property(TARGET aobest::simbody PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${CMAKE_BINARY_DIR}/aobest-simbody-compat")
    set(aobest_simbody_FOUND TRUE)
else()
    set(aobest_simbody_FOUND FALSE)
    set(aobest_NOT_FOUND_MESSAGE "aobest: component 'simbody' needs Simbody's SimbodyConfig.cmake (libsimbody-dev)")
endif()
