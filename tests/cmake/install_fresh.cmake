# Script mode: installs the build tree BUILD_DIR into an emptied PREFIX.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "install into ${PREFIX} failed: ${status}")
endif()
