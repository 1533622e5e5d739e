# The seeded mutation driver over every reader of outside input: scenarios,
# gait libraries, policies, URDF files and the robot's packets. Bounded and
# deterministic (fixed seeds, a fixed number of inputs), so it runs in the
# ordinary test suite and in CI in a few seconds.
if(TARGET marlo_sim_core AND TARGET marlo_learning AND TARGET marlo_hardware)
  marlo_add_test(fuzz_test
    SOURCES input_fuzz_test.cc
    DEPS marlo_sim_core marlo_gait marlo_learning marlo_plants_model marlo_hardware
         nlohmann_json::nlohmann_json)
endif()
