marlo_add_test(systems_analysis_test
  SOURCES
    integrator_test.cc
    simulator_test.cc
    simulator_events_test.cc
  DEPS marlo_systems)
