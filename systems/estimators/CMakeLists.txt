marlo_add_library(marlo_estimators
  SOURCES state_estimator.cc terrain_estimator.cc
  PUBLIC_DEPS marlo_systems
  PRIVATE_DEPS marlo_plants_rigid)
