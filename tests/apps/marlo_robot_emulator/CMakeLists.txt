marlo_add_test(apps_marlo_robot_emulator_test
  SOURCES lockstep_equivalence_test.cc robot_emulator_test.cc
  DEPS marlo_robot_emulator_lib marlo_sim_core marlo_diagrams marlo_hardware marlo_controllers
  TIMEOUT 600)
