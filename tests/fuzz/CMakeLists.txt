# The fuzz targets (fuzz_json.cpp, fuzz_scene.cpp) need Clang's libFuzzer and
# are built and run by .ci/fuzz, not here. Here, in the normal build: every
# input kept in regressions/ through the targets' own checks (fuzz_checks.hpp),
# and the JSON reader's fixes made on the way.
aobest_add_test_executable(aobest-fuzz-regressions regressions.cpp)
target_compile_definitions(aobest-fuzz-regressions PRIVATE
    AOBEST_FUZZ_REGRESSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/regressions"
    AOBEST_SCENE_DIR="${PROJECT_SOURCE_DIR}/examples/scenes")
