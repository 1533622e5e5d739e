marlo_add_library(marlo_diagrams
  SOURCES controller_loop.cc hardware_diagram.cc operator_command_source.cc walking_controller.cc
          walking_log_vector.cc walking_simulation.cc
  PUBLIC_DEPS marlo_systems marlo_hardware marlo_terrain marlo_plants_simbody
  PRIVATE_DEPS marlo_controllers marlo_estimators marlo_gait marlo_policy marlo_plants_model
               marlo_plants_rigid)
