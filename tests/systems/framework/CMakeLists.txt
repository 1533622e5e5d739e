marlo_add_test(systems_framework_test
  SOURCES
    context_test.cc
    diagram_builder_test.cc
    graphviz_test.cc
    leaf_system_test.cc
    value_test.cc
  DEPS marlo_systems)
