# The `meshes` component of the installed aobest package: aobest::meshes, over
# Assimp (libassimp-dev).
include("${CMAKE_CURRENT_LIST_DIR}/aobest-meshes.cmake")
aobest_find_meshes()
if(AOBEST_MESHES_FOUND)
    if(NOT TARGET aobest::meshes)
        include("${CMAKE_CURRENT_LIST_DIR}/aobest-meshes-targets.cmake")
    endif()
    set(aobest_meshes_FOUND TRUE)
else()
    set(aobest_meshes_FOUND FALSE)
    set(aobest_NOT_FOUND_MESSAGE "aobest: component 'meshes' needs Assimp (libassimp-dev)")
endif()
