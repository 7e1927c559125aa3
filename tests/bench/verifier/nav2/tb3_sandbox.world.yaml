# A world on Nav2's real tb3_sandbox map (/work/shared/data/maps, beside the checkout: the same place
# tests/unit/world reads it from), with the example robot: the benchmark of a whole
# `rclc verify` on a real map (nav2.suite.json).
map: ../../../../../shared/data/maps/tb3_sandbox.yaml
robot:
  urdf: ../../../../examples/world/robot.urdf
  base_link: base_link
  arm: {root: arm_base_link, tip: tcp_link}
  gripper_joint: finger_joint
  footprint_margin: 0.05
start: {x: 0.08, y: 1.88, yaw: 0}
