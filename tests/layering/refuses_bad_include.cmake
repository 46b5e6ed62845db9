# The layering check must fail on a header that includes a layer above its
# own: a copy of the headers with one such include added, of a backend by io
# (LEAK=backend), or of the assembly model by the generic planners
# (LEAK=assembly).
#
#   cmake -DINCLUDE_DIR=... -DCHECK=check_layers.cmake -DWORK_DIR=... -DLEAK=backend|assembly -P refuses_bad_include.cmake
if(LEAK STREQUAL "backend")
    set(layer "io")
    set(included "aobest/backends/bullet/bullet_engine.hpp")
    set(forbidden "backends/")
elseif(LEAK STREQUAL "assembly")
    set(layer "planners")
    set(included "aobest/assembly/spring_work.hpp")
    set(forbidden "assembly")
else()
    message(FATAL_ERROR "LEAK: '${LEAK}' is neither backend nor assembly")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
file(COPY "${INCLUDE_DIR}/aobest" DESTINATION "${WORK_DIR}")
file(WRITE "${WORK_DIR}/aobest/${layer}/leaky.hpp"
     "#pragma once\n#include \"${included}\"\n")
execute_process(COMMAND "${CMAKE_COMMAND}" "-DINCLUDE_DIR=${WORK_DIR}" -P "${CHECK}"
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX REPLACE "[ \t\r\n]+" " " said "${out}${err}")
if(result EQUAL 0)
    message(FATAL_ERROR "the layering check passed a header of ${layer} that includes ${included}:\n${out}${err}")
endif()
if(NOT said MATCHES "${layer} must not include ${forbidden}: aobest/${layer}/leaky.hpp -> ${included}")
    message(FATAL_ERROR "the layering check failed without naming the include:\n${out}${err}")
endif()
if(NOT said MATCHES "1 violation\\(s\\)")
    message(FATAL_ERROR "the layering check found other violations than the one added:\n${out}${err}")
endif()
message(STATUS "the layering check refused aobest/${layer}/leaky.hpp including ${included}")
