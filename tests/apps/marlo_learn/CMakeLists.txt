if(TARGET marlo_learn_lib)
  marlo_add_test(apps_marlo_learn_test
    SOURCES policy_test_report_test.cc
    DEPS marlo_learn_lib nlohmann_json::nlohmann_json)
  # The whole evaluation pipeline on shortened runs (minutes of simulation).
  marlo_add_test(apps_marlo_learn_report_test
    SOURCES results_report_test.cc
    DEPS marlo_learn_lib
    LABELS acceptance
    TIMEOUT 900)
endif()
