# aobest's tests: doctest executables whose test cases ctest discovers one by
# one, compile-time checks, compile-fail checks and consumer projects.
find_package(doctest 2.4 REQUIRED)
include(doctest)

add_library(aobest_test_main OBJECT doctest_main.cpp)
target_link_libraries(aobest_test_main PUBLIC doctest::doctest)

function(aobest_add_test_executable name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE aobest::core aobest_test_main)
    target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
        target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
    endif()
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        # GCC 12 reports std::string concatenation as overlapping memcpy (GCC bug 105329).
        target_compile_options(${name} PRIVATE -Wno-restrict)
    endif()
    doctest_discover_tests(${name})
endfunction()

aobest_add_test_executable(aobest-unit-tests
    unit/geometry/pose.cpp
    unit/sampling/random.cpp
    unit/sampling/grid_cell_map.cpp
    unit/sampling/piecewise_linear_velocity.cpp
    unit/sampling/normal_quantile.cpp
    unit/belief/particle_belief.cpp
    unit/cost/spring_work.cpp
    unit/models/impedance.cpp
    unit/models/assembly_dynamics.cpp
    unit/models/particle_goal_ball.cpp
    unit/models/monte_carlo.cpp
    unit/models/bad_input.cpp
    unit/planners/search_tree.cpp
    unit/planners/best.cpp
    unit/planners/best_rules.cpp
    unit/planners/ao_x.cpp
    unit/planners/held_out_check.cpp
    unit/io/json.cpp
    unit/io/trajectory_export.cpp
    unit/io/scene_file.cpp)
target_compile_definitions(aobest-unit-tests PRIVATE AOBEST_SCENE_DIR="${PROJECT_SOURCE_DIR}/examples/scenes")

aobest_add_test_executable(aobest-static-tests static/concepts.cpp)

aobest_add_test_executable(aobest-analytic-tests
    backends/analytic/conformance.cpp
    backends/analytic/toy_peg.cpp)

if(TARGET aobest::bullet)
    aobest_add_test_executable(aobest-bullet-tests backends/bullet/conformance.cpp backends/bullet/peg.cpp
        backends/bullet/meshes.cpp backends/bullet/benchmark_scenes.cpp)
    target_link_libraries(aobest-bullet-tests PRIVATE aobest::bullet)
    target_compile_definitions(aobest-bullet-tests PRIVATE AOBEST_SCENE_DIR="${PROJECT_SOURCE_DIR}/examples/scenes")
endif()

if(TARGET aobest::simbody)
    aobest_add_test_executable(aobest-simbody-tests backends/simbody/cxx20_headers.cpp
        backends/simbody/conformance.cpp backends/simbody/peg.cpp)
    target_link_libraries(aobest-simbody-tests PRIVATE aobest::simbody)
    target_compile_definitions(aobest-simbody-tests PRIVATE AOBEST_SCENE_DIR="${PROJECT_SOURCE_DIR}/examples/scenes")
endif()
add_test(NAME simbody.compat_header_refuses_unknown_simbody
    COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/compat-refuses"
        -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/simbody_compat_refuses.cmake")
set_tests_properties(simbody.compat_header_refuses_unknown_simbody PROPERTIES
    PASS_REGULAR_EXPRESSION "does not hold Simbody 3.7's index-type macro")

add_subdirectory(static/compile_fail)
add_subdirectory(cmake)

# The harness, end to end: a plan made in one engine is rolled out in the
# other, and options that cannot go together are refused by name.
if(TARGET aobest-bench)
    add_test(NAME harness.refuses_held_out_with_ao_best
        COMMAND aobest-bench --scene toy-peg --planner ao-best --held-out 10 --queries 1 --time 1)
    set_tests_properties(harness.refuses_held_out_with_ao_best PROPERTIES
        PASS_REGULAR_EXPRESSION "--held-out: checks est and best plans")
    add_test(NAME harness.refuses_shortcut_without_ao_best
        COMMAND aobest-bench --scene toy-peg --planner best --shortcut 10 --queries 1 --time 1)
    set_tests_properties(harness.refuses_shortcut_without_ao_best PROPERTIES
        PASS_REGULAR_EXPRESSION "--shortcut: shortcuts AO-B-EST's solutions between rounds")
    add_test(NAME harness.refuses_unknown_eval_backend
        COMMAND aobest-bench --scene toy-peg --eval-backend warp --queries 1 --time 1)
    set_tests_properties(harness.refuses_unknown_eval_backend PROPERTIES
        PASS_REGULAR_EXPRESSION "--eval-backend: no scene 'toy-peg' on backend 'warp'")
    add_test(NAME harness.held_out_check
        COMMAND aobest-bench --scene toy-peg --planner best --held-out 20 --queries 2 --time 5 --rollouts 20)
    set_tests_properties(harness.held_out_check PROPERTIES
        PASS_REGULAR_EXPRESSION "held-out check passed +[0-2] of 2 queries")
    # --set replaces scene-file members before the file is read: what it sets
    # is checked like the file, and errors point at the object in the file.
    add_test(NAME harness.set_is_checked_as_the_file
        COMMAND aobest-bench --scene-file "${PROJECT_SOURCE_DIR}/examples/scenes/toy-peg.json" --backend analytic
            --set sampler.max_duration_s=0.01 --queries 1 --time 1)
    set_tests_properties(harness.set_is_checked_as_the_file PROPERTIES
        PASS_REGULAR_EXPRESSION "sampler.max_duration_s: value 0.01 must be >= sampler.min_duration_s = 0.05 \\(.*toy-peg.json:[0-9]+\\)")
    add_test(NAME harness.set_refuses_a_path_through_a_value
        COMMAND aobest-bench --scene-file "${PROJECT_SOURCE_DIR}/examples/scenes/toy-peg.json" --backend analytic
            --set goal.fraction.x=1 --queries 1 --time 1)
    set_tests_properties(harness.set_refuses_a_path_through_a_value PROPERTIES
        PASS_REGULAR_EXPRESSION "--set goal.fraction.x: 'x' is not inside an object")
    find_package(Python3 COMPONENTS Interpreter)
    if(Python3_Interpreter_FOUND)
        add_test(NAME harness.eval_json_both_readings
            COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:aobest-bench> -DPYTHON=${Python3_EXECUTABLE}
                -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/bench/eval_json_consistent.py
                -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/bench/eval_json.cmake)
    endif()
    if(TARGET aobest::bullet AND TARGET aobest::simbody)
        add_test(NAME harness.cross_engine_rollouts
            COMMAND aobest-bench --scene peg-3d --backend bullet --eval-backend simbody --planner est
                --queries 1 --time 20 --rollouts 10 --threads 2)
        set_tests_properties(harness.cross_engine_rollouts PROPERTIES
            PASS_REGULAR_EXPRESSION "backend bullet \\(rollouts on simbody\\).*solve rate +1.000")
    endif()
endif()

# The campaign runner: the Table I statistics against published values, and
# the quick campaigns under mpirun -np 2 (the same JSON as one rank, and
# every figure drawn from what they write).
find_package(Boost 1.74 CONFIG)
if(Boost_FOUND)
    aobest_add_test_executable(aobest-bench-tests bench/statistics.cpp)
    target_link_libraries(aobest-bench-tests PRIVATE Boost::headers)
    target_include_directories(aobest-bench-tests PRIVATE "${PROJECT_SOURCE_DIR}/examples/bench")
endif()
if(TARGET aobest-campaign)
    add_subdirectory(campaign)
endif()
