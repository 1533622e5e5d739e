# Supervised learning of gait policies: one Regressor interface (the paper's
# linear and bilinear interpolation, SVR through LIBSVM, a neural network
# trained by Levenberg-Marquardt through Ceres Solver), the training data, specs and policy files.
marlo_add_library(marlo_learning
  SOURCES bilinear_interpolator.cc column_scaling.cc fit_progress.cc interpolation_knots.cc
          linear_interpolator.cc mlp_least_squares.cc mlp_regressor.cc parallel_for.cc
          policy_dataset.cc policy_evaluation.cc policy_file.cc policy_spec.cc
          regression_metrics.cc regressor.cc svr_regressor.cc
  PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json marlo_gait Threads::Threads
  PRIVATE_DEPS marlo_libsvm yaml-cpp marlo_systems Ceres::ceres)
