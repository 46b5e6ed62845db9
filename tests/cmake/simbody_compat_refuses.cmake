# The compatibility header generator refuses a common.h without Simbody 3.7's
# index-type macro, with a message that names the file.
include("${SOURCE_DIR}/cmake/aobest-simbody.cmake")
file(WRITE "${WORK_DIR}/include/SimTKcommon/internal/common.h" "// not Simbody 3.7\n")
aobest_simbody_compat_header("${WORK_DIR}/include" "${WORK_DIR}/out")
