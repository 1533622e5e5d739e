# Real-time factor of the Simbody MARLO plant (docs/plant.md has the results).
add_executable(marlo_plant_benchmark marlo_plant_benchmark.cc)
target_link_libraries(marlo_plant_benchmark PRIVATE marlo_plants_simbody marlo_plants_model
                                                    marlo_terrain benchmark::benchmark)
target_compile_definitions(marlo_plant_benchmark PRIVATE MARLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
marlo_warnings(marlo_plant_benchmark)
