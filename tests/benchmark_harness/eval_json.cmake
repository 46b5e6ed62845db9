# aobest-bench's JSON gives both readings of its rollouts, consistent with
# each other and with the per-rollout columns (eval_json_consistent.py).
# The expansion budget ends the queries; the time only caps them, so that a
# slow build (a sanitizer's) plans the same trees.
execute_process(COMMAND "${BENCH}" --scene toy-peg --planner best --queries 2 --time 300 --max-expansions 20000
                        --rollouts 30 --json "${WORK_DIR}/eval.json"
                RESULT_VARIABLE planned OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT planned EQUAL 0)
    message(FATAL_ERROR "aobest-bench failed (${planned}): ${out}${err}")
endif()
if(NOT out MATCHES "mean Monte-Carlo success [0-9.]+ strict" OR NOT out MATCHES "[0-9.]+ as executed")
    message(FATAL_ERROR "aobest-bench printed no strict and as-executed success: ${out}")
endif()
execute_process(COMMAND "${PYTHON}" "${CHECK}" "${WORK_DIR}/eval.json" 30 RESULT_VARIABLE checked)
if(NOT checked EQUAL 0)
    message(FATAL_ERROR "the JSON's readings disagree")
endif()
# examples/plots/rollout_failures.py reads the same file and counts each rollout once.
execute_process(COMMAND "${PYTHON}" "${FAILURES}" "${WORK_DIR}/eval.json" RESULT_VARIABLE counted)
if(NOT counted EQUAL 0)
    message(FATAL_ERROR "rollout_failures.py miscounts the file's rollouts")
endif()
