# The systems framework (framework/, analysis/, primitives/) is one library:
# every other layer links it.
marlo_add_library(marlo_systems
  SOURCES
    framework/atomic_file.cc
    framework/context.cc
    framework/diagram.cc
    framework/diagram_builder.cc
    framework/graphviz.cc
    framework/leaf_system.cc
    framework/port.cc
    framework/state.cc
    framework/system.cc
    framework/value.cc
    analysis/dormand_prince45_integrator.cc
    analysis/integrator.cc
    analysis/runge_kutta4_integrator.cc
    analysis/simulator.cc
    primitives/adder.cc
    primitives/constant_vector_source.cc
    primitives/csv_log_file.cc
    primitives/gain.cc
    primitives/low_pass_filter.cc
    primitives/multiplexer.cc
    primitives/pass_through.cc
    primitives/piecewise_linear_source.cc
    primitives/push_disturbance.cc
    primitives/saturation.cc
    primitives/vector_log_sink.cc
    primitives/zero_order_hold.cc
  PUBLIC_DEPS Eigen3::Eigen Threads::Threads)

# Blocks of the walking controller, added as they are written. The
# estimators, policy and controllers link gait/ and learning/ (defined
# later): with MARLO_ONLY they are built only when named.
foreach(sub estimators policy controllers hardware)
  marlo_selected("systems/${sub}" selected)
  if(selected AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt")
    add_subdirectory(${sub})
  endif()
endforeach()
