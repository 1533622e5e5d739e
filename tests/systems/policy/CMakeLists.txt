marlo_add_test(systems_policy_test
  SOURCES gait_policy_test.cc
  DEPS marlo_policy marlo_gait)
