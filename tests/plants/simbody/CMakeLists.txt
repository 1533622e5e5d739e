set(plants_simbody_test_sources
  multibody_builder_test.cc
  marlo_multibody_test.cc
  joint_space_engine_test.cc)
if(TARGET marlo_systems)
  list(APPEND plants_simbody_test_sources marlo_plant_test.cc)
endif()
marlo_add_test(plants_simbody_test
  SOURCES ${plants_simbody_test_sources}
  DEPS
    marlo_plants_simbody
    marlo_plants_model
    marlo_terrain)
