marlo_add_test(systems_estimators_test
  SOURCES state_estimator_test.cc terrain_estimator_test.cc
  DEPS marlo_estimators)
