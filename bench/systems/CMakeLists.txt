add_executable(systems_bench framework_bench.cc)
target_link_libraries(systems_bench PRIVATE marlo_systems benchmark::benchmark benchmark::benchmark_main)
marlo_warnings(systems_bench)
