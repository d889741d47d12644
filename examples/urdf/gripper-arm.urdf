<?xml version="1.0"?>
<!-- A 4-dof arm with a two-finger gripper, written for ILK's examples and
     tests: a continuous base joint, joint axes off the Z axis (not unit
     length on purpose), a prismatic lift, fixed joints with frames hanging
     from them, mimic fingers, and names that are not C++ identifiers. -->
<robot name="gripper-arm">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/>
    </inertial>
  </link>
  <link name="turret"/>
  <link name="lift/carriage"/>
  <link name="upper-arm"/>
  <link name="forearm"/>
  <link name="wrist.flange"/>
  <link name="tool"/>
  <link name="finger_left"/>
  <link name="finger_right"/>

  <joint name="base_yaw" type="continuous">
    <parent link="base"/>
    <child link="turret"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 2"/>
  </joint>
  <joint name="lift" type="prismatic">
    <parent link="turret"/>
    <child link="lift/carriage"/>
    <origin xyz="0.05 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.4" effort="100" velocity="0.5"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="lift/carriage"/>
    <child link="upper-arm"/>
    <origin xyz="0.1 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 1 1"/>
    <limit lower="-2.0" upper="2.0" effort="50" velocity="1.0"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper-arm"/>
    <child link="forearm"/>
    <origin xyz="0.3 0 0" rpy="0 0.3 -0.2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="1.0"/>
  </joint>
  <joint name="flange_mount" type="fixed">
    <parent link="forearm"/>
    <child link="wrist.flange"/>
    <origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <parent link="wrist.flange"/>
    <child link="tool"/>
    <origin xyz="0 0 0.08" rpy="0 0 3.141592653589793"/>
  </joint>
  <joint name="finger_left_joint" type="prismatic">
    <parent link="tool"/>
    <child link="finger_left"/>
    <origin xyz="0 0.01 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.03" effort="10" velocity="0.1"/>
  </joint>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="tool"/>
    <child link="finger_right"/>
    <origin xyz="0 -0.01 0.02" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.03" effort="10" velocity="0.1"/>
    <mimic joint="finger_left_joint" multiplier="1.0" offset="0.002"/>
  </joint>
</robot>
