add_executable(learning_bench policy_evaluation_bench.cc)
target_link_libraries(learning_bench PRIVATE marlo_learning benchmark::benchmark)
target_compile_definitions(learning_bench PRIVATE MARLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
marlo_warnings(learning_bench)
