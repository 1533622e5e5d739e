marlo_add_test(apps_marlo_sim_test
  SOURCES
    fall_monitor_test.cc
    run_summary_test.cc
    scenario_test.cc
  DEPS marlo_sim_core marlo_plants_model marlo_plants_simbody nlohmann_json::nlohmann_json)

# What needs the walking simulation diagram: the runner's own tests, and the
# acceptance scenarios of issue 5 run through the app's code path.
if(TARGET marlo_sim_lib)
  marlo_add_test(apps_marlo_sim_runner_test
    SOURCES scenario_runner_test.cc
    DEPS marlo_sim_lib nlohmann_json::nlohmann_json)
  marlo_add_test(apps_marlo_sim_acceptance_test
    SOURCES acceptance_test.cc
    DEPS marlo_sim_lib nlohmann_json::nlohmann_json
    LABELS acceptance
    TIMEOUT 900)
endif()

# The program itself: its option checks and its stop signals.
if(TARGET marlo-sim)
  marlo_add_test(apps_marlo_sim_cli_test
    SOURCES cli_test.cc
    DEPS nlohmann_json::nlohmann_json)
  target_compile_definitions(apps_marlo_sim_cli_test PRIVATE
    MARLO_SIM_PROGRAM="$<TARGET_FILE:marlo-sim>")
  target_include_directories(apps_marlo_sim_cli_test PRIVATE "${PROJECT_SOURCE_DIR}")
  add_dependencies(apps_marlo_sim_cli_test marlo-sim)
endif()
