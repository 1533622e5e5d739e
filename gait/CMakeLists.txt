# gait/: HZD gait design. marlo_gait: Bezier virtual constraints, the HZD step,
# the gait-library file format and the spec reader (what a controller needs;
# no optimizer). marlo_gait_design: the NLopt gait optimization on the rigid
# planar model, its constraints, verifier, specs and library builder.
marlo_add_library(marlo_gait
  SOURCES
    bezier.cc
    gait_record.cc
    gait_library.cc
    hzd_step.cc
    yaml_spec_reader.cc
  PUBLIC_DEPS Eigen3::Eigen marlo_plants_rigid marlo_systems
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
marlo_add_library(marlo_gait_design
  SOURCES
    gait_constraints.cc
    gait_optimizer.cc
    gait_verifier.cc
    gait_spec.cc
    gait_builder.cc
  PUBLIC_DEPS marlo_gait Eigen3::Eigen marlo_plants_rigid marlo_systems
  PRIVATE_DEPS nlohmann_json::nlohmann_json NLopt::nlopt yaml-cpp Threads::Threads)
