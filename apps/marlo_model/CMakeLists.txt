# marlo-model: robot descriptions brought by the user (inspect).
# marlo_model_inspection is the report the app and its tests share.
add_library(marlo_model_inspection STATIC model_inspection.cc)
target_include_directories(marlo_model_inspection PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(marlo_model_inspection PUBLIC marlo_plants_model
                      PRIVATE marlo_plants_simbody marlo_plants_tree)
marlo_warnings(marlo_model_inspection)
marlo_add_app(marlo-model
  SOURCES main.cc
  DEPS marlo_model_inspection CLI11::CLI11)
