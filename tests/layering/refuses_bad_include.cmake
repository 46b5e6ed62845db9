# The layering check must fail on a core header that includes a backend:
# a copy of the headers with one such include added.
#
#   cmake -DINCLUDE_DIR=... -DCHECK=check_layers.cmake -DWORK_DIR=... -P refuses_bad_include.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(COPY "${INCLUDE_DIR}/aobest" DESTINATION "${WORK_DIR}")
file(WRITE "${WORK_DIR}/aobest/cost/leaky_cost.hpp"
     "#pragma once\n#include \"aobest/cost/spring_work.hpp\"\n#include \"aobest/backends/bullet/bullet_engine.hpp\"\n")
execute_process(COMMAND "${CMAKE_COMMAND}" "-DINCLUDE_DIR=${WORK_DIR}" -P "${CHECK}"
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX REPLACE "[ \t\r\n]+" " " said "${out}${err}")
if(result EQUAL 0)
    message(FATAL_ERROR "the layering check passed a core header that includes a backend:\n${out}${err}")
endif()
if(NOT said MATCHES "cost must not include backends/: aobest/cost/leaky_cost.hpp -> aobest/backends/bullet/bullet_engine.hpp")
    message(FATAL_ERROR "the layering check failed without naming the include:\n${out}${err}")
endif()
if(NOT said MATCHES "1 violation\\(s\\)")
    message(FATAL_ERROR "the layering check found other violations than the one added:\n${out}${err}")
endif()
message(STATUS "the layering check refused aobest/cost/leaky_cost.hpp")
