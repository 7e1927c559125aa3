map: house.yaml
truth: house_truth.yaml
robot:
  urdf: robot.urdf
  base_link: base_link
  arm: {root: arm_base_link, tip: tcp_link}
  gripper_joint: finger_joint
  footprint_margin: 0.05
  lidar_range: 4.0
start: {x: 0.0, y: 0.0, yaw: 90}
objects:
  - {name: bottle, x: 1.0, y: 0.5, z: 0.75, size: [0.07, 0.07, 0.25]}
  - {name: remote, x: 0.5, y: 1.0, z: 0.5, size: [0.05, 0.15, 0.02], visible: false}
user_inputs: ["bring me the bottle", ""]
