marlo_add_test(diagrams_test
  SOURCES hardware_diagram_test.cc
  DEPS marlo_diagrams marlo_hardware marlo_plants_simbody marlo_plants_model marlo_terrain)
