cmake_minimum_required(VERSION 3.16)
project(a3 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(A3_WERROR "Treat warnings as errors" OFF)
option(A3_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(A3_WERROR)
  add_compile_options(-Werror)
endif()
if(A3_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenGL REQUIRED)
find_package(GLUT REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# --- a3_core: physics only (Eigen), no GL, no I/O beyond scene parsing ---
# Every src/core/*.cpp: adding a concept is adding its file.
file(GLOB A3_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/core/*.cpp)
add_library(a3_core ${A3_CORE_SOURCES})
target_include_directories(a3_core PUBLIC include)
target_link_libraries(a3_core PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
# No fused multiply-add contraction: the kernels built for several instruction sets (and
# compilers) then give bit-identical results. sqrt sets no errno and no code reads the
# floating-point exception flags, so loops with sqrt and selects vectorize.
target_compile_options(a3_core PRIVATE -ffp-contract=off -fno-math-errno -fno-trapping-math)
# The force kernels split large systems over threads (a3/parallel.h); serial without OpenMP.
find_package(OpenMP)
if(OpenMP_CXX_FOUND)
  target_link_libraries(a3_core PUBLIC OpenMP::OpenMP_CXX)
endif()

# --- output files written whole or not at all (both front ends and the PNG writer) ---
add_library(a3_io STATIC src/io/output_file.cpp)
target_include_directories(a3_io PUBLIC src/io)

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
                             src/render/plot.cpp src/render/hud_text.cpp
                             src/render/antialias.cpp)
target_include_directories(a3_render PUBLIC src/render)
target_include_directories(a3_render SYSTEM PRIVATE ${OPENGL_INCLUDE_DIR})
target_link_libraries(a3_render PUBLIC a3_core a3_io PkgConfig::STB)

# Picture options and HUD text both front ends share.
add_library(a3_view STATIC src/app/view_options.cpp src/app/hud_status.cpp
                           src/app/surface_uv.cpp src/app/trail.cpp src/app/simple_lesson.cpp
                           src/app/series.cpp src/app/obj_writer.cpp src/app/picture_state.cpp
                           src/app/frame_clock.cpp)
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

# --- benchmarks ---
add_subdirectory(bench/effects)

# --- tests ---
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# --- benchmarks: the work-precision tool and microbenchmarks ---
add_subdirectory(bench)

# --- tools ---
add_subdirectory(bench/stability)
