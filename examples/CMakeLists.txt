# Examples a user copies, each on the library's public headers only, and
# (benchmark_harness/) the benchmark harness: the README's demo, aobest-plan,
# aobest-bench, the campaigns of the paper's experiments and their tools.
# Every executable goes to build/examples/.

# A target over aobest::core and each physics backend that was found
# and of aobest::meshes (AOBEST_BENCH_WITH_<BACKEND> / _MESHES tell the
# sources which), warnings on.
function(aobest_use_library target)
    target_link_libraries(${target} PRIVATE aobest::core)
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
        target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
    endif()
    if(TARGET aobest::meshes)
        target_link_libraries(${target} PRIVATE aobest::meshes)
        target_compile_definitions(${target} PRIVATE AOBEST_BENCH_WITH_MESHES)
    endif()
    if(TARGET aobest::bullet)
        target_link_libraries(${target} PRIVATE aobest::bullet)
        target_compile_definitions(${target} PRIVATE AOBEST_BENCH_WITH_BULLET)
    endif()
    if(TARGET aobest::simbody)
        target_link_libraries(${target} PRIVATE aobest::simbody)
        target_compile_definitions(${target} PRIVATE AOBEST_BENCH_WITH_SIMBODY)
    endif()
endfunction()

# An executable of examples/, in build/examples/.
function(aobest_add_executable name)
    add_executable(${name} ${ARGN})
    aobest_use_library(${name})
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/examples")
endfunction()

aobest_add_executable(aobest-custom-dynamics custom_dynamics.cpp)
aobest_add_executable(aobest-custom-cost custom_cost.cpp)
if(TARGET aobest::bullet)
    aobest_add_executable(aobest-plan-scene-file plan_scene_file.cpp)
endif()

add_subdirectory(benchmark_harness)
