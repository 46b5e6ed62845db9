# The bad-input suite: each case of cases.txt is the test bad_input.NAME,
# run by run_case.py (Debian's python3, which install-deps.sh brings in with
# python3-matplotlib). A new case is one line of cases.txt.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
    message(STATUS "aobest: no bad_input.* tests (needs python3)")
    return()
endif()

set(cases "${CMAKE_CURRENT_SOURCE_DIR}/cases.txt")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${cases}")
# Names only: a whole line would be split at its brackets as a CMake list.
file(READ "${cases}" text)
string(REGEX MATCHALL "\n[a-z0-9_]+ \\|" heads "${text}")
foreach(head IN LISTS heads)
    string(REGEX MATCH "[a-z0-9_]+" name "${head}")
    add_test(NAME bad_input.${name}
        COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/run_case.py" "${cases}" ${name}
            --bin $<TARGET_FILE_DIR:aobest-plan> --scenes "${PROJECT_SOURCE_DIR}/examples/scenes"
            --files "${CMAKE_CURRENT_SOURCE_DIR}/files" --work "${CMAKE_CURRENT_BINARY_DIR}/cases")
endforeach()

# Ctrl-C during planning: the tool stops, says so, exits 130, writes nothing.
add_test(NAME bad_input.interrupt_plan
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh" "${CMAKE_CURRENT_BINARY_DIR}/interrupt/plan"
        $<TARGET_FILE:aobest-plan> "${PROJECT_SOURCE_DIR}/examples/scenes/peg-3d.json" --backend bullet --time 60
        --out "${CMAKE_CURRENT_BINARY_DIR}/interrupt/plan/peg")
add_test(NAME bad_input.interrupt_bench
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh" "${CMAKE_CURRENT_BINARY_DIR}/interrupt/bench"
        $<TARGET_FILE:aobest-bench> --scene peg-3d --backend bullet --time 60 --queries 3
        --json "${CMAKE_CURRENT_BINARY_DIR}/interrupt/bench/out.json")
