# Installs the project into a temporary prefix, then builds and runs a small
# consumer project against it through find_package(marlo), runs every
# installed program and a shipped scenario (run_install_test.cmake).
get_property(marlo_installed_libraries GLOBAL PROPERTY MARLO_INSTALLED_LIBRARIES)
list(LENGTH marlo_installed_libraries marlo_installed_library_count)
add_test(NAME install.consumer_project_builds
  COMMAND ${CMAKE_COMMAND}
    -DMARLO_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DMARLO_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -DGENERATOR=${CMAKE_GENERATOR}
    -DEXPECTED_TARGETS=${marlo_installed_library_count}
    "-DCONSUMER_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
    "-DCONSUMER_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
set_tests_properties(install.consumer_project_builds PROPERTIES TIMEOUT 600 LABELS install)
if(MARLO_SANITIZER_ENVIRONMENT)
  set_tests_properties(install.consumer_project_builds PROPERTIES
    ENVIRONMENT "${MARLO_SANITIZER_ENVIRONMENT}")
endif()
