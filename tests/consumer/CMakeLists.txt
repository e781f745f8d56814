# A project that uses an installed a3 as any other would: find_package and a3::core.
cmake_minimum_required(VERSION 3.16)
project(a3_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(a3 0.3 CONFIG REQUIRED)
add_executable(step_cloth step_cloth.cpp)
target_link_libraries(step_cloth PRIVATE a3::core)
