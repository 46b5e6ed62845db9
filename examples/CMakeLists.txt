# Examples, the README's demo and the benchmark harness.
function(aobest_add_example name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE aobest::core)
    target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/bench")
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
        target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
    endif()
endfunction()

aobest_add_example(aobest-bench bench/aobest_bench.cpp)
aobest_add_example(aobest-demo toy_peg_demo.cpp)
