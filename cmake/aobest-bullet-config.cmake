# The `bullet` component of the installed aobest package: aobest::bullet,
# over Debian's double-precision Bullet found with pkg-config, and the
# `meshes` component its scenes read mesh files with.
include("${CMAKE_CURRENT_LIST_DIR}/aobest-meshes-config.cmake")
include("${CMAKE_CURRENT_LIST_DIR}/aobest-bullet.cmake")
aobest_find_bullet()
if(AOBEST_BULLET_FOUND AND aobest_meshes_FOUND)
    include("${CMAKE_CURRENT_LIST_DIR}/aobest-bullet-targets.cmake")
    set(aobest_bullet_FOUND TRUE)
else()
    set(aobest_bullet_FOUND FALSE)
    set(aobest_NOT_FOUND_MESSAGE "aobest: component 'bullet' needs Bullet's bullet-float64 pkg-config module (libbullet-dev) and Assimp (libassimp-dev)")
endif()
