# Draws every figure from the quick campaigns' JSON, twice. Each figure must
# be drawn, and the same JSON must give byte-identical PNG and SVG files (no
# date, fixed ids), so that a redrawn figure shows in git only when its data
# changed.
set(figures fig4 fig5 fig6 table1 fig2 scenes)
file(REMOVE_RECURSE "${WORK_DIR}")  # a figure left by an earlier run must not count
foreach(pass first second)
    execute_process(COMMAND "${PYTHON}" "${PLOT}" --out "${WORK_DIR}/${pass}" --scenes "${SCENES}"
            "${RESULTS}/fig4.json" "${RESULTS}/fig6.json" "${RESULTS}/table1.json" "${RESULTS}/fig2.json"
        RESULT_VARIABLE failed OUTPUT_VARIABLE drawn ERROR_VARIABLE errors)
    if(failed)
        message(FATAL_ERROR "plot_campaign.py failed (${failed}):\n${drawn}${errors}")
    endif()
endforeach()
foreach(figure IN LISTS figures)
    foreach(extension png svg)
        set(file "${figure}.${extension}")
        if(NOT EXISTS "${WORK_DIR}/first/${file}")
            message(FATAL_ERROR "${file} was not drawn:\n${drawn}")
        endif()
        execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${WORK_DIR}/first/${file}"
            "${WORK_DIR}/second/${file}" RESULT_VARIABLE differ)
        if(differ)
            message(FATAL_ERROR "${file} differs between two draws of the same JSON")
        endif()
    endforeach()
endforeach()
message(STATUS "drew ${figures} twice, byte-identical")
