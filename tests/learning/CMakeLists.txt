marlo_add_test(learning_test
  SOURCES interpolator_test.cc mlp_least_squares_test.cc mlp_regressor_test.cc parallel_for_test.cc
          policy_file_test.cc regression_metrics_test.cc svr_regressor_test.cc
  DEPS marlo_learning marlo_gait)
