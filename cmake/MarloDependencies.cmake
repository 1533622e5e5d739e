# Every dependency is a Debian 12 package; scripts/install-deps.sh installs them all.
# A failed look-up names the package to install.
macro(marlo_require package debian_package)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR "${package} not found: install the Debian package '${debian_package}' "
                        "(or run scripts/install-deps.sh as root)")
  endif()
endmacro()

marlo_require(Eigen3 libeigen3-dev 3.3 NO_MODULE)
marlo_require(Simbody libsimbody-dev)
marlo_require(NLopt libnlopt-cxx-dev)
marlo_require(urdfdom liburdfdom-dev)
marlo_require(tinyxml2 libtinyxml2-dev)
marlo_require(yaml-cpp libyaml-cpp-dev)
marlo_require(nlohmann_json nlohmann-json3-dev)
marlo_require(CLI11 libcli11-dev)
marlo_require(Ceres libceres-dev)
marlo_require(Threads libc6-dev)

find_package(PkgConfig QUIET)
if(NOT PkgConfig_FOUND)
  message(FATAL_ERROR "pkg-config not found: install the Debian package 'pkg-config'")
endif()
pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
if(NOT OSMESA_FOUND)
  message(FATAL_ERROR "OSMesa not found: install the Debian package 'libosmesa6-dev'")
endif()

find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h)
find_library(LIBSVM_LIBRARY NAMES svm)
if(NOT LIBSVM_INCLUDE_DIR OR NOT LIBSVM_LIBRARY)
  message(FATAL_ERROR "libsvm not found: install the Debian package 'libsvm-dev'")
endif()
if(NOT TARGET marlo_libsvm)
  add_library(marlo_libsvm INTERFACE)
  target_include_directories(marlo_libsvm SYSTEM INTERFACE "${LIBSVM_INCLUDE_DIR}")
  target_link_libraries(marlo_libsvm INTERFACE "${LIBSVM_LIBRARY}")
endif()

# Simbody's CMake config gives plain library names; wrap them in one target whose
# headers are system headers (no warnings from them under -Werror).
if(NOT TARGET marlo_simbody)
  add_library(marlo_simbody INTERFACE)
  target_include_directories(marlo_simbody SYSTEM INTERFACE ${Simbody_INCLUDE_DIR})
  target_link_libraries(marlo_simbody INTERFACE ${Simbody_LIBRARIES})
  # The Debian Simbody is built without NDEBUG and the layout of some of its
  # structures depends on it: code that includes its headers must not define
  # NDEBUG, or realizeTopology() crashes (see docs/architecture.md).
  target_compile_options(marlo_simbody INTERFACE -UNDEBUG)
endif()

if(NOT TARGET marlo_urdfdom)
  add_library(marlo_urdfdom INTERFACE)
  target_include_directories(marlo_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(marlo_urdfdom INTERFACE ${urdfdom_LIBRARIES} tinyxml2::tinyxml2)
endif()

if(MARLO_BUILD_TESTS)
  marlo_require(GTest libgtest-dev)
endif()
if(MARLO_BUILD_BENCHMARKS)
  marlo_require(benchmark libbenchmark-dev)
endif()
