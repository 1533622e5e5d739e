# The Simbody plant: the generic URDF-to-Simbody builder and the MARLO plant.
# Simbody stays private: no public header of this library includes it.
#
# Simbody 3.7's headers do not compile as C++20 (its index types' comparison
# operators become ambiguous with C++20's reversed candidates), so the
# translation units that include them are an object library built as C++17.
# Their own headers (plants/simbody/*.h) stay valid C++17 for that reason.
set(marlo_plants_simbody_engine_sources
  simbody_model.cc
  multibody_builder.cc
  terrain_contact.cc
  linear_mobility_constraint.cc
  marlo_multibody.cc)
add_library(marlo_plants_simbody_engine OBJECT ${marlo_plants_simbody_engine_sources})
set_target_properties(marlo_plants_simbody_engine PROPERTIES CXX_STANDARD 17)
target_include_directories(marlo_plants_simbody_engine PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(marlo_plants_simbody_engine PRIVATE marlo_plants_model marlo_simbody)
marlo_warnings(marlo_plants_simbody_engine)
# GCC 12 reports false array-bounds hits inside Simbody's inlined Vec code.
target_compile_options(marlo_plants_simbody_engine PRIVATE -Wno-array-bounds)


set(marlo_plants_simbody_public_deps marlo_plants_model marlo_terrain)
set(marlo_plants_simbody_sources
  $<TARGET_OBJECTS:marlo_plants_simbody_engine>
  marlo_plant_options.cc
  marlo_multibody_terrain.cc
  foot_contact_law.cc
  marlo_joint_space_engine.cc)
# The MarloPlant block needs the systems framework.
if(TARGET marlo_systems)
  list(APPEND marlo_plants_simbody_public_deps marlo_systems)
  list(APPEND marlo_plants_simbody_sources marlo_plant.cc)
endif()
marlo_add_library(marlo_plants_simbody
  SOURCES
    ${marlo_plants_simbody_sources}
  PUBLIC_DEPS ${marlo_plants_simbody_public_deps}
  PRIVATE_DEPS marlo_simbody marlo_plants_tree)
