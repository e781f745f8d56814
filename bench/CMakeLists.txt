# Benchmarks: the work-precision tool and the Google Benchmark microbenchmarks.
# Quote figures from a Release build (the default build type).
find_package(benchmark REQUIRED)
find_package(Boost REQUIRED)  # Boost.Odeint: the reference solutions and the peer steppers

add_executable(a3-work-precision work_precision.cpp)
target_link_libraries(a3-work-precision PRIVATE a3_core Boost::headers CLI11::CLI11)

# The drift of the rigid constraints over 100 s, every solver, with and without drift control
# (Markdown tables; the README's constraint table).
add_executable(a3-constraint-drift constraint_drift.cpp)
target_link_libraries(a3-constraint-drift PRIVATE a3_core CLI11::CLI11)

# The cloth models side by side: springs, springs + strain limit, triangles (docs/cloth-models.md).
add_executable(a3-cloth-models cloth_models.cpp)
target_link_libraries(a3-cloth-models PRIVATE a3_core CLI11::CLI11)

# Solver x at scale: the default cloth to 256 x 256, the heap and the drape
# (docs/work-precision/xpbd-at-scale.md).
add_executable(a3-xpbd-at-scale xpbd_at_scale.cpp)
target_link_libraries(a3-xpbd-at-scale PRIVATE a3_core CLI11::CLI11)

# The hanging cloth's shape as the grid is refined, triangles against springs
# (docs/cloth-models.md).
add_executable(a3-cloth-convergence cloth_convergence.cpp)
target_link_libraries(a3-cloth-convergence PRIVATE a3_core CLI11::CLI11)

# One executable per micro_*.cpp: a3-micro-<name>.
file(GLOB A3_MICRO_BENCHMARKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro_*.cpp)
foreach(source ${A3_MICRO_BENCHMARKS})
  get_filename_component(stem ${source} NAME_WE)
  string(REPLACE "micro_" "a3-micro-" target ${stem})
  string(REPLACE "_" "-" target ${target})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE a3_core benchmark::benchmark Boost::headers)
endforeach()

# The performance targets in one run, as ratios (docs/work-precision/targets.md).
add_executable(a3-targets targets.cpp)
target_link_libraries(a3-targets PRIVATE a3_core Boost::headers CLI11::CLI11)

# The step of a3-targets' 15 x 15 RK4 rate alone, a given number of times, for a profiler.
add_executable(a3-small-step small_step.cpp)
target_link_libraries(a3-small-step PRIVATE a3_core)

# The tool runs end to end on a tiny sweep and checks the observed orders against theory (a few
# seconds, sanitizer builds included). `make bench-quick` and `make bench` run the real sweeps.
if(A3_BUILD_TESTS)
  add_test(NAME work_precision_smoke
           COMMAND a3-work-precision --smoke --check
                   --csv ${CMAKE_CURRENT_BINARY_DIR}/work-precision-smoke.csv)
endif()

# Bullet's soft-body cloth beside a3's (docs/work-precision/bullet.md). Bullet is a dependency
# of this one tool (`make deps` installs Debian's libbullet-dev); without it the tool is skipped
# and everything else builds.
find_package(Bullet MODULE QUIET)
if(BULLET_FOUND)
  add_executable(a3-bullet-peer bullet_peer.cpp)
  target_include_directories(a3-bullet-peer SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
  target_link_libraries(a3-bullet-peer PRIVATE a3_core CLI11::CLI11 ${BULLET_LIBRARIES})
else()
  message(STATUS "Bullet not found: a3-bullet-peer (the Bullet comparison) is not built")
endif()
