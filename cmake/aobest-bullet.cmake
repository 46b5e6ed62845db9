# Finds Debian's double-precision Bullet through pkg-config, as the imported
# target PkgConfig::AOBEST_BULLET. Used by aobest's build and by the installed
# package's bullet component alike, so both spell the dependency the same way.
macro(aobest_find_bullet)
    find_package(PkgConfig QUIET)
    if(PkgConfig_FOUND AND NOT TARGET PkgConfig::AOBEST_BULLET)
        pkg_check_modules(AOBEST_BULLET QUIET IMPORTED_TARGET bullet-float64)
    endif()
    if(TARGET PkgConfig::AOBEST_BULLET)
        set(AOBEST_BULLET_FOUND TRUE)
    else()
        set(AOBEST_BULLET_FOUND FALSE)
    endif()
endmacro()
