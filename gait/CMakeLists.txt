# gait/: HZD gait design. Bezier virtual constraints, the gait-library file
# format, and the NLopt gait optimization on the rigid planar model.
marlo_add_library(marlo_gait
  SOURCES
    bezier.cc
    gait_record.cc
    gait_library.cc
    hzd_step.cc
    gait_constraints.cc
    gait_optimizer.cc
    gait_verifier.cc
    gait_spec.cc
    yaml_spec_reader.cc
    gait_builder.cc
  PUBLIC_DEPS Eigen3::Eigen marlo_plants_rigid marlo_systems
  PRIVATE_DEPS nlohmann_json::nlohmann_json NLopt::nlopt yaml-cpp Threads::Threads)
