find_package(benchmark REQUIRED)
add_executable(effect_costs effect_costs.cpp)
target_link_libraries(effect_costs PRIVATE a3_core benchmark::benchmark)
