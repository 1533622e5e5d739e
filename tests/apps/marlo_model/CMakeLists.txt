marlo_add_test(apps_marlo_model_test
  SOURCES model_inspection_test.cc
  DEPS marlo_model_inspection marlo_plants_model)

# The program itself: the report on a ROS-style robot, and a bad file's exit.
set(ros_arm_package "${PROJECT_SOURCE_DIR}/models/test/ros_arm")
set(ros_arm "${ros_arm_package}/ros_arm_description/urdf/ros_arm.urdf")
add_test(NAME marlo_model.inspect_reports_a_ros_robot
  COMMAND marlo-model inspect ${ros_arm} --package-path ${ros_arm_package})
set_tests_properties(marlo_model.inspect_reports_a_ros_robot PROPERTIES
  ENVIRONMENT "ROS_PACKAGE_PATH=;${MARLO_SANITIZER_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "degrees of freedom: 3 .*warnings: 1\n  link 'tool0': visual mesh")
add_test(NAME marlo_model.inspect_fails_on_a_bad_file
  COMMAND marlo-model inspect ${PROJECT_SOURCE_DIR}/models/test/no_such_robot.urdf)
set_tests_properties(marlo_model.inspect_fails_on_a_bad_file PROPERTIES WILL_FAIL TRUE)
