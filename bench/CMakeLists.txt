find_package(benchmark REQUIRED)
add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE srpgnc::srpgnc benchmark::benchmark srpgnc_warnings)
