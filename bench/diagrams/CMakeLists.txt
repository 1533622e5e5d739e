add_executable(diagrams_bench walking_controller_bench.cc)
target_link_libraries(diagrams_bench PRIVATE marlo_diagrams marlo_systems benchmark::benchmark)
target_compile_definitions(diagrams_bench PRIVATE MARLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
marlo_warnings(diagrams_bench)
