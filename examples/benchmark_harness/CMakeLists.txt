# The benchmark harness: the README's demo, aobest-plan, aobest-bench,
# aobest-physics-bench, and the paper's campaigns (aobest-campaign,
# aobest-rollout). Its headers are its own, not the library's; its tests are
# tests/benchmark_harness, tests/campaign, tests/bad_input and the harness.* tests.

# Its command lines are CLI11's, the JSON it writes nlohmann's (both
# header-only Debian packages that cmake/install-deps.sh installs).
find_package(CLI11 2.1 CONFIG REQUIRED)
find_package(nlohmann_json 3.10 CONFIG REQUIRED)

# Plan pages (aobest-view, --html) inline Debian's three.js r111 (libjs-three):
# its three.min.js and the OrbitControls of its examples, read when a page is
# written. Without it the tools refuse --html, naming the package.
find_path(AOBEST_THREE_JS_DIR NAMES three.min.js examples/js/controls/OrbitControls.js
    PATHS /usr/share/javascript/three NO_DEFAULT_PATH
    DOC "three.js r111 (Debian: libjs-three) for the plan pages")
if(AOBEST_THREE_JS_DIR AND EXISTS "${AOBEST_THREE_JS_DIR}/examples/js/controls/OrbitControls.js")
    set(three_js_dir "${AOBEST_THREE_JS_DIR}")
else()
    set(three_js_dir "")
    message(STATUS "aobest: no plan pages, aobest-view and --html refuse (needs libjs-three)")
endif()

# What a harness source needs: its headers, the shipped scenes and the page's
# parts, CLI11 and nlohmann.
add_library(aobest-harness INTERFACE)
target_link_libraries(aobest-harness INTERFACE CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(aobest-harness INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(aobest-harness INTERFACE AOBEST_SCENE_DIR="${PROJECT_SOURCE_DIR}/examples/scenes"
    AOBEST_VIEW_TEMPLATE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/view" AOBEST_THREE_JS_DIR="${three_js_dir}")

# The backends the tools know (scenes.hpp's registry), one source each that
# registers it, compiled once and linked into every tool. Another engine is
# one more source linked in (tests/backends/downstream/).
add_library(aobest-harness-backends OBJECT backends/analytic.cpp backends/bullet.cpp backends/simbody.cpp)
aobest_use_library(aobest-harness-backends)
target_link_libraries(aobest-harness-backends PUBLIC aobest-harness)

# A harness tool: an executable of examples/ over the harness and its backends.
function(aobest_add_harness_tool name)
    aobest_add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE aobest-harness aobest-harness-backends)
endfunction()

aobest_add_harness_tool(aobest-demo demo.cpp)
aobest_add_harness_tool(aobest-plan plan_scene.cpp)
# aobest-bench's main, apart, so that a test links it with an engine of its
# own registered (tests/backends/downstream/).
add_library(aobest-bench-main OBJECT aobest_bench.cpp)
aobest_use_library(aobest-bench-main)
target_link_libraries(aobest-bench-main PUBLIC aobest-harness)
aobest_add_harness_tool(aobest-bench $<TARGET_OBJECTS:aobest-bench-main>)
aobest_add_harness_tool(aobest-physics-bench physics_bench.cpp)
aobest_add_harness_tool(aobest-view aobest_view.cpp)

# Stored campaign plans rolled out again (aobest-rollout): reads the kept
# .json.gz files through zlib.
find_package(ZLIB)
if(ZLIB_FOUND)
    aobest_add_harness_tool(aobest-rollout aobest_rollout.cpp)
    target_link_libraries(aobest-rollout PRIVATE ZLIB::ZLIB)
else()
    message(STATUS "aobest: no aobest-rollout (needs zlib1g-dev)")
endif()

# The paper's experiments (aobest-campaign): p-values from Boost.Math, and,
# when Open MPI is found, queries spread over the ranks of mpirun.
option(AOBEST_WITH_MPI "Build aobest-campaign with MPI when it is found" ON)
find_package(Boost 1.74 CONFIG)
if(Boost_FOUND)
    aobest_add_harness_tool(aobest-campaign aobest_campaign.cpp)
    target_link_libraries(aobest-campaign PRIVATE Boost::headers)
    if(AOBEST_WITH_MPI)
        find_package(MPI COMPONENTS CXX)
    endif()
    if(MPI_CXX_FOUND)
        target_link_libraries(aobest-campaign PRIVATE MPI::MPI_CXX)
        target_compile_definitions(aobest-campaign PRIVATE AOBEST_CAMPAIGN_WITH_MPI)
    else()
        message(STATUS "aobest: aobest-campaign without MPI (needs libopenmpi-dev)")
    endif()
else()
    message(STATUS "aobest: no aobest-campaign (needs libboost-dev for Boost.Math)")
endif()
