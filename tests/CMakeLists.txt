find_package(GTest REQUIRED)
include(GoogleTest)

# Boost.Odeint (headers only): the double pendulum's reference solution in angle coordinates.
find_package(Boost REQUIRED)

# Physics tests (every *_test.cpp under core/, in the folders of src/core): link a3_core only;
# their shared helpers sit in core/.
file(GLOB_RECURSE A3_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
add_executable(a3_core_tests ${A3_CORE_TESTS})
target_include_directories(a3_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)
target_link_libraries(a3_core_tests PRIVATE a3_core Boost::headers GTest::gtest_main)
target_compile_definitions(a3_core_tests PRIVATE A3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(a3_core_tests DISCOVERY_TIMEOUT 30)
# The kernel clone A3_KERNEL names is the one the kernels start with (a3/kernel_clones.h).
add_test(NAME KernelCloneFromTheEnvironment
         COMMAND a3_core_tests --gtest_filter=KernelClone.TheEnvironmentChoosesTheFirstClone)
set_tests_properties(KernelCloneFromTheEnvironment PROPERTIES ENVIRONMENT A3_KERNEL=baseline)

# Replaces the global operator new to count allocations: a binary of its own.
file(GLOB A3_ALLOC_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/alloc/*_test.cpp)
add_executable(a3_allocation_tests ${A3_ALLOC_TESTS})
target_link_libraries(a3_allocation_tests PRIVATE a3_core GTest::gtest_main)
target_include_directories(a3_allocation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)
gtest_discover_tests(a3_allocation_tests DISCOVERY_TIMEOUT 30)

# Several threads evaluating one system at once (label "concurrency"): its own executable,
# the one `make tsan` builds and runs under ThreadSanitizer.
find_package(Threads REQUIRED)
file(GLOB A3_CONCURRENCY_TESTS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/concurrency/*_test.cpp)
add_executable(a3_concurrency_tests ${A3_CONCURRENCY_TESTS})
target_include_directories(a3_concurrency_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)
target_link_libraries(a3_concurrency_tests PRIVATE a3_core GTest::gtest_main Threads::Threads)
gtest_discover_tests(a3_concurrency_tests DISCOVERY_TIMEOUT 30
  PROPERTIES LABELS concurrency TIMEOUT 300)

# The stability suite: hard cases for every stepper (stiff cloth, huge steps, degenerate
# geometry, a long run, symmetry). Its own executable, label "stability"; the 100,000-step run
# skips itself in unoptimized and sanitized builds.
file(GLOB A3_STABILITY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stability/*_test.cpp)
add_executable(a3_stability_tests ${A3_STABILITY_TESTS})
target_link_libraries(a3_stability_tests PRIVATE a3_core GTest::gtest_main)
gtest_discover_tests(a3_stability_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS stability)

# The command line, the pictures and the window: only with the apps.
if(A3_BUILD_APPS)
# Runs the executables as a user would.
add_executable(a3_cli_tests cli/cli_test.cpp cli/scene_cli_test.cpp
                            cli/assignment_commands_test.cpp)
target_link_libraries(a3_cli_tests PRIVATE a3_app GTest::gtest_main)
target_compile_definitions(a3_cli_tests PRIVATE
  A3_HEADLESS="$<TARGET_FILE:a3-headless>"
  A3_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}"
  A3_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(a3_cli_tests a3-headless)
gtest_discover_tests(a3_cli_tests DISCOVERY_TIMEOUT 30)

# Under the sanitizers, the GL libraries' own never-freed allocations are suppressed.
set(A3_PICTURE_TEST_PROPERTIES TIMEOUT 120)
if(A3_SANITIZE)
  list(APPEND A3_PICTURE_TEST_PROPERTIES ENVIRONMENT
       "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp")
endif()

# Pictures drawn offscreen (OSMesa) in the test process: snapshots and golden images.
file(GLOB A3_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_test.cpp)
add_executable(a3_render_tests ${A3_RENDER_TESTS})
target_link_libraries(a3_render_tests PRIVATE a3_offscreen GTest::gtest_main)
target_compile_definitions(a3_render_tests PRIVATE
  A3_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/render/golden")
gtest_discover_tests(a3_render_tests DISCOVERY_TIMEOUT 30
  PROPERTIES ${A3_PICTURE_TEST_PROPERTIES})

# The picture options of a3-headless and the window under Xvfb, run as a user would.
add_executable(a3_picture_cli_tests cli/headless_frames_test.cpp cli/window_test.cpp
                                    cli/obj_export_test.cpp)
target_link_libraries(a3_picture_cli_tests PRIVATE a3_render GTest::gtest_main)
# panel_layout.h: where the panel is (no ImGui in the tests).
target_include_directories(a3_picture_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/app)
target_compile_definitions(a3_picture_cli_tests PRIVATE
  A3_HEADLESS="$<TARGET_FILE:a3-headless>"
  A3_WINDOW="$<TARGET_FILE:a3>"
  A3_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(a3_picture_cli_tests a3-headless a3)
# Each Xvfb server is a process of its own: run these one at a time, never hang.
gtest_discover_tests(a3_picture_cli_tests DISCOVERY_TIMEOUT 30
  PROPERTIES RUN_SERIAL TRUE ${A3_PICTURE_TEST_PROPERTIES})

# The hostile cases of the command line (label "hostile"): crashes, overflowing counts, full
# disks, endless inputs, signals, stale and torn output, ignored values, unclear messages. The
# window's cases need Xvfb and run one at a time.
add_executable(a3_hostile_tests cli/hostile_test.cpp)
target_link_libraries(a3_hostile_tests PRIVATE a3_core a3_render GTest::gtest_main)
target_compile_definitions(a3_hostile_tests PRIVATE
  A3_HEADLESS="$<TARGET_FILE:a3-headless>"
  A3_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(a3_hostile_tests a3-headless)
# It renders offscreen (OSMesa): the GL libraries' own leaks are suppressed as for the pictures.
gtest_discover_tests(a3_hostile_tests DISCOVERY_TIMEOUT 30
  PROPERTIES LABELS hostile ${A3_PICTURE_TEST_PROPERTIES})

add_executable(a3_hostile_window_tests cli/hostile_window_test.cpp)
target_link_libraries(a3_hostile_window_tests PRIVATE a3_core a3_render GTest::gtest_main)
target_compile_definitions(a3_hostile_window_tests PRIVATE
  A3_WINDOW="$<TARGET_FILE:a3>"
  A3_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(a3_hostile_window_tests a3)
gtest_discover_tests(a3_hostile_window_tests DISCOVERY_TIMEOUT 30
  PROPERTIES LABELS hostile RUN_SERIAL TRUE ${A3_PICTURE_TEST_PROPERTIES})
endif()

# The installed package as another project uses it: cmake --install into a temporary prefix,
# then configure, build and run tests/consumer against it.
add_test(NAME InstalledPackage.ConsumerBuildsAndStepsACloth
         COMMAND ${CMAKE_COMMAND} -DA3_BUILD_DIR=${PROJECT_BINARY_DIR}
                 -DA3_CONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DA3_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -DA3_SCENE=${PROJECT_SOURCE_DIR}/scenes/cloth.json
                 -DA3_CXX=${CMAKE_CXX_COMPILER} -DA3_SANITIZE=${A3_SANITIZE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(InstalledPackage.ConsumerBuildsAndStepsACloth PROPERTIES TIMEOUT 600)
