cmake_minimum_required(VERSION 3.16)
project(a3 VERSION 0.3.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(A3_WERROR "Treat warnings as errors" OFF)
option(A3_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(A3_TSAN "Build with ThreadSanitizer (make tsan: the library and the concurrency tests)" OFF)
# What to build besides a3::core (which needs Eigen and nlohmann-json alone); each part finds
# only the dependencies it uses.
option(A3_BUILD_APPS "a3, a3-headless and a3::render (GLUT, OpenGL, OSMesa, CLI11, stb)" ON)
option(A3_BUILD_TESTS "the tests (GoogleTest; the command-line and picture tests need the apps)"
       ON)
option(A3_BUILD_BENCH "the benchmarks and tools (Google Benchmark, Boost, CLI11)" ON)
option(A3_BUILD_FUZZER "the scene parser's libFuzzer target scene_fuzzer (clang only)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(A3_WERROR)
  add_compile_options(-Werror)
endif()
if(A3_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC's -Wmaybe-uninitialized is not reliable with the sanitizers' instrumentation (at -O1 it
  # flags the copy of an engaged std::optional<std::vector>); the optimized builds keep it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(A3_TSAN)
  if(A3_SANITIZE)
    message(FATAL_ERROR "A3_TSAN and A3_SANITIZE cannot be combined: one sanitizer per build")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=thread)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
if(A3_BUILD_APPS OR A3_BUILD_BENCH)
  find_package(CLI11 REQUIRED)
endif()
if(A3_BUILD_APPS)
  find_package(OpenGL REQUIRED)
  find_package(GLUT REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  # Dear ImGui (Debian's libimgui-dev): its libimgui.a holds the GLUT and OpenGL2 backends.
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
endif()

# --- a3_core: physics only (Eigen), no GL, no I/O beyond scene parsing ---
# Every src/core/<kind>/*.cpp: adding a concept is adding its file to the folder of its kind.
file(GLOB_RECURSE A3_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/core/*.cpp)
add_library(a3_core ${A3_CORE_SOURCES})
add_library(a3::core ALIAS a3_core)
set_target_properties(a3_core PROPERTIES EXPORT_NAME core)
# include/ holds the installed API ("a3/…"); src/core the library's own headers ("forces/…"),
# which the tests, the benchmarks and the front ends of this tree may use too.
target_include_directories(a3_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                          $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src/core>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(a3_core PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
# No fused multiply-add contraction: the kernels built for several instruction sets (and
# compilers) then give bit-identical results. sqrt sets no errno and no code reads the
# floating-point exception flags, so loops with sqrt and selects vectorize.
set(A3_CORE_FLAGS -ffp-contract=off -fno-math-errno -fno-trapping-math)
target_compile_options(a3_core PRIVATE ${A3_CORE_FLAGS})
# The worker threads of parallel/parallel_for.h.
find_package(Threads REQUIRED)
target_link_libraries(a3_core PUBLIC Threads::Threads)

install(TARGETS a3_core EXPORT a3Targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
                                         LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/a3 DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

if(A3_BUILD_APPS)
# --- output files written whole or not at all (both front ends and the PNG writer) ---
add_library(a3_io STATIC src/io/output_file.cpp src/io/folder_lock.cpp)
target_include_directories(a3_io PUBLIC ${PROJECT_SOURCE_DIR}/src/io)
target_link_libraries(a3_io PRIVATE a3_core)  # printable names in its messages

# --- the command line both front ends share ---
add_library(a3_app STATIC src/app/options.cpp src/app/arguments.cpp src/app/csv_writer.cpp)
target_include_directories(a3_app PUBLIC src/app)
target_link_libraries(a3_app PUBLIC a3_core a3_io CLI11::CLI11)

# --- a3_render: draws a Geometry with legacy GL. A static library that links no GL library:
# it needs only GL's headers, and each executable's final link resolves its gl* calls against
# the one provider it chooses (libGL through GLUT, or OSMesa). Linking both into one binary
# would bind the calls to whichever comes first.
add_library(a3_render STATIC src/render/view.cpp src/render/renderer.cpp src/render/hud.cpp
                             src/render/image.cpp src/render/framebuffer.cpp
                             src/render/shadow.cpp src/render/checker_texture.cpp
                             src/render/plot.cpp src/render/hud_text.cpp src/render/hud_layout.cpp
                             src/render/antialias.cpp src/render/imgui_layer.cpp
                             src/render/overlay_style.cpp src/render/overlay_painter.cpp
                             src/render/silhouette_edges.cpp)
add_library(a3::render ALIAS a3_render)
target_include_directories(a3_render PUBLIC ${PROJECT_SOURCE_DIR}/src/render)
target_include_directories(a3_render SYSTEM PRIVATE ${OPENGL_INCLUDE_DIR})
target_link_libraries(a3_render PUBLIC a3_core a3_io PkgConfig::STB PkgConfig::IMGUI)

# Picture options and HUD text both front ends share.
add_library(a3_view STATIC src/app/view_options.cpp src/app/hud_status.cpp
                           src/app/surface_uv.cpp src/app/trail.cpp src/app/simple_lesson.cpp
                           src/app/series.cpp src/app/obj_writer.cpp src/app/picture_state.cpp
                           src/app/frame_clock.cpp src/app/stage_times.cpp src/app/panel.cpp
                           src/app/overlay_legend.cpp)
target_link_libraries(a3_view PUBLIC a3_app a3_render)

# The offscreen (OSMesa) context: a3-headless and the snapshot tests.
add_library(a3_offscreen STATIC src/app/offscreen_context.cpp src/app/antialiased_frame.cpp)
target_include_directories(a3_offscreen PUBLIC src/app)
target_link_libraries(a3_offscreen PUBLIC a3_render PkgConfig::OSMESA)

add_executable(a3-headless src/app/headless_main.cpp)
target_link_libraries(a3-headless PRIVATE a3_view a3_offscreen)

# The window (freeglut): libGL only.
add_executable(a3 src/app/window_main.cpp)
target_link_libraries(a3 PRIVATE a3_view GLUT::GLUT OpenGL::GL)

endif()

# --- the scene parser and printer under libFuzzer, built from the library's sources with the
# library's flags (make fuzz) ---
if(A3_BUILD_FUZZER)
  set(A3_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined)
  add_executable(scene_fuzzer tests/fuzz/scene_fuzzer.cpp ${A3_CORE_SOURCES})
  target_include_directories(scene_fuzzer PRIVATE include src/core)
  target_compile_options(scene_fuzzer PRIVATE ${A3_CORE_FLAGS} ${A3_FUZZ_FLAGS} -g)
  target_link_options(scene_fuzzer PRIVATE ${A3_FUZZ_FLAGS})
  target_link_libraries(scene_fuzzer PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
endif()

# --- the package: find_package(a3 CONFIG) gives a3::core (and a3::render when built) ---
install(EXPORT a3Targets NAMESPACE a3:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/a3)
configure_package_config_file(cmake/a3Config.cmake.in ${PROJECT_BINARY_DIR}/a3Config.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/a3)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/a3ConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/a3Config.cmake ${PROJECT_BINARY_DIR}/a3ConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/a3)

# --- tests ---
if(A3_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# --- benchmarks and tools: the work-precision tool, microbenchmarks, stability limits ---
if(A3_BUILD_BENCH)
  add_subdirectory(bench/effects)
  add_subdirectory(bench)
  add_subdirectory(bench/stability)
endif()
