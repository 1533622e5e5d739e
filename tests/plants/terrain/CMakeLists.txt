marlo_add_test(terrain_test
  SOURCES
    terrain_test.cc
    terrain_yaml_test.cc
  DEPS
    marlo_terrain)
