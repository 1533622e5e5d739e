marlo_add_library(marlo_controllers
  SOURCES gait_supervisor.cc hzd_tracker.cc lateral_foot_placement.cc pd_controller.cc
  PUBLIC_DEPS marlo_systems marlo_estimators marlo_plants_rigid
  PRIVATE_DEPS marlo_gait)
