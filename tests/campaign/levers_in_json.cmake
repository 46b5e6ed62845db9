# A campaign planned with departures from the paper says so in its JSON, and
# its journal does not pass for one of the paper's settings.
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND "${CAMPAIGN}" fig4 --quick --shortcut 5 --set planner.goal_bias=0.2
        --out "${WORK_DIR}/fig4.json"
    RESULT_VARIABLE failed ERROR_VARIABLE errors OUTPUT_QUIET)
if(failed)
    message(FATAL_ERROR "the campaign failed (${failed}):\n${errors}")
endif()
file(READ "${WORK_DIR}/fig4.json" json)
string(JSON trials GET "${json}" levers shortcut_trials)
string(JSON member GET "${json}" levers set 0)
if(NOT trials EQUAL 5 OR NOT member STREQUAL "planner.goal_bias=0.2")
    message(FATAL_ERROR "the levers are not in the JSON: shortcut_trials ${trials}, set ${member}")
endif()
execute_process(COMMAND "${CAMPAIGN}" fig4 --quick --resume --out "${WORK_DIR}/fig4.json"
    RESULT_VARIABLE resumed ERROR_VARIABLE errors OUTPUT_QUIET)
if(NOT resumed)
    message(FATAL_ERROR "a journal planned with levers was resumed without them")
endif()
