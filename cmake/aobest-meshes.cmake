# Finds Assimp, the mesh-file reader of aobest::meshes, as the imported target
# assimp::assimp (its own CMake package, Debian's libassimp-dev). Used by
# aobest's build and by the installed package's meshes component alike.
macro(aobest_find_meshes)
    if(NOT TARGET assimp::assimp)
        find_package(assimp CONFIG QUIET)
    endif()
    if(TARGET assimp::assimp)
        set(AOBEST_MESHES_FOUND TRUE)
    else()
        set(AOBEST_MESHES_FOUND FALSE)
    endif()
endmacro()
