# Fails when an example a user copies (examples/*.cpp, not the harness in
# examples/benchmark_harness/) includes anything but the library's public headers
# (<aobest/...>) and standard ones: no quoted include, no harness header.
#
#   cmake -DEXAMPLES_DIR=<examples/> -P examples_use_public_headers.cmake
file(GLOB examples "${EXAMPLES_DIR}/*.cpp")
if(NOT examples)
    message(FATAL_ERROR "EXAMPLES_DIR: '${EXAMPLES_DIR}' holds no example")
endif()
set(failures "")
foreach(example IN LISTS examples)
    file(STRINGS "${example}" includes REGEX "^[ \t]*#[ \t]*include")
    foreach(line IN LISTS includes)
        if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*<")
            string(APPEND failures "\n  ${example}: ${line}")
        endif()
    endforeach()
endforeach()
if(failures)
    message(FATAL_ERROR "examples must use the library's public headers only:${failures}")
endif()
list(LENGTH examples count)
message(STATUS "${count} examples, public headers only")
