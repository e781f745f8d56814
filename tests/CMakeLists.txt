find_package(GTest REQUIRED)
include(GoogleTest)

# Physics tests (every *_test.cpp in core/): link a3_core only.
file(GLOB A3_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
add_executable(a3_core_tests ${A3_CORE_TESTS})
target_link_libraries(a3_core_tests PRIVATE a3_core GTest::gtest_main)
target_compile_definitions(a3_core_tests PRIVATE A3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(a3_core_tests DISCOVERY_TIMEOUT 30)

# Replaces the global operator new to count allocations: a binary of its own.
file(GLOB A3_ALLOC_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/alloc/*_test.cpp)
add_executable(a3_allocation_tests ${A3_ALLOC_TESTS})
target_link_libraries(a3_allocation_tests PRIVATE a3_core GTest::gtest_main)
gtest_discover_tests(a3_allocation_tests DISCOVERY_TIMEOUT 30)

# Runs the executables as a user would.
file(GLOB A3_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
add_executable(a3_cli_tests ${A3_CLI_TESTS})
target_link_libraries(a3_cli_tests PRIVATE GTest::gtest_main)
target_compile_definitions(a3_cli_tests PRIVATE
  A3_HEADLESS="$<TARGET_FILE:a3-headless>"
  A3_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}"
  A3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(a3_cli_tests a3-headless)
gtest_discover_tests(a3_cli_tests DISCOVERY_TIMEOUT 30)

# The stability suite: hard cases for every stepper (stiff cloth, huge steps, degenerate
# geometry, a long run, symmetry). Its own executable, label "stability"; the 100,000-step run
# skips itself in unoptimized and sanitized builds.
file(GLOB A3_STABILITY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stability/*_test.cpp)
add_executable(a3_stability_tests ${A3_STABILITY_TESTS})
target_link_libraries(a3_stability_tests PRIVATE a3_core GTest::gtest_main)
gtest_discover_tests(a3_stability_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS stability)
