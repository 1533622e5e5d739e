marlo_add_test(systems_controllers_test
  SOURCES gait_supervisor_test.cc hzd_tracker_test.cc lateral_foot_placement_test.cc
          pd_controller_test.cc
  DEPS marlo_controllers marlo_gait marlo_plants_model)
