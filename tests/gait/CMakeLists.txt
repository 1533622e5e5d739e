marlo_add_test(gait_test
  SOURCES
    bezier_test.cc
    gait_constraints_test.cc
    gait_library_test.cc
    gait_spec_test.cc
    gait_optimizer_test.cc
    gait_builder_test.cc
  DEPS marlo_gait_design marlo_gait marlo_plants_rigid marlo_plants_model nlohmann_json::nlohmann_json)
