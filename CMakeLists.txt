cmake_minimum_required(VERSION 3.25)
project(marlo VERSION 0.1.0 DESCRIPTION "Learned HZD walking controllers for the MARLO biped" LANGUAGES CXX)

option(MARLO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MARLO_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Shared libraries keep each library's private dependencies (Simbody, urdfdom,
# libsvm) out of the exported link interface.
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(GNUInstallDirs)
# Installed programs and libraries find the project's libraries beside them
# (CMAKE_INSTALL_LIBDIR is only defined from GNUInstallDirs on).
file(RELATIVE_PATH marlo_libdir_from_bindir "/prefix/${CMAKE_INSTALL_BINDIR}"
     "/prefix/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/${marlo_libdir_from_bindir}")
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(MarloDependencies)
include(MarloHelpers)

# MARLO_ONLY (optional, a list such as "systems;plants/model") restricts the
# configure step to those source folders and their tests: handy for working
# on one layer while another is half-written.
set(MARLO_ONLY "" CACHE STRING "Build only these source folders (and their tests)")

# Layers, bottom up: each folder depends only on the ones listed before it.
foreach(dir systems plants gait learning render diagrams apps)
  marlo_selected("${dir}" selected)
  if(selected AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

if(MARLO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MARLO_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(MarloInstall)
