# rcl example world: furniture moved since the start map was made (README.md).
# Written by generate_world.py; edit that script, not this file.
map: room.yaml
truth: room_truth.yaml
robot:
  urdf: ../world/robot.urdf
  base_link: base_link
  arm: {root: arm_base_link, tip: tcp_link}
  gripper_joint: finger_joint
  footprint_margin: 0.05
  lidar_range: 3.0
start: {x: 1.0, y: 2.5, yaw: 0}
objects:
  - {name: sofa, x: 2.0, y: 4.5, z: 0.0, size: [1.8, 0.8, 0.85]}
  - {name: table, x: 8.0, y: 0.6, z: 0.0, size: [1.2, 0.8, 0.75]}
