#The rigid hybrid model of planar MARLO for gait design(docs / rigid - model.md).
marlo_add_library(
    marlo_plants_rigid SOURCES planar_rigid_model.cc PUBLIC_DEPS marlo_plants_model Eigen3::Eigen)
