# Installs the project into a temporary prefix, then configures, builds and
# runs a small consumer project against it through find_package(marlo).
add_test(NAME install.consumer_project_builds
  COMMAND ${CMAKE_COMMAND}
    -DMARLO_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
set_tests_properties(install.consumer_project_builds PROPERTIES TIMEOUT 600 LABELS install)
