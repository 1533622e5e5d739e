marlo_add_test(learning_test
  SOURCES interpolator_test.cc
  DEPS marlo_learning)
