marlo_add_test(systems_primitives_test
  SOURCES
    adder_test.cc
    constant_vector_source_test.cc
    csv_log_file_test.cc
    gain_test.cc
    low_pass_filter_test.cc
    multiplexer_test.cc
    pass_through_test.cc
    piecewise_linear_source_test.cc
    push_disturbance_test.cc
    saturation_test.cc
    vector_log_sink_test.cc
    zero_order_hold_test.cc
  DEPS marlo_systems)
