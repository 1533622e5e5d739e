#The joint - space rigid - body dynamics of a robot description(no physics
#engine) : the MARLO plant's second engine (docs/plant.md).
marlo_add_library(
    marlo_plants_tree SOURCES tree_multibody.cc PUBLIC_DEPS marlo_plants_model Eigen3::Eigen)
