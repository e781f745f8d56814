# stability_limits: the largest stable step of every solver on the default and the stiff cloth,
# by bisection (a tool, not a unit test: `make stability` runs it).
add_executable(stability_limits stability_limits.cpp)
target_link_libraries(stability_limits PRIVATE a3_core CLI11::CLI11)
set_target_properties(stability_limits PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
