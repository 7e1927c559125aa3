map: &m house.yaml
truth: *m
robot: {urdf: robot.urdf, arm: {root: arm_base_link, tip: tcp_link}, gripper_joint: finger_joint}
start: {x: 0.5, y: 0.5}
objects: []
