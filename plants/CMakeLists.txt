# plants/: the robot description and URDF loading (model), terrain, the
# Simbody plant (simbody; the only place Simbody headers are included), the
# joint-space dynamics it can run on instead (tree) and the
# rigid planar model for gait design (rigid).
foreach(sub model terrain tree simbody rigid)
  marlo_selected("plants/${sub}" selected)
  if(selected AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt")
    add_subdirectory(${sub})
  endif()
endforeach()
