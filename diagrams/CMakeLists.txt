# marlo_diagrams_control: the walking controller diagram, the operator
# command source, the log row and the hardware diagram; what the robot's
# program links, so no simulation code (no Simbody, no NLopt).
# marlo_diagrams: the walking simulation on the MARLO plant.
marlo_add_library(marlo_diagrams_control
  SOURCES controller_loop.cc hardware_diagram.cc hardware_log_vector.cc hardware_mode_request.cc operator_command_source.cc
          speed_profile.cc
          walking_controller.cc walking_log_vector.cc
  PUBLIC_DEPS marlo_systems marlo_hardware marlo_terrain
  PRIVATE_DEPS marlo_controllers marlo_estimators marlo_gait marlo_policy marlo_plants_model
               marlo_plants_rigid)
marlo_add_library(marlo_diagrams
  SOURCES walking_simulation.cc
  PUBLIC_DEPS marlo_diagrams_control marlo_systems marlo_hardware marlo_terrain marlo_plants_simbody
  PRIVATE_DEPS marlo_controllers marlo_estimators marlo_gait marlo_policy marlo_plants_model
               marlo_plants_rigid)
