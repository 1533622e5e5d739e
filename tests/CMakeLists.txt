include(GoogleTest)
# Tests mirror the source tree; every leaf folder with a CMakeLists.txt is one
# test binary.
file(GLOB_RECURSE marlo_test_lists CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
# The install test's consumer project is configured by that test, not here.
list(FILTER marlo_test_lists EXCLUDE REGEX "/install/consumer/")
list(SORT marlo_test_lists)
foreach(list_file ${marlo_test_lists})
  get_filename_component(dir "${list_file}" DIRECTORY)
  file(RELATIVE_PATH folder "${CMAKE_CURRENT_SOURCE_DIR}" "${dir}")
  marlo_selected("${folder}" selected)
  if(selected OR folder STREQUAL "install")
    add_subdirectory("${dir}")
  endif()
endforeach()
