# Supervised learning of gait policies: one Regressor interface; the paper's
# linear and bilinear interpolation (SVR and the neural network join it).
marlo_add_library(marlo_learning
  SOURCES bilinear_interpolator.cc interpolation_knots.cc linear_interpolator.cc regressor.cc
  PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
