marlo_add_test(apps_marlo_hw_test
  SOURCES hardware_runner_test.cc operator_console_test.cc
  DEPS marlo_hw_lib marlo_robot_emulator_lib marlo_sim_core util)
# The binary tests run marlo-hw itself (ldd, exit status).
add_dependencies(apps_marlo_hw_test marlo-hw)
