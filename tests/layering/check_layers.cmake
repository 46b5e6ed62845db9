# Fails when a header of aobest reaches, directly or through other headers,
# a layer it must not depend on (docs/design.md, "Layers"):
#   generic core (concepts, planners, sampling, geometry, detail, the
#         headers at the top of aobest/)   includes no assembly/, io/ or backends/;
#   assembly                               includes no io/ and no backends/;
#   io                                     includes no backends/ (it sits above
#                                          the assembly model: a scene file fills
#                                          a task and gives its planning problem);
#   backends/X                             includes no other backend.
# aobest/aobest.hpp, the umbrella header, may include anything.
#
#   cmake -DINCLUDE_DIR=<directory holding aobest/> -P check_layers.cmake
get_filename_component(INCLUDE_DIR "${INCLUDE_DIR}" ABSOLUTE)
cmake_policy(VERSION 3.20)
if(NOT IS_DIRECTORY "${INCLUDE_DIR}/aobest")
    message(FATAL_ERROR "INCLUDE_DIR: '${INCLUDE_DIR}' holds no aobest/ directory")
endif()

# The layer of a header: io, planners, ..., backends/bullet; "core" for the
# headers at the top of aobest/; "parameters" for a planner's parameter
# struct (planners/*_params.hpp), plain data below every other layer.
function(layer_of header out)
    if(header MATCHES "^aobest/planners/[^/]+_params\\.hpp$")
        set(${out} "parameters" PARENT_SCOPE)
    elseif(header MATCHES "^aobest/backends/([^/]+)/")
        set(${out} "backends/${CMAKE_MATCH_1}" PARENT_SCOPE)
    elseif(header MATCHES "^aobest/([^/]+)/")
        set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
    else()
        set(${out} "core" PARENT_SCOPE)
    endif()
endfunction()

# The layers a header of `layer` must not reach; a backend is matched by
# its prefix "backends/".
function(forbidden_for layer out)
    if(layer MATCHES "^(core|parameters|concepts|sampling|planners|geometry|detail)$")
        set(${out} "assembly;io;backends/" PARENT_SCOPE)
    elseif(layer STREQUAL "assembly")
        set(${out} "io;backends/" PARENT_SCOPE)
    elseif(layer STREQUAL "io")
        set(${out} "backends/" PARENT_SCOPE)
    elseif(layer MATCHES "^backends/")
        set(${out} "backends/" PARENT_SCOPE)
    else()
        message(FATAL_ERROR "layering: no rule for the layer '${layer}'; add it to check_layers.cmake")
    endif()
endfunction()

file(GLOB_RECURSE headers RELATIVE "${INCLUDE_DIR}" "${INCLUDE_DIR}/aobest/*.hpp")
foreach(header IN LISTS headers)
    string(MAKE_C_IDENTIFIER "${header}" key)
    file(STRINGS "${INCLUDE_DIR}/${header}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"aobest/")
    set(includes_${key} "")
    foreach(line IN LISTS lines)
        string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\".*$" "\\1" included "${line}")
        if(NOT EXISTS "${INCLUDE_DIR}/${included}")
            message(FATAL_ERROR "layering: ${header} includes ${included}, which is not under ${INCLUDE_DIR}")
        endif()
        list(APPEND includes_${key} "${included}")
    endforeach()
endforeach()

set(violations 0)
foreach(header IN LISTS headers)
    if(header STREQUAL "aobest/aobest.hpp")
        continue()
    endif()
    layer_of("${header}" layer)
    forbidden_for("${layer}" forbidden)
    # Breadth-first over the headers it reaches, remembering who included
    # each, so that a violation names the chain.
    set(queue "${header}")
    set(seen "${header}")
    string(MAKE_C_IDENTIFIER "${header}" key)
    set(parent_${key} "")
    set(reported "")  # one chain per forbidden layer is enough
    while(queue)
        list(POP_FRONT queue current)
        string(MAKE_C_IDENTIFIER "${current}" current_key)
        foreach(included IN LISTS includes_${current_key})
            if(included IN_LIST seen)
                continue()
            endif()
            list(APPEND seen "${included}")
            string(MAKE_C_IDENTIFIER "${included}" included_key)
            set(parent_${included_key} "${current}")
            list(APPEND queue "${included}")
            layer_of("${included}" reached)
            foreach(prefix IN LISTS forbidden)
                string(FIND "${reached}" "${prefix}" at)
                # A backend may include its own headers.
                if(at EQUAL 0 AND NOT reached STREQUAL layer AND NOT prefix IN_LIST reported)
                    list(APPEND reported "${prefix}")
                    set(chain "${included}")
                    set(step "${current}")
                    while(NOT step STREQUAL "")
                        set(chain "${step} -> ${chain}")
                        string(MAKE_C_IDENTIFIER "${step}" step_key)
                        set(step "${parent_${step_key}}")
                    endwhile()
                    message(SEND_ERROR "layering: ${layer} must not include ${prefix}: ${chain}")
                    math(EXPR violations "${violations} + 1")
                endif()
            endforeach()
        endforeach()
    endwhile()
endforeach()

list(LENGTH headers count)
if(violations GREATER 0)
    message(FATAL_ERROR "layering: ${violations} violation(s) in ${count} headers")
endif()
message(STATUS "layering: ${count} headers, every include points down")
