# Only the required fields of a world file.
map: house.yaml
robot:
  urdf: robot.urdf
  arm: {root: arm_base_link, tip: tcp_link}
  gripper_joint: finger_joint
start: {x: 0.0, y: 0.0}
