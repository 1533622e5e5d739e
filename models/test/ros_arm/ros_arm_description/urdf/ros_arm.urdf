<?xml version="1.0"?>
<!--
  A three-joint arm in the style of a ROS robot description, for the loader,
  the engines' agreement and marlo-model inspect:
  - every visual mesh is a package://ros_arm_description/... name (resolved
    through ROS_PACKAGE_PATH or the loader's package path: models/test/ros_arm);
    the gripper's mesh is not shipped (a missing visual: loads with a warning);
  - "world" has no <inertial> and is welded to "base_link" (a welded base);
  - "flange", "tool0" and "ee_link" are zero-mass frames (mass 0, inertia 0);
  - <dynamics damping="..." friction="0"/> on the joints, as ROS files write it.
  Masses and inertias are made up but physical (solid cylinders and boxes).
-->
<robot name="ros_arm">
  <link name="world"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0133" ixy="0" ixz="0" iyy="0.0133" iyz="0" izz="0.02"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ros_arm_description/meshes/link.stl"/></geometry>
    </visual>
  </link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="150" velocity="3.15"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="3.7"/>
      <inertia ixx="0.0103" ixy="0" ixz="0" iyy="0.0103" iyz="0" izz="0.0067"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ros_arm_description/meshes/link.stl" scale="1 1 2"/></geometry>
    </visual>
  </link>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0.12 0.09" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="150" velocity="3.15"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="0.02 0.01 0.21" rpy="0.1 0.2 0.3"/>
      <mass value="8.4"/>
      <inertia ixx="0.133" ixy="0.002" ixz="-0.001" iyy="0.131" iyz="0.003" izz="0.0151"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ros_arm_description/meshes/link.stl" scale="1 1 8"/></geometry>
    </visual>
  </link>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 -0.09 0.42" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="28" velocity="3.15"/>
    <dynamics damping="0.2"/>
  </joint>
  <link name="forearm_link">
    <inertial>
      <origin xyz="0 0 0.19" rpy="0 0 0"/>
      <mass value="2.3"/>
      <inertia ixx="0.0312" ixy="0" ixz="0" iyy="0.0312" iyz="0" izz="0.0041"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ros_arm_description/meshes/link.stl" scale="1 1 8"/></geometry>
    </visual>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="forearm_link"/>
    <child link="flange"/>
    <origin xyz="0 0 0.39" rpy="0 0 0"/>
  </joint>
  <link name="flange">
    <inertial>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="tool0_joint" type="fixed">
    <parent link="flange"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
  </joint>
  <link name="tool0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://ros_arm_description/meshes/gripper.dae"/></geometry>
    </visual>
  </link>
  <joint name="ee_fixed_joint" type="fixed">
    <parent link="tool0"/>
    <child link="ee_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
  <link name="ee_link">
    <inertial>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
</robot>
