# install() rules and an exported CMake package: find_package(marlo) then link
# marlo::systems, marlo::plants_model, ...
include(CMakePackageConfigHelpers)

get_property(marlo_libraries GLOBAL PROPERTY MARLO_INSTALLED_LIBRARIES)
if(marlo_libraries)
  install(TARGETS ${marlo_libraries} EXPORT marloTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT marloTargets NAMESPACE marlo:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/marlo)
endif()

# Public headers keep the source layout: #include "systems/framework/leaf_system.h".
foreach(dir systems plants gait learning render diagrams)
  if(EXISTS "${PROJECT_SOURCE_DIR}/${dir}")
    install(DIRECTORY ${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/marlo
      FILES_MATCHING PATTERN "*.h" PATTERN "internal" EXCLUDE)
  endif()
endforeach()
if(EXISTS "${PROJECT_SOURCE_DIR}/models")
  install(DIRECTORY models DESTINATION ${CMAKE_INSTALL_DATADIR}/marlo)
endif()

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/marloConfig.cmake.in
  ${PROJECT_BINARY_DIR}/marloConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/marlo)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/marloConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/marloConfig.cmake ${PROJECT_BINARY_DIR}/marloConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/marlo)
