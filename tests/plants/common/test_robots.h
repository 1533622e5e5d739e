#pragma once
// Test support: small robots both dynamics engines (plants/simbody,
// plants/tree) are checked on, and MARLO with the plant options the plant
// tests vary.

#include <string>

#include "plants/model/marlo_kinematics.h"
#include "plants/model/urdf_loader.h"

namespace marlo::plants::testing {

// One free body with a full inertia tensor and an offset, rotated centre of
// mass: checks the URDF-to-engine inertia conversion (shift to the body
// origin, URDF's argument order ixx, ixy, ixz, iyy, iyz, izz).
inline RobotDescription FreeBlock() {
  return ParseRobotDescription(R"(<robot name="block">
  <link name="block">
    <inertial>
      <origin xyz="0.1 -0.2 0.3" rpy="0.3 -0.2 0.5"/>
      <mass value="2.0"/>
      <inertia ixx="0.5" ixy="0.05" ixz="-0.03" iyy="0.4" iyz="0.02" izz="0.3"/>
    </inertial>
  </link></robot>)",
                               "block.urdf");
}

// A rod (1 kg, 0.1 kg m^2 about its centre 0.5 m below the pivot) on a
// continuous pivot about +y driven through a 50:1 gear by a rotor of
// 1e-3 kg m^2; its base massless (welded) or of 3 kg (able to move).
inline RobotDescription GearedArm(bool massive_base = false) {
  const std::string base = massive_base ? R"(<link name="base"><inertial><mass value="3"/>
      <inertia ixx="0.2" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.2"/></inertial></link>)"
                                        : R"(<link name="base"/>)";
  return ParseRobotDescription(R"(<robot name="arm">)" + base + R"(
  <link name="arm">
    <inertial><origin xyz="0 0 -0.5"/><mass value="1.0"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="pivot" type="continuous"><parent link="base"/><child link="arm"/>
    <axis xyz="0 1 0"/></joint>
  <actuator name="pivot_motor" joint="pivot" gear_ratio="50" rotor_inertia="1e-3"
            motor_torque_limit="5"/>
  </robot>)",
                               massive_base ? "arm_on_a_cart.urdf" : "arm.urdf");
}

inline const RobotDescription& Marlo() {
  static const RobotDescription robot =
      LoadRobotDescription(std::string(MARLO_SOURCE_DIR) + "/" + kMarloUrdfRelativePath);
  return robot;
}

}  // namespace marlo::plants::testing
