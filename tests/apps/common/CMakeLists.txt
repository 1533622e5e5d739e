marlo_add_test(apps_common_test
  SOURCES progress_bar_test.cc
  DEPS marlo_app_common)
