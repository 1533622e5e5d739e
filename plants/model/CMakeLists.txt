# The robot description (no physics engine): URDF loading with the project's
# extension elements, generic forward kinematics and MARLO's closed forms.
marlo_add_library(marlo_plants_model
  SOURCES
    robot_description.cc
    urdf_loader.cc
    forward_kinematics.cc
    marlo_kinematics.cc
    parallelogram_loop.cc
    multibody_options.cc
    body_grouping.cc
  PUBLIC_DEPS
    Eigen3::Eigen
  PRIVATE_DEPS
    marlo_urdfdom)
