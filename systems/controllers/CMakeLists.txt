marlo_add_library(marlo_controllers
  SOURCES pd_controller.cc
  PUBLIC_DEPS marlo_systems)
