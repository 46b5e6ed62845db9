cmake_minimum_required(VERSION 3.21)
project(aobest
    VERSION 0.2.0
    DESCRIPTION "Robust, compliant assembly by optimal belief-space planning (AO-B-EST)"
    LANGUAGES CXX)

# Options default to "am I the top-level project", so a parent that uses
# add_subdirectory() gets the library targets only.
option(AOBEST_BUILD_TESTS "Build aobest's tests" ${PROJECT_IS_TOP_LEVEL})
option(AOBEST_BUILD_EXAMPLES "Build aobest's examples, demo and benchmark harness" ${PROJECT_IS_TOP_LEVEL})
option(AOBEST_INSTALL "Generate aobest's install rules" ${PROJECT_IS_TOP_LEVEL})
option(AOBEST_WITH_BULLET "Provide aobest::bullet when Bullet (double precision) is found" ON)
option(AOBEST_WITH_SIMBODY "Provide aobest::simbody when Simbody is found" ON)

include(GNUInstallDirs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 CONFIG REQUIRED)

# aobest::core: concepts, belief, sampling, cost, planners, the assembly model
# and the analytic backend. Header-only; needs Eigen, and nlohmann's JSON
# for the trajectory export (io/trajectory_export.hpp).
add_library(aobest_core INTERFACE)
add_library(aobest::core ALIAS aobest_core)
set_target_properties(aobest_core PROPERTIES EXPORT_NAME core)
target_include_directories(aobest_core INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(aobest_core INTERFACE cxx_std_20)
target_link_libraries(aobest_core INTERFACE Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json)

# aobest::meshes: mesh files as CAD exports them (STL, PLY, OBJ, glTF, ...),
# read with Assimp (libassimp-dev), and their convex pieces
# (io/mesh_file.hpp, io/mesh_pieces.hpp). Only when Assimp is found.
include(cmake/aobest-meshes.cmake)
aobest_find_meshes()
if(AOBEST_MESHES_FOUND)
    add_library(aobest_meshes INTERFACE)
    add_library(aobest::meshes ALIAS aobest_meshes)
    set_target_properties(aobest_meshes PROPERTIES EXPORT_NAME meshes)
    target_link_libraries(aobest_meshes INTERFACE aobest_core assimp::assimp)
else()
    message(STATUS "aobest: no aobest::meshes (needs libassimp-dev)")
endif()

# aobest::bullet: the Bullet backend, over Debian's double-precision Bullet
# (pkg-config module bullet-float64), with aobest::meshes for the mesh files
# of its scenes. Only when both are found.
if(AOBEST_WITH_BULLET)
    include(cmake/aobest-bullet.cmake)
    aobest_find_bullet()
    if(AOBEST_BULLET_FOUND AND TARGET aobest_meshes)
        add_library(aobest_bullet INTERFACE)
        add_library(aobest::bullet ALIAS aobest_bullet)
        set_target_properties(aobest_bullet PROPERTIES EXPORT_NAME bullet)
        target_link_libraries(aobest_bullet INTERFACE aobest_meshes PkgConfig::AOBEST_BULLET)
    else()
        message(STATUS "aobest: no aobest::bullet (needs libbullet-dev and libassimp-dev)")
    endif()
endif()

# aobest::simbody: the Simbody backend, over Debian's Simbody 3.7, with the
# generated C++20 compatibility header first on its include path
# (cmake/aobest-simbody.cmake). Only when Simbody is found.
if(AOBEST_WITH_SIMBODY)
    include(cmake/aobest-simbody.cmake)
    aobest_find_simbody()
    if(AOBEST_SIMBODY_FOUND)
        add_library(aobest_simbody INTERFACE)
        add_library(aobest::simbody ALIAS aobest_simbody)
        set_target_properties(aobest_simbody PROPERTIES EXPORT_NAME simbody)
        target_include_directories(aobest_simbody BEFORE INTERFACE
            $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/aobest-simbody-compat>)
        target_link_libraries(aobest_simbody INTERFACE aobest_core SimTKsimbody SimTKmath SimTKcommon)
    else()
        message(STATUS "aobest: no aobest::simbody (needs libsimbody-dev)")
    endif()
endif()

if(AOBEST_INSTALL)
    include(cmake/aobest-install.cmake)
endif()

if(AOBEST_BUILD_EXAMPLES)
    add_subdirectory(examples)
endif()

if(AOBEST_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
