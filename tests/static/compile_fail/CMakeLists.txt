# Compile-fail tests (after fmt's): each expected failure is paired with a
# control built from the same source that must compile. ctest builds the
# target; the failing case passes only when the build fails with a
# diagnostic naming the concept.
function(aobest_compile_test name)
    cmake_parse_arguments(arg "" "EXPECT_DIAGNOSTIC" "DEFINITIONS" ${ARGN})
    add_executable(${name} EXCLUDE_FROM_ALL best_with_dynamics.cpp)
    target_link_libraries(${name} PRIVATE aobest::core)
    target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
    target_compile_definitions(${name} PRIVATE ${arg_DEFINITIONS})
    set(build "${CMAKE_COMMAND}" --build "${PROJECT_BINARY_DIR}" --target ${name} --config $<CONFIG>)
    if(arg_EXPECT_DIAGNOSTIC)
        aobest_add_expect_test(${name} EXIT nonzero MATCH "${arg_EXPECT_DIAGNOSTIC}" COMMAND ${build})
    else()
        add_test(NAME ${name} COMMAND ${build})
    endif()
    # One build of this tree at a time.
    set_tests_properties(${name} PROPERTIES RESOURCE_LOCK build_tree)
endfunction()

aobest_compile_test(compile_fail.best_without_propagate
    DEFINITIONS AOBEST_BROKEN_DYNAMICS
    EXPECT_DIAGNOSTIC "satisfaction of [^ ]*DynamicsBackend<")
aobest_compile_test(compile_control.best_with_dynamics)
