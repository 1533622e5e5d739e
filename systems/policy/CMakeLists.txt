marlo_add_library(marlo_policy
  SOURCES gait_policy.cc
  PUBLIC_DEPS marlo_systems marlo_estimators marlo_learning
  PRIVATE_DEPS marlo_gait)
