# marlo-gaits as a shell runs it: option checks and library states.
if(TARGET marlo-gaits)
  marlo_add_test(apps_marlo_gaits_cli_test
    SOURCES cli_test.cc
    DEPS marlo_gait)
  target_compile_definitions(apps_marlo_gaits_cli_test PRIVATE
    MARLO_GAITS_PROGRAM="$<TARGET_FILE:marlo-gaits>")
  add_dependencies(apps_marlo_gaits_cli_test marlo-gaits)
endif()
