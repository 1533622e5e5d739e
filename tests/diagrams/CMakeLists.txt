marlo_add_test(diagrams_test
  SOURCES hardware_diagram_test.cc operator_command_source_test.cc walking_controller_test.cc
          walking_log_vector_test.cc
          walking_simulation_test.cc
  DEPS marlo_diagrams marlo_hardware marlo_policy marlo_learning marlo_plants_simbody marlo_plants_model
       marlo_terrain)
