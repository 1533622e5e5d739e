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
    models_folder.cc
  PUBLIC_DEPS
    Eigen3::Eigen
  PRIVATE_DEPS
    marlo_urdfdom)
# ShippedModelsFolder(): the installed models beside the installed library,
# else the source tree's.
file(RELATIVE_PATH marlo_models_from_libdir "/prefix/${CMAKE_INSTALL_LIBDIR}"
     "/prefix/${CMAKE_INSTALL_DATADIR}/marlo/models")
target_compile_definitions(marlo_plants_model PRIVATE
  MARLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MARLO_INSTALLED_MODELS_FROM_LIBDIR="${marlo_models_from_libdir}")
target_link_libraries(marlo_plants_model PRIVATE ${CMAKE_DL_LIBS})
