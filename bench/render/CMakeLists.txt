# Frames per second of the off-screen renderer (wall time: llvmpipe renders
# on several threads). Run with --benchmark_repetitions=5 for medians.
add_executable(render_benchmark render_benchmark.cc)
target_link_libraries(render_benchmark PRIVATE marlo_render marlo_plants_model marlo_terrain
                                               benchmark::benchmark)
target_compile_definitions(render_benchmark PRIVATE MARLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
marlo_warnings(render_benchmark)
