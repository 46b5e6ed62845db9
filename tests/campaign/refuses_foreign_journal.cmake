# --resume with a journal another campaign wrote stops with an error that
# names the journal, and leaves the journal as it was.
file(MAKE_DIRECTORY "${WORK_DIR}")
set(journal "${WORK_DIR}/fig6.json.journal")
set(foreign "aobest-campaign journal 1: convergence on bullet, 3 s, 0 expansions, seed 1, 1 rank(s);\nplan 0 0\t0 inf inf 10 5 0 0 0\n")
file(WRITE "${journal}" "${foreign}")
execute_process(COMMAND "${CAMPAIGN}" fig6 --quick --resume --out "${WORK_DIR}/fig6.json"
    RESULT_VARIABLE failed ERROR_VARIABLE errors OUTPUT_QUIET)
if(NOT failed)
    message(FATAL_ERROR "a foreign journal was resumed")
endif()
string(FIND "${errors}" "--resume: journal '${journal}' is of another campaign" named)
if(named EQUAL -1)
    message(FATAL_ERROR "the error does not name the journal:\n${errors}")
endif()
file(READ "${journal}" after)
if(NOT after STREQUAL foreign)
    message(FATAL_ERROR "the foreign journal was changed")
endif()
