# marlo-sim: scenario files in, a walking run's log, diagram and summary out.
#
# marlo_sim_control: a scenario's controller part (policy, speed profile,
# gains), what the robot's program reads: no simulation code. marlo_sim_core:
# the whole scenario, run summaries and the fall monitor. marlo_sim_lib: the
# runner the app and the acceptance tests share; it needs
# diagrams::MakeWalkingSimulation.
marlo_add_library(marlo_sim_control
  SOURCES
    scenario_yaml.cc
    controller_scenario.cc
  PUBLIC_DEPS marlo_diagrams_control yaml-cpp
  PRIVATE_DEPS marlo_plants_model)
marlo_add_library(marlo_sim_core
  SOURCES
    scenario.cc
    run_summary.cc
    fall_monitor.cc
  PUBLIC_DEPS marlo_sim_control marlo_systems marlo_terrain marlo_plants_simbody
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json)

if(TARGET marlo_diagrams AND EXISTS "${PROJECT_SOURCE_DIR}/diagrams/walking_simulation.cc")
  marlo_add_library(marlo_sim_lib
    SOURCES scenario_runner.cc
    PUBLIC_DEPS marlo_sim_core marlo_diagrams marlo_plants_simbody)
  set(marlo_sim_video_deps)
  if(TARGET marlo_render)
    set(marlo_sim_video_deps marlo_render marlo_plants_model)
  endif()
  marlo_add_app(marlo-sim
    SOURCES main.cc
    DEPS marlo_sim_lib CLI11::CLI11 ${marlo_sim_video_deps})
  if(TARGET marlo_render)
    target_compile_definitions(marlo-sim PRIVATE MARLO_SIM_WITH_VIDEO)
  endif()
endif()
