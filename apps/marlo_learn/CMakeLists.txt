# marlo-learn: policy training, testing and the evaluation report.
# Needs marlo-sim's runner (apps/marlo_sim, defined after this folder).
if(TARGET marlo_diagrams)
  add_library(marlo_learn_lib STATIC policy_test_report.cc results_report.cc)
  target_link_libraries(marlo_learn_lib PUBLIC marlo_learning marlo_gait marlo_sim_lib
                        marlo_app_common marlo_systems nlohmann_json::nlohmann_json)
  marlo_warnings(marlo_learn_lib)
  marlo_add_app(marlo-learn
    SOURCES main.cc
    DEPS marlo_learn_lib CLI11::CLI11)
endif()
