# The ground as a height function (flat, slope, wave field, random blocks) and
# its YAML form. terrain.h needs only Eigen; terrain_yaml.h exposes yaml-cpp
# nodes for readers of files that embed a terrain block.
marlo_add_library(marlo_terrain
  SOURCES
    terrain.cc
    terrain_checks.cc
    terrain_yaml.cc
  PUBLIC_DEPS
    Eigen3::Eigen
    yaml-cpp)
