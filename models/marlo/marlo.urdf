<?xml version="1.0"?>
<!--
  MARLO, the Michigan copy of the ATRIAS 3D biped, spring-less as in the model of
  Da, Hartley and Grizzle 2017. Frames and extension elements: docs/model.md.

  Frames: x forward, y left, z up (the torso frame at zero pitch/roll/yaw).
  Every leg link's frame sits at its proximal hinge and the link hangs along -z
  at zero joint angle; all sagittal joints turn about +y, so a positive motor
  angle swings the foot backward; hip abduction turns about +x.

  Numbers: link masses, centres of mass and inertias are the Michigan lab's
  spring-less URDF (public repository gyk1993/3D_Marlo_Yukai, file
  Model-Generator/models/atrias/urdf/atrias.urdf, called [L] below), whose frames
  have y forward, x to the right and z up, with the leg links pointing along +z.
  Converted into our frames:
    torso and hips:  (x, y, z)_ours = ( y_L, -x_L,  z_L)
    leg links:       (x, y, z)_ours = (-y_L, -x_L, -z_L)   ([L]'s link turned by pi
                     about its hinge axis so that it hangs down)
  and the inertia tensors with the same rotation (I_ours = R I_L R^T). [L] uses the
  same products of inertia on both sides while mirroring the centres of mass; here
  the left side is the exact mirror image (y -> -y) of the right side, so the
  products Ixy and Iyz change sign between sides.
  Total 52.3082 kg; the series-spring assemblies of the compliant robot (about
  2.5 kg per leg) are left out, as the paper does.

  Joint ranges: the motor ranges are Oregon State's published mechanical limits of
  ATRIAS (public repository sir-avinash/atrias-matlab, mechanical_params.m:
  shin 135..287.5 deg, thigh 72.5..225 deg, their angles measured so that pi is
  straight down and growing forward, i.e. q_ours = pi - phi_OSU):
    motor A (shin):  -107.5 .. 45 deg,   motor B (thigh): -45 .. 107.5 deg.
  The knee angle q_KA = q_B - q_A must stay within 25.5 .. 160 deg (same source); a
  limit on one motor joint cannot say that, but the passive hinges can: the
  four-bar hinge angle equals q_B - q_A and the lower-leg hinge angle q_A - q_B,
  so their limits are exactly the knee range.
  Hip abduction: -0.28 .. 0.13 rad for the right leg (negative = foot outward),
  mirrored for the left, from Oregon State's lateral foot-placement clamp.
  Efforts are joint-side: motor limit x gear ratio (5 N m x 50, 3 N m x 26.7).
  Leg speed 7.88 rad/s at the joint (Oregon State); no published hip speed, so 0
  (= no limit, the project's convention).
-->
<robot name="marlo">

  <material name="torso_grey"><color rgba="0.35 0.35 0.38 1"/></material>
  <material name="hip_orange"><color rgba="0.96 0.48 0.26 1"/></material>
  <material name="link_silver"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="link_dark"><color rgba="0.25 0.25 0.28 1"/></material>
  <material name="foot_black"><color rgba="0.08 0.08 0.08 1"/></material>

  <!-- Torso: the frame origin is the midpoint of the two hip hinge points (the
       hip abduction axis passes through it), so the frame's height is the hip
       height. [L] COM (0, -0.0018, 0.4024), I = diag(2.0437, 1.5226, 0.9154). -->
  <link name="torso">
    <inertial>
      <origin xyz="-0.0018 0 0.4024" rpy="0 0 0"/>
      <mass value="21.5"/>
      <inertia ixx="1.5226" ixy="0" ixz="0" iyy="2.0437" iyz="0" izz="0.9154"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.36" rpy="0 0 0"/>
      <geometry><box size="0.24 0.26 0.56"/></geometry>
      <material name="torso_grey"/>
    </visual>
  </link>

  <!-- ===================== Right leg ===================== -->
  <!-- Hip: abduction shaft with both leg motors; its frame coincides with the
       torso frame at zero abduction. [L] COM (0.1834, 0.00025, 0.00678). -->
  <link name="right_hip">
    <inertial>
      <origin xyz="0.00025 -0.1834 0.00678" rpy="0 0 0"/>
      <mass value="12.84085"/>
      <inertia ixx="0.11101" ixy="0.00489" ixz="0.003" iyy="0.10791" iyz="0.01393" izz="0.06896"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.09155 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.035" length="0.1831"/></geometry>
      <material name="hip_orange"/>
    </visual>
    <visual>
      <origin xyz="0 -0.135 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.11" length="0.07"/></geometry>
      <material name="hip_orange"/>
    </visual>
  </link>

  <!-- link A, driven by motor A, 0.4 m. [L] COM (-0.0045, -0.0157, 0.1822). -->
  <link name="right_shin">
    <inertial>
      <origin xyz="0.0157 0.0045 -0.1822" rpy="0 0 0"/>
      <mass value="0.7555"/>
      <inertia ixx="0.0295" ixy="0" ixz="0.0006" iyy="0.0309" iyz="0.0004" izz="0.0024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.016" length="0.4"/></geometry>
      <material name="link_dark"/>
    </visual>
  </link>

  <!-- link B, driven by motor B, 0.5 m. [L] COM (0.0062, 0.0253, 0.1435). -->
  <link name="right_thigh">
    <inertial>
      <origin xyz="-0.0253 -0.0062 -0.1435" rpy="0 0 0"/>
      <mass value="0.7671"/>
      <inertia ixx="0.021" ixy="0.0001" ixz="-0.0014" iyy="0.0228" iyz="-0.0004" izz="0.0029"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.016" length="0.5"/></geometry>
      <material name="link_dark"/>
    </visual>
  </link>

  <!-- four-bar link, 0.5 m, hinged at the end of A, stays parallel to B. [L] COM (0, 0.0014, 0.1137). -->
  <link name="right_four_bar">
    <inertial>
      <origin xyz="-0.0014 0 -0.1137" rpy="0 0 0"/>
      <mass value="0.646"/>
      <inertia ixx="0.0179" ixy="0" ixz="-0.0001" iyy="0.0176" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.5"/></geometry>
      <material name="link_silver"/>
    </visual>
  </link>

  <!-- lower leg, 0.5 m, hinged at the end of B, stays parallel to A; the foot is its end. [L] COM (0.00002, 0.00017, 0.15203). -->
  <link name="right_lower_leg">
    <inertial>
      <origin xyz="-0.00017 -0.00002 -0.15203" rpy="0 0 0"/>
      <mass value="0.39465"/>
      <inertia ixx="0.01272" ixy="0" ixz="0" iyy="0.0126" iyz="0" izz="0.00019"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.5"/></geometry>
      <material name="link_silver"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="foot_black"/>
    </visual>
  </link>

  <joint name="right_hip_abduction" type="revolute">
    <parent link="torso"/>
    <child link="right_hip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.28" upper="0.13" effort="80.1" velocity="0"/>
  </joint>
  <joint name="right_motor_a" type="revolute">
    <parent link="right_hip"/>
    <child link="right_shin"/>
    <origin xyz="0 -0.1831 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.876228946" upper="0.785398163" effort="250" velocity="7.88"/>
  </joint>
  <joint name="right_motor_b" type="revolute">
    <parent link="right_hip"/>
    <child link="right_thigh"/>
    <origin xyz="0 -0.1831 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.785398163" upper="1.876228946" effort="250" velocity="7.88"/>
  </joint>
  <!-- Passive hinges: angle q_B - q_A (four-bar) and q_A - q_B (lower leg) when the
       loop is closed, so their limits are the knee range 25.5 .. 160 deg. -->
  <joint name="right_four_bar_hinge" type="revolute">
    <parent link="right_shin"/>
    <child link="right_four_bar"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.445058959" upper="2.792526803" effort="0" velocity="0"/>
  </joint>
  <joint name="right_lower_leg_hinge" type="revolute">
    <parent link="right_thigh"/>
    <child link="right_lower_leg"/>
    <origin xyz="0 0 -0.5" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.792526803" upper="-0.445058959" effort="0" velocity="0"/>
  </joint>

  <!-- The parallelogram: the four-bar link's far end is pinned to the lower leg
       0.4 m below the lower leg's top (0.1 m above the foot). -->
  <loop name="right_four_bar_loop">
    <link1 link="right_four_bar" xyz="0 0 -0.5"/>
    <link2 link="right_lower_leg" xyz="0 0 -0.4"/>
    <axis xyz="0 1 0"/>
  </loop>
  <!-- Motors: N = 50 harmonic drives (rotor 9.6e-4 kg m^2, 2.4 kg m^2 reflected),
       hip N = 26.7 (rotor 7e-4 kg m^2, 0.499 kg m^2 reflected); torque limits at
       the motor (paper Table I). -->
  <actuator name="right_leg_a_motor" joint="right_motor_a" gear_ratio="50" rotor_inertia="9.6e-4" motor_torque_limit="5"/>
  <actuator name="right_leg_b_motor" joint="right_motor_b" gear_ratio="50" rotor_inertia="9.6e-4" motor_torque_limit="5"/>
  <actuator name="right_hip_motor" joint="right_hip_abduction" gear_ratio="26.7" rotor_inertia="7e-4" motor_torque_limit="3"/>
  <!-- Point foot: a sphere centred on the lower leg's end. -->
  <contact name="right_foot" link="right_lower_leg" xyz="0 0 -0.5" radius="0.02"/>

  <!-- ===================== Left leg ===================== -->
  <!-- Hip: abduction shaft with both leg motors; its frame coincides with the
       torso frame at zero abduction. [L] COM (-0.1834, 0.00025, 0.00678). -->
  <link name="left_hip">
    <inertial>
      <origin xyz="0.00025 0.1834 0.00678" rpy="0 0 0"/>
      <mass value="12.84085"/>
      <inertia ixx="0.11101" ixy="-0.00489" ixz="0.003" iyy="0.10791" iyz="-0.01393" izz="0.06896"/>
    </inertial>
    <visual>
      <origin xyz="0 0.09155 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.035" length="0.1831"/></geometry>
      <material name="hip_orange"/>
    </visual>
    <visual>
      <origin xyz="0 0.135 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.11" length="0.07"/></geometry>
      <material name="hip_orange"/>
    </visual>
  </link>

  <!-- link A, driven by motor A, 0.4 m. [L] COM (0.0045, -0.0157, 0.1822). -->
  <link name="left_shin">
    <inertial>
      <origin xyz="0.0157 -0.0045 -0.1822" rpy="0 0 0"/>
      <mass value="0.7555"/>
      <inertia ixx="0.0295" ixy="0" ixz="0.0006" iyy="0.0309" iyz="-0.0004" izz="0.0024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.016" length="0.4"/></geometry>
      <material name="link_dark"/>
    </visual>
  </link>

  <!-- link B, driven by motor B, 0.5 m. [L] COM (-0.0062, 0.0253, 0.1435). -->
  <link name="left_thigh">
    <inertial>
      <origin xyz="-0.0253 0.0062 -0.1435" rpy="0 0 0"/>
      <mass value="0.7671"/>
      <inertia ixx="0.021" ixy="-0.0001" ixz="-0.0014" iyy="0.0228" iyz="0.0004" izz="0.0029"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.016" length="0.5"/></geometry>
      <material name="link_dark"/>
    </visual>
  </link>

  <!-- four-bar link, 0.5 m, hinged at the end of A, stays parallel to B. [L] COM (0, 0.0014, 0.1137). -->
  <link name="left_four_bar">
    <inertial>
      <origin xyz="-0.0014 0 -0.1137" rpy="0 0 0"/>
      <mass value="0.646"/>
      <inertia ixx="0.0179" ixy="0" ixz="-0.0001" iyy="0.0176" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.5"/></geometry>
      <material name="link_silver"/>
    </visual>
  </link>

  <!-- lower leg, 0.5 m, hinged at the end of B, stays parallel to A; the foot is its end. [L] COM (-0.00002, 0.00017, 0.15203). -->
  <link name="left_lower_leg">
    <inertial>
      <origin xyz="-0.00017 0.00002 -0.15203" rpy="0 0 0"/>
      <mass value="0.39465"/>
      <inertia ixx="0.01272" ixy="0" ixz="0" iyy="0.0126" iyz="0" izz="0.00019"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.5"/></geometry>
      <material name="link_silver"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="foot_black"/>
    </visual>
  </link>

  <joint name="left_hip_abduction" type="revolute">
    <parent link="torso"/>
    <child link="left_hip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.13" upper="0.28" effort="80.1" velocity="0"/>
  </joint>
  <joint name="left_motor_a" type="revolute">
    <parent link="left_hip"/>
    <child link="left_shin"/>
    <origin xyz="0 0.1831 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.876228946" upper="0.785398163" effort="250" velocity="7.88"/>
  </joint>
  <joint name="left_motor_b" type="revolute">
    <parent link="left_hip"/>
    <child link="left_thigh"/>
    <origin xyz="0 0.1831 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.785398163" upper="1.876228946" effort="250" velocity="7.88"/>
  </joint>
  <!-- Passive hinges: angle q_B - q_A (four-bar) and q_A - q_B (lower leg) when the
       loop is closed, so their limits are the knee range 25.5 .. 160 deg. -->
  <joint name="left_four_bar_hinge" type="revolute">
    <parent link="left_shin"/>
    <child link="left_four_bar"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.445058959" upper="2.792526803" effort="0" velocity="0"/>
  </joint>
  <joint name="left_lower_leg_hinge" type="revolute">
    <parent link="left_thigh"/>
    <child link="left_lower_leg"/>
    <origin xyz="0 0 -0.5" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.792526803" upper="-0.445058959" effort="0" velocity="0"/>
  </joint>

  <!-- The parallelogram: the four-bar link's far end is pinned to the lower leg
       0.4 m below the lower leg's top (0.1 m above the foot). -->
  <loop name="left_four_bar_loop">
    <link1 link="left_four_bar" xyz="0 0 -0.5"/>
    <link2 link="left_lower_leg" xyz="0 0 -0.4"/>
    <axis xyz="0 1 0"/>
  </loop>
  <!-- Motors: N = 50 harmonic drives (rotor 9.6e-4 kg m^2, 2.4 kg m^2 reflected),
       hip N = 26.7 (rotor 7e-4 kg m^2, 0.499 kg m^2 reflected); torque limits at
       the motor (paper Table I). -->
  <actuator name="left_leg_a_motor" joint="left_motor_a" gear_ratio="50" rotor_inertia="9.6e-4" motor_torque_limit="5"/>
  <actuator name="left_leg_b_motor" joint="left_motor_b" gear_ratio="50" rotor_inertia="9.6e-4" motor_torque_limit="5"/>
  <actuator name="left_hip_motor" joint="left_hip_abduction" gear_ratio="26.7" rotor_inertia="7e-4" motor_torque_limit="3"/>
  <!-- Point foot: a sphere centred on the lower leg's end. -->
  <contact name="left_foot" link="left_lower_leg" xyz="0 0 -0.5" radius="0.02"/>
</robot>
