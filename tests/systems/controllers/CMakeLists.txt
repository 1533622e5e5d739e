marlo_add_test(systems_controllers_test
  SOURCES gait_supervisor_test.cc hzd_tracker_test.cc pd_controller_test.cc
  DEPS marlo_controllers marlo_gait marlo_plants_model)
