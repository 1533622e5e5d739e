# marlo-robot-emulator: a scenario's simulated MARLO behind the robot's UDP
# protocol. marlo_robot_emulator_lib is the emulator itself, shared by the app
# and the end-to-end tests of the hardware diagram.
marlo_add_library(marlo_robot_emulator_lib
  SOURCES robot_emulator.cc
  PUBLIC_DEPS marlo_diagrams marlo_hardware marlo_plants_simbody
  PRIVATE_DEPS marlo_plants_model)
marlo_add_app(marlo-robot-emulator
  SOURCES main.cc
  DEPS marlo_robot_emulator_lib marlo_sim_core CLI11::CLI11)
