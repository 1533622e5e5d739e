marlo_add_test(model_test
  SOURCES
    urdf_loader_test.cc
    forward_kinematics_test.cc
    marlo_kinematics_test.cc
    marlo_urdf_test.cc
  DEPS
    marlo_plants_model)
