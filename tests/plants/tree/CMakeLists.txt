marlo_add_test(plants_tree_test
  SOURCES tree_multibody_test.cc
  DEPS marlo_plants_tree marlo_plants_model)
