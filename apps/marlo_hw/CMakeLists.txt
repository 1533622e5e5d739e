# marlo-hw: the walking controller against the robot through the hardware
# I/O block. marlo_hw_lib is the runner the app and its tests share.
marlo_add_library(marlo_hw_lib
  SOURCES hardware_runner.cc operator_console.cc
  PUBLIC_DEPS marlo_diagrams_control marlo_hardware
  PRIVATE_DEPS marlo_controllers nlohmann_json::nlohmann_json)
marlo_add_app(marlo-hw
  SOURCES main.cc
  DEPS marlo_hw_lib marlo_sim_control CLI11::CLI11)
