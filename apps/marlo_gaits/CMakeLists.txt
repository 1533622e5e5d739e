marlo_add_app(marlo-gaits
  SOURCES main.cc
  DEPS marlo_app_common marlo_gait_design marlo_gait marlo_plants_rigid marlo_plants_model CLI11::CLI11
       nlohmann_json::nlohmann_json Threads::Threads)
