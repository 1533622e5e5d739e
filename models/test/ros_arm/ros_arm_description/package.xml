<?xml version="1.0"?>
<!-- A stand-in ROS package: only its folder layout matters to the loader. -->
<package format="2">
  <name>ros_arm_description</name>
  <version>0.0.0</version>
  <description>A three-joint arm written the way ROS descriptions are, for the URDF loader tests.</description>
  <maintainer email="nobody@example.com">nobody</maintainer>
  <license>BSD</license>
</package>
