<?xml version="1.0"?>
<!-- A test robot: a 0.6 x 0.4 m box base, a 3-joint arm (yaw, pitch, pitch) and one prismatic
     finger. With all joints at zero the tool point is 0.55 m ahead of the arm base, 0.15 m up. -->
<robot name="test_bot">
  <link name="base_link">
    <collision>
      <origin xyz="0.05 0 0.15" rpy="0 0 0"/>
      <geometry><box size="0.6 0.4 0.3"/></geometry>
    </collision>
  </link>
  <link name="arm_base_link"/>
  <joint name="arm_mount" type="fixed">
    <parent link="base_link"/>
    <child link="arm_base_link"/>
    <origin xyz="0.2 0 0.3" rpy="0 0 0"/>
  </joint>
  <link name="shoulder_link"/>
  <joint name="shoulder_yaw" type="revolute">
    <parent link="arm_base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="1.5"/>
  </joint>
  <link name="upper_arm_link"/>
  <joint name="shoulder_pitch" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1.5"/>
  </joint>
  <link name="forearm_link"/>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="8" velocity="2.0"/>
  </joint>
  <link name="tcp_link"/>
  <joint name="tcp_joint" type="fixed">
    <parent link="forearm_link"/>
    <child link="tcp_link"/>
    <origin xyz="0.25 0 0"/>
  </joint>
  <link name="finger_link"/>
  <joint name="finger_joint" type="prismatic">
    <parent link="forearm_link"/>
    <child link="finger_link"/>
    <origin xyz="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.08" effort="5" velocity="0.1"/>
  </joint>
</robot>
