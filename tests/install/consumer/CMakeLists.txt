cmake_minimum_required(VERSION 3.25)
project(marlo_consumer LANGUAGES CXX)
find_package(marlo REQUIRED)
# Every target the package exports, so that running the program loads every
# installed library (and each finds its own dependencies through its RUNPATH).
get_property(imported DIRECTORY PROPERTY IMPORTED_TARGETS)
list(FILTER imported INCLUDE REGEX "^marlo::")
list(LENGTH imported count)
message(STATUS "marlo exports ${count} targets: ${imported}")
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE ${imported})
# Keep every library a dependency even where this program calls nothing of it.
target_link_options(consumer PRIVATE -Wl,--no-as-needed)
target_compile_features(consumer PRIVATE cxx_std_20)
target_compile_definitions(consumer PRIVATE MARLO_EXPORTED_TARGETS=${count})
