# rcl example world: a four-room flat (living room, kitchen, hallway, bedroom).
# Written by generate_world.py; edit that script, not this file. See README.md.
# No octomap yet: arm checks cover reach, IK and joint limits only.
map: house.yaml
truth: house_truth.yaml
robot:
  urdf: robot.urdf
  base_link: base_link
  arm: {root: arm_base_link, tip: tcp_link}
  gripper_joint: finger_joint
  footprint_margin: 0.05
  lidar_range: 4.0
start: {x: 3.0, y: 2.0, yaw: 0}
objects:
  - {name: bottle, x: 8.7, y: 2.6, z: 0.75, size: [0.07, 0.07, 0.25]}
  - {name: cup, x: 9.1, y: 2.28, z: 0.75, size: [0.075, 0.075, 0.095]}
  - {name: remote, x: 9.925, y: 7.525, z: 0.55, size: [0.05, 0.15, 0.02], visible: false}
  - {name: sofa, x: 0.6, y: 2.2, z: 0.0, size: [0.9, 2.0, 0.85]}
  - {name: coffee_table, x: 2.0, y: 2.2, z: 0.0, size: [0.5, 0.5, 0.45]}
  - {name: bookshelf, x: 4.4, y: 4.225, z: 0.0, size: [1.2, 0.35, 1.8]}
  - {name: kitchen_table, x: 9.2, y: 2.6, z: 0.0, size: [1.2, 0.8, 0.75]}
  - {name: counter, x: 10.175, y: 0.45, z: 0.0, size: [3.35, 0.6, 0.9]}
  - {name: fridge, x: 11.5, y: 4.05, z: 0.0, size: [0.7, 0.7, 1.8]}
  - {name: shoe_cabinet, x: 0.35, y: 6.6, z: 0.0, size: [0.4, 1.2, 1.0]}
  - {name: wardrobe, x: 5.9, y: 4.85, z: 0.0, size: [1.8, 0.6, 2.0]}
  - {name: bed, x: 8.8, y: 6.85, z: 0.0, size: [1.6, 2.0, 0.55]}
  - {name: nightstand, x: 9.925, y: 7.65, z: 0.0, size: [0.45, 0.4, 0.55]}
  - {name: desk, x: 11.55, y: 5.8, z: 0.0, size: [0.6, 1.2, 0.75]}
user_inputs: ["bring me the bottle"]
