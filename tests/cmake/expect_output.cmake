# Runs a command and passes only when both its exit status and its output are
# the expected ones: ctest's PASS_REGULAR_EXPRESSION alone ignores the exit
# status, so a program that prints the line and then fails would pass.
#
#   cmake -DEXIT=0|nonzero -DMATCH=<regex> [-DMATCH_2=<regex>] -P expect_output.cmake -- <command> <args>...
#
# The regular expressions are matched against stdout and stderr together.
cmake_policy(VERSION 3.20)
if(NOT DEFINED EXIT OR NOT EXIT MATCHES "^(0|nonzero)$")
    message(FATAL_ERROR "EXIT: '${EXIT}' is not 0 or nonzero")
endif()
if(NOT DEFINED MATCH OR MATCH STREQUAL "")
    message(FATAL_ERROR "MATCH: no regular expression given")
endif()

set(command "")
set(after_separator FALSE)
math(EXPR last "${CMAKE_ARGC} - 1")
foreach(i RANGE ${last})
    if(after_separator)
        list(APPEND command "${CMAKE_ARGV${i}}")
    elseif(CMAKE_ARGV${i} STREQUAL "--")
        set(after_separator TRUE)
    endif()
endforeach()
if(NOT command)
    message(FATAL_ERROR "no command after --")
endif()

execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(said "${out}${err}")
message("${said}")
if(EXIT STREQUAL "0" AND NOT status STREQUAL "0")
    message(FATAL_ERROR "the command failed (exit status '${status}'); it was expected to succeed")
endif()
if(EXIT STREQUAL "nonzero" AND status STREQUAL "0")
    message(FATAL_ERROR "the command succeeded; it was expected to fail")
endif()
foreach(variable MATCH MATCH_2)
    if(DEFINED ${variable} AND NOT said MATCHES "${${variable}}")
        message(FATAL_ERROR "the output does not match ${variable} '${${variable}}'")
    endif()
endforeach()
