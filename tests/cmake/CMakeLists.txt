# Consumer projects, configured, built and run by ctest: one finds an
# installed aobest (installed first into a fresh prefix in the build tree),
# one pulls the source tree in with add_subdirectory.
set(prefix "${CMAKE_CURRENT_BINARY_DIR}/install-prefix")

add_test(NAME consumer.install
    COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DPREFIX=${prefix}"
        -P "${CMAKE_CURRENT_SOURCE_DIR}/install_fresh.cmake")
set_tests_properties(consumer.install PROPERTIES FIXTURES_SETUP aobest_installed)

# A consumer project that finds the installed package; it passes when its
# program exits 0 and prints `expected` (a regular expression).
function(aobest_find_package_consumer name expected)
    aobest_add_expect_test(consumer.${name} EXIT 0 MATCH "${expected}"
        COMMAND "${CMAKE_CTEST_COMMAND}"
            --build-and-test "${CMAKE_CURRENT_SOURCE_DIR}/${name}" "${CMAKE_CURRENT_BINARY_DIR}/${name}"
            --build-generator "${CMAKE_GENERATOR}"
            --build-options "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_BUILD_TYPE=Release"
            --test-command consumer)
    set_tests_properties(consumer.${name} PROPERTIES FIXTURES_REQUIRED aobest_installed)
endfunction()

aobest_find_package_consumer(find_package "consumer: 200 iterations, [0-9]+ nodes")

aobest_add_expect_test(consumer.find_package_missing_component EXIT nonzero
    MATCH "component 'warp_drive' is not installed"
    COMMAND "${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_SOURCE_DIR}/missing_component"
        -B "${CMAKE_CURRENT_BINARY_DIR}/missing_component" "-DCMAKE_PREFIX_PATH=${prefix}")
set_tests_properties(consumer.find_package_missing_component PROPERTIES FIXTURES_REQUIRED aobest_installed)

# A consumer written for another minor version is refused, not built
# against an API that moved (SameMinorVersion, cmake/aobest-install.cmake).
aobest_add_expect_test(consumer.find_package_refuses_another_minor EXIT nonzero
    MATCH "version: 0\\.2\\.0"
    COMMAND "${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_SOURCE_DIR}/older_minor"
        -B "${CMAKE_CURRENT_BINARY_DIR}/older_minor" "-DCMAKE_PREFIX_PATH=${prefix}")
set_tests_properties(consumer.find_package_refuses_another_minor PROPERTIES FIXTURES_REQUIRED aobest_installed)

aobest_add_expect_test(consumer.add_subdirectory EXIT 0 MATCH "consumer: 200 iterations, [0-9]+ nodes"
    COMMAND "${CMAKE_CTEST_COMMAND}"
        --build-and-test "${CMAKE_CURRENT_SOURCE_DIR}/add_subdirectory" "${CMAKE_CURRENT_BINARY_DIR}/add_subdirectory"
        --build-generator "${CMAKE_GENERATOR}"
        --build-options "-DAOBEST_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DCMAKE_BUILD_TYPE=Release"
        --test-command consumer)

if(TARGET aobest::bullet)
    aobest_find_package_consumer(find_package_bullet "consumer: peg rests at z = -0\\.00(49|50|51) m")
endif()
if(TARGET aobest::simbody)
    aobest_find_package_consumer(find_package_simbody
        "consumer: fell 1.226250 m in 0.5 s, index compare ok, peg rests at z = -0.005")
endif()
