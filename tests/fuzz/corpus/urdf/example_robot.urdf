<?xml version="1.0"?>
<!-- rcl example robot: a household mobile manipulator. Written by
     generate_world.py; edit that script, not this file.
     base_link: on the floor at the centre of rotation, x forward, z up.
     Footprint: the base_link collision box, 0.45 m x 0.35 m, 0.30 m high.
     Arm: 5 revolute joints from arm_base_link to tcp_link, reach 0.78 m from the
     shoulder_lift_joint axis (0.44 m above the floor).
     Gripper: finger_joint (prismatic, 0.0-0.08 m) is the jaw opening; the left jaw
     slides, the right jaw is fixed, so at 0.08 m the jaws are centred on tcp_link. -->
<robot name="rcl_household_manipulator">
  <material name="grey"><color rgba="0.55 0.55 0.58 1"/></material>
  <material name="dark"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="orange"><color rgba="0.95 0.5 0.1 1"/></material>
  <material name="white"><color rgba="0.92 0.92 0.92 1"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0.0 0.0 0.15" rpy="0.0 0.0 0.0"/>
      <mass value="20.0"/>
      <inertia ixx="0.354167" ixy="0" ixz="0" iyy="0.487500" iyz="0" izz="0.541667"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.15" rpy="0.0 0.0 0.0"/>
      <geometry><box size="0.45 0.35 0.3"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.15" rpy="0.0 0.0 0.0"/>
      <geometry><box size="0.45 0.35 0.3"/></geometry>
    </collision>
  </link>
  <link name="left_wheel_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="1.5708 0.0 0.0"/>
      <mass value="0.8"/>
      <inertia ixx="0.001387" ixy="0" ixz="0" iyy="0.001387" iyz="0" izz="0.002560"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="1.5708 0.0 0.0"/>
      <geometry><cylinder radius="0.08" length="0.04"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel_link"/>
    <origin xyz="0.0 0.145 0.08" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
  </joint>
  <link name="right_wheel_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="1.5708 0.0 0.0"/>
      <mass value="0.8"/>
      <inertia ixx="0.001387" ixy="0" ixz="0" iyy="0.001387" iyz="0" izz="0.002560"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="1.5708 0.0 0.0"/>
      <geometry><cylinder radius="0.08" length="0.04"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel_link"/>
    <origin xyz="0.0 -0.145 0.08" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
  </joint>
  <link name="laser_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.2"/>
      <inertia ixx="0.000088" ixy="0" ixz="0" iyy="0.000088" iyz="0" izz="0.000123"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser_link"/>
    <origin xyz="0.185 0.0 0.24" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="mast_link">
    <inertial>
      <origin xyz="0.0 0.0 0.45" rpy="0.0 0.0 0.0"/>
      <mass value="1.0"/>
      <inertia ixx="0.067725" ixy="0" ixz="0" iyy="0.067725" iyz="0" izz="0.000450"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.45" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.03" length="0.9"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.45" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.03" length="0.9"/></geometry>
    </collision>
  </link>
  <joint name="mast_joint" type="fixed">
    <parent link="base_link"/>
    <child link="mast_link"/>
    <origin xyz="-0.15 0.0 0.3" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="camera_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.15"/>
      <inertia ixx="0.000191" ixy="0" ixz="0" iyy="0.000031" iyz="0" izz="0.000200"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><box size="0.04 0.12 0.03"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="mast_link"/>
    <child link="camera_link"/>
    <origin xyz="0.04 0.0 0.92" rpy="0.0 0.6 0.0"/>
  </joint>
  <link name="arm_base_link">
    <inertial>
      <origin xyz="0.0 0.0 0.025" rpy="0.0 0.0 0.0"/>
      <mass value="1.0"/>
      <inertia ixx="0.001108" ixy="0" ixz="0" iyy="0.001108" iyz="0" izz="0.001800"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.025" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.06" length="0.05"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.025" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.06" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="arm_mount_joint" type="fixed">
    <parent link="base_link"/>
    <child link="arm_base_link"/>
    <origin xyz="0.12 0.0 0.3" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0.0 0.0 0.045" rpy="0.0 0.0 0.0"/>
      <mass value="1.2"/>
      <inertia ixx="0.001560" ixy="0" ixz="0" iyy="0.001560" iyz="0" izz="0.001500"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.045" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.05" length="0.09"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.045" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.05" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="arm_base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0.0 0.0 0.05" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-2.967" upper="2.967" effort="40.0" velocity="1.5"/>
  </joint>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="0.0 0.0 0.16" rpy="0.0 0.0 0.0"/>
      <mass value="1.5"/>
      <inertia ixx="0.013400" ixy="0" ixz="0" iyy="0.013400" iyz="0" izz="0.001200"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.16" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.04" length="0.32"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.16" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.04" length="0.32"/></geometry>
    </collision>
  </link>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0.0 0.0 0.09" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit lower="-2.0" upper="2.0" effort="60.0" velocity="1.2"/>
  </joint>
  <link name="forearm_link">
    <inertial>
      <origin xyz="0.0 0.0 0.15" rpy="0.0 0.0 0.0"/>
      <mass value="1.0"/>
      <inertia ixx="0.007806" ixy="0" ixz="0" iyy="0.007806" iyz="0" izz="0.000613"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.15" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.035" length="0.3"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.15" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.035" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0.0 0.0 0.32" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit lower="-2.6" upper="2.6" effort="40.0" velocity="1.5"/>
  </joint>
  <link name="wrist_link">
    <inertial>
      <origin xyz="0.0 0.0 0.025" rpy="0.0 0.0 0.0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000206" ixy="0" ixz="0" iyy="0.000206" iyz="0" izz="0.000245"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.025" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.035" length="0.05"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.025" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.035" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="wrist_pitch_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_link"/>
    <origin xyz="0.0 0.0 0.3" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit lower="-2.0" upper="2.0" effort="15.0" velocity="2.0"/>
  </joint>
  <link name="gripper_link">
    <inertial>
      <origin xyz="0.0 0.0 0.02" rpy="0.0 0.0 0.0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000883" ixy="0" ixz="0" iyy="0.000217" iyz="0" izz="0.000967"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.02" rpy="0.0 0.0 0.0"/>
      <geometry><box size="0.06 0.14 0.04"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.02" rpy="0.0 0.0 0.0"/>
      <geometry><box size="0.06 0.14 0.04"/></geometry>
    </collision>
  </link>
  <joint name="wrist_roll_joint" type="revolute">
    <parent link="wrist_link"/>
    <child link="gripper_link"/>
    <origin xyz="0.0 0.0 0.05" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-2.967" upper="2.967" effort="8.0" velocity="2.5"/>
  </joint>
  <link name="tcp_link"/>
  <joint name="tcp_joint" type="fixed">
    <parent link="gripper_link"/>
    <child link="tcp_link"/>
    <origin xyz="0.0 0.0 0.11" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="right_finger_link">
    <inertial>
      <origin xyz="0.0 -0.0075 0.04" rpy="0.0 0.0 0.0"/>
      <mass value="0.05"/>
      <inertia ixx="0.000028" ixy="0" ixz="0" iyy="0.000028" iyz="0" izz="0.000003"/>
    </inertial>
    <visual>
      <origin xyz="0.0 -0.0075 0.04" rpy="0.0 0.0 0.0"/>
      <geometry><box size="0.02 0.015 0.08"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.0 -0.0075 0.04" rpy="0.0 0.0 0.0"/>
      <geometry><box size="0.02 0.015 0.08"/></geometry>
    </collision>
  </link>
  <joint name="right_finger_joint" type="fixed">
    <parent link="gripper_link"/>
    <child link="right_finger_link"/>
    <origin xyz="0.0 -0.04 0.04" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="left_finger_link">
    <inertial>
      <origin xyz="0.0 0.0075 0.04" rpy="0.0 0.0 0.0"/>
      <mass value="0.05"/>
      <inertia ixx="0.000028" ixy="0" ixz="0" iyy="0.000028" iyz="0" izz="0.000003"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0075 0.04" rpy="0.0 0.0 0.0"/>
      <geometry><box size="0.02 0.015 0.08"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.0 0.0075 0.04" rpy="0.0 0.0 0.0"/>
      <geometry><box size="0.02 0.015 0.08"/></geometry>
    </collision>
  </link>
  <joint name="finger_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="left_finger_link"/>
    <origin xyz="0.0 -0.04 0.04" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit lower="0.0" upper="0.08" effort="40.0" velocity="0.05"/>
  </joint>
</robot>
