# Finds Debian's double-precision Bullet through pkg-config, as the imported
# target PkgConfig::AOBEST_BULLET, and tinyobjloader (the mesh-file reader of
# the Bullet backend's scenes), as tinyobjloader::tinyobjloader. Used by
# aobest's build and by the installed package's bullet component alike, so
# both spell the dependencies the same way.
macro(aobest_find_bullet)
    find_package(PkgConfig QUIET)
    if(PkgConfig_FOUND AND NOT TARGET PkgConfig::AOBEST_BULLET)
        pkg_check_modules(AOBEST_BULLET QUIET IMPORTED_TARGET bullet-float64)
    endif()
    if(NOT TARGET tinyobjloader::tinyobjloader)
        find_package(tinyobjloader CONFIG QUIET)
    endif()
    if(TARGET PkgConfig::AOBEST_BULLET AND TARGET tinyobjloader::tinyobjloader)
        set(AOBEST_BULLET_FOUND TRUE)
    else()
        set(AOBEST_BULLET_FOUND FALSE)
    endif()
endmacro()
