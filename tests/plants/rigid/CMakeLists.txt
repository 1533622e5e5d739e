marlo_add_test(rigid_test
  SOURCES
    planar_rigid_model_test.cc
    simbody_agreement_test.cc
  DEPS
    marlo_plants_rigid
    marlo_plants_simbody
    marlo_plants_model)
