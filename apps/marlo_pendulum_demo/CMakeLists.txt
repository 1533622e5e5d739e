marlo_add_app(marlo-pendulum-demo
  SOURCES main.cc damped_pendulum.cc
  DEPS marlo_controllers CLI11::CLI11 nlohmann_json::nlohmann_json)
