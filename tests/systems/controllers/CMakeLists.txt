marlo_add_test(systems_controllers_test
  SOURCES pd_controller_test.cc
  DEPS marlo_controllers)
