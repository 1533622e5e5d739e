<?xml version="1.0"?>
<!--
  A double pendulum for the loader and plant tests: two uniform rods on pin
  joints about +y, hanging along -z at zero angle from a fixed base link.
    upper rod: 1.0 m, 1.0 kg, centre of mass 0.5 m below its hinge
    lower rod: 0.8 m, 0.5 kg, centre of mass 0.4 m below its hinge
  Rod inertias about the centre of mass: m L^2 / 12 across the rod and a small
  1e-4 kg m^2 along it (a thin rod of finite radius).
-->
<robot name="double_pendulum">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0833333333333333" ixy="0" ixz="0" iyy="0.0833333333333333" iyz="0" izz="1e-4"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="1.0"/></geometry>
      <material name="blue"><color rgba="0.2 0.3 0.8 1"/></material>
    </visual>
  </link>
  <link name="lower">
    <inertial>
      <origin xyz="0 0 -0.4" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0266666666666667" ixy="0" ixz="0" iyy="0.0266666666666667" iyz="0" izz="1e-4"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.4" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.8"/></geometry>
      <material name="red"><color rgba="0.8 0.2 0.2 1"/></material>
    </visual>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper"/>
    <child link="lower"/>
    <origin xyz="0 0 -1.0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <contact name="tip" link="lower" xyz="0 0 -0.8" radius="0.01"/>
</robot>
