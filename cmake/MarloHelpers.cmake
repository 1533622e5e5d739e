# marlo_selected(<folder> <out>): whether <folder> (e.g. "plants/model") is
# part of the build given MARLO_ONLY (empty = everything).
function(marlo_selected folder out)
  if(NOT MARLO_ONLY)
    set(${out} TRUE PARENT_SCOPE)
    return()
  endif()
  foreach(only ${MARLO_ONLY})
    string(FIND "${folder}/" "${only}/" a)
    string(FIND "${only}/" "${folder}/" b)
    if(a EQUAL 0 OR b EQUAL 0)
      set(${out} TRUE PARENT_SCOPE)
      return()
    endif()
  endforeach()
  set(${out} FALSE PARENT_SCOPE)
endfunction()

# Warnings for the project's own code only.
function(marlo_warnings target)
  # -Wrestrict: GCC 12 reports false positives inside libstdc++'s string
  # concatenation at -O3 (GCC bug 105329).
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Wno-psabi
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
endfunction()

# marlo_add_library(name SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One library per folder; headers are included as "folder/sub/file.h" from the
# source root, so the include root is the project root.
function(marlo_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  # marlo_systems is marlo::systems to a consumer of the installed package.
  string(REGEX REPLACE "^marlo_" "" export_name "${name}")
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${export_name})
  add_library(marlo::${export_name} ALIAS ${name})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/marlo>)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  marlo_warnings(${name})
  set_property(GLOBAL APPEND PROPERTY MARLO_INSTALLED_LIBRARIES ${name})
endfunction()

# marlo_add_test(name SOURCES ... DEPS ...): one GoogleTest binary per source folder.
function(marlo_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    MARLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MARLO_BINARY_DIR="${PROJECT_BINARY_DIR}")
  marlo_warnings(${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set(properties TIMEOUT ${ARG_TIMEOUT})
  if(ARG_LABELS)
    list(APPEND properties LABELS "${ARG_LABELS}")
  endif()
  if(MARLO_SANITIZER_ENVIRONMENT)
    list(APPEND properties ENVIRONMENT "${MARLO_SANITIZER_ENVIRONMENT}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

# Under the sanitize preset, each test's sanitizer options: the leak
# suppressions of the libraries the project calls (tests/sanitizers/lsan.supp).
set(MARLO_SANITIZER_ENVIRONMENT "")
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  set(MARLO_SANITIZER_ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp:print_suppressions=0")
endif()

function(marlo_add_app name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  marlo_warnings(${name})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
