#!/usr/bin/env python3
"""Generate the rcl example world: a four-room flat for a household mobile manipulator.

Standard library only, deterministic: running it twice writes byte-identical files.
It writes, next to itself:

  house_truth.pgm/.yaml  the full map (ROS map_server format), used only by the simulator
  house.pgm/.yaml        the SLAM map at start: a LiDAR ray cast from the start pose on the truth
  robot.urdf             the mobile manipulator (box base, 5-DoF arm, one-jaw parallel gripper)
  rcl-world.yaml         the world file (docs: /work/shared/spec/world-and-runtime.md)
  house.png, house_truth.png  previews of the two maps (one pixel per cell)

Everything is written in metres in the map frame: x east, y north, origin at the lower-left
(south-west) corner of the map. All wall and furniture edges lie on the 0.05 m cell grid.

    python3 generate_world.py
"""

import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

# ---------------------------------------------------------------------------------------------
# Map geometry
# ---------------------------------------------------------------------------------------------
RESOLUTION = 0.05
WIDTH_M, HEIGHT_M = 12.0, 8.0
FREE, OCCUPIED, UNKNOWN = 254, 0, 205  # map_saver's gray values

# Where the robot starts (the living room, facing east through the wide kitchen doorway).
START = {"x": 3.0, "y": 2.0, "yaw": 0}
START_MAP_RANGE = 3.5   # metres the start map's LiDAR scan covers (the simulated LiDAR: 4.0)
LIDAR_RANGE = 4.0
FOOTPRINT_MARGIN = 0.05

# Rooms (inner floor area) for documentation and checks: name -> (x0, y0, x1, y1).
ROOMS = {
    "living_room": (0.15, 0.15, 6.00, 4.40),
    "kitchen":     (6.10, 0.15, 11.85, 4.40),
    "hallway":     (0.15, 4.55, 4.50, 7.85),
    "bedroom":     (4.60, 4.55, 11.85, 7.85),
}

# Doorways: name -> (x0, y0, x1, y1) of the gap cut into a wall.
DOORWAYS = {
    "living_kitchen": (6.00, 1.55, 6.10, 2.45),   # 0.90 m wide: comfortable
    "living_hallway": (2.00, 4.40, 2.80, 4.55),   # 0.80 m wide
    "hallway_bedroom": (4.50, 5.95, 4.60, 6.50),  # 0.55 m wide: needs the right heading
}

# Walls: (x0, y0, x1, y1). Outer walls 0.15 m, interior walls 0.15 m (east-west) and 0.10 m.
WALLS = [
    (0.00, 0.00, 12.00, 0.15),   # south outer wall
    (0.00, 7.85, 12.00, 8.00),   # north outer wall
    (0.00, 0.00, 0.15, 8.00),    # west outer wall
    (11.85, 0.00, 12.00, 8.00),  # east outer wall
    (0.15, 4.40, 11.85, 4.55),   # living room + kitchen | hallway + bedroom
    (6.00, 0.15, 6.10, 4.40),    # living room | kitchen
    (4.50, 4.55, 4.60, 7.85),    # hallway | bedroom
]

# Furniture drawn into the map and listed as objects: name -> (cx, cy, sx, sy, height).
FURNITURE = [
    # living room
    ("sofa",          0.60, 2.20, 0.90, 2.00, 0.85),
    ("coffee_table",  2.00, 2.20, 0.50, 0.50, 0.45),
    ("bookshelf",     4.40, 4.225, 1.20, 0.35, 1.80),
    # kitchen
    ("kitchen_table", 9.20, 2.60, 1.20, 0.80, 0.75),
    ("counter",      10.175, 0.45, 3.35, 0.60, 0.90),
    ("fridge",       11.50, 4.05, 0.70, 0.70, 1.80),
    # hallway
    ("shoe_cabinet",  0.35, 6.60, 0.40, 1.20, 1.00),
    # bedroom
    ("wardrobe",      5.90, 4.85, 1.80, 0.60, 2.00),
    ("bed",           8.80, 6.85, 1.60, 2.00, 0.55),
    ("nightstand",    9.925, 7.65, 0.45, 0.40, 0.55),
    ("desk",         11.55, 5.80, 0.60, 1.20, 0.75),
]

# In the truth map only: a moving box in the kitchen that the start map does not show (it is
# beyond the start scan's range). It stands on the straight line east of the start pose, so
# `forward 5;` from the start runs into it. Not an object: detection never reported it.
HIDDEN = [
    ("box", 7.50, 2.00, 0.40, 0.50, 0.40),
]

# Small objects: (name, x, y, z, sx, sy, sz, visible, resting on). z is the bottom of the box.
ITEMS = [
    ("bottle", 8.70, 2.60, 0.75, 0.07, 0.07, 0.25, True, "kitchen_table"),
    ("cup",    9.10, 2.28, 0.75, 0.075, 0.075, 0.095, True, "kitchen_table"),
    ("remote", 9.925, 7.525, 0.55, 0.05, 0.15, 0.02, False, "nightstand"),
]

# ---------------------------------------------------------------------------------------------
# Robot geometry (see robot.urdf)
# ---------------------------------------------------------------------------------------------
BASE_SIZE = (0.45, 0.35, 0.30)          # x (length), y (width), z (height) of the base box
ARM_MOUNT = (0.12, 0.0, 0.30)           # arm_base_link in base_link (on top of the base)
GRIPPER_MAX = 0.08


def cells(v):
    """Metres on the grid -> a cell index (edges must lie on the 0.05 m grid)."""
    c = v / RESOLUTION
    n = int(round(c))
    if abs(c - n) > 1e-6:
        raise ValueError(f"{v} m is not on the {RESOLUTION} m grid")
    return n


W, H = cells(WIDTH_M), cells(HEIGHT_M)


def box_rect(cx, cy, sx, sy):
    return (cx - sx / 2, cy - sy / 2, cx + sx / 2, cy + sy / 2)


class Grid:
    def __init__(self, value):
        self.v = bytearray([value]) * (W * H)

    def get(self, i, j):
        return self.v[j * W + i]

    def set(self, i, j, value):
        self.v[j * W + i] = value

    def fill(self, rect, value):
        x0, y0, x1, y1 = (cells(c) for c in rect)
        for j in range(max(0, y0), min(H, y1)):
            for i in range(max(0, x0), min(W, x1)):
                self.set(i, j, value)

    def count(self, rect, value):
        x0, y0, x1, y1 = (cells(c) for c in rect)
        return sum(1 for j in range(y0, y1) for i in range(x0, x1) if self.get(i, j) == value)

    def pgm(self):
        header = (f"P5\n# CREATOR: rcl examples/world/generate_world.py {RESOLUTION:.3f} m/pix\n"
                  f"{W} {H}\n255\n").encode()
        # PGM rows run top (north) to bottom; cell row 0 is the south edge of the map.
        rows = [bytes(self.v[j * W:(j + 1) * W]) for j in range(H - 1, -1, -1)]
        return header + b"".join(rows)


def build_truth():
    g = Grid(FREE)
    for wall in WALLS:
        g.fill(wall, OCCUPIED)
    for door in DOORWAYS.values():
        g.fill(door, FREE)
    for name, cx, cy, sx, sy, _h in FURNITURE + HIDDEN:
        g.fill(box_rect(cx, cy, sx, sy), OCCUPIED)
    return g


def bresenham(x0, y0, x1, y1):
    dx, dy = abs(x1 - x0), -abs(y1 - y0)
    sx = 1 if x0 < x1 else -1
    sy = 1 if y0 < y1 else -1
    err = dx + dy
    x, y = x0, y0
    while True:
        yield x, y
        if x == x1 and y == y1:
            return
        e2 = 2 * err
        if e2 >= dy:
            err += dy
            x += sx
        if e2 <= dx:
            err += dx
            y += sy


def scan(truth, x, y, range_m):
    """A 360-degree LiDAR scan on the truth map: the cells each beam sees up to its first hit.

    Integer-only (Bresenham beams to the border of a square three times the range), so the
    result does not depend on the platform's floating point.
    """
    cx, cy = int(x / RESOLUTION), int(y / RESOLUTION)
    r = int(round(range_m / RESOLUTION))
    seen = bytearray(W * H)
    q = 3 * r
    targets = []
    for t in range(-q, q):
        targets += [(cx + t, cy - q), (cx + q, cy + t), (cx - t, cy + q), (cx - q, cy - t)]
    for tx, ty in targets:
        for i, j in bresenham(cx, cy, tx, ty):
            if not (0 <= i < W and 0 <= j < H):
                break
            if (i - cx) ** 2 + (j - cy) ** 2 > r * r:
                break
            seen[j * W + i] = 1
            if truth.get(i, j) == OCCUPIED:
                break
    return seen


def build_start_map(truth):
    seen = scan(truth, START["x"], START["y"], START_MAP_RANGE)
    g = Grid(UNKNOWN)
    for k in range(W * H):
        if seen[k]:
            g.v[k] = truth.v[k]
    return g


def map_yaml(image):
    return (f"image: {image}\n"
            f"resolution: {RESOLUTION}\n"
            "origin: [0.0, 0.0, 0.0]\n"
            "negate: 0\n"
            "occupied_thresh: 0.65\n"
            "free_thresh: 0.196\n"
            "mode: trinary\n")


def num(v):
    s = f"{v:.4f}".rstrip("0")
    return s + "0" if s.endswith(".") else s


# ---------------------------------------------------------------------------------------------
# URDF
# ---------------------------------------------------------------------------------------------
def v3(a, b, c):
    return f"{num(a)} {num(b)} {num(c)}"


def inertia_box(m, sx, sy, sz):
    return (m * (sy * sy + sz * sz) / 12, m * (sx * sx + sz * sz) / 12, m * (sx * sx + sy * sy) / 12)


def inertia_cyl(m, r, h):
    side = m * (3 * r * r + h * h) / 12
    return (side, side, m * r * r / 2)


def inertial(m, xyz, diag, rpy=(0, 0, 0)):
    ixx, iyy, izz = (f"{d:.6f}" for d in diag)
    return (f'    <inertial>\n'
            f'      <origin xyz="{v3(*xyz)}" rpy="{v3(*rpy)}"/>\n'
            f'      <mass value="{num(m)}"/>\n'
            f'      <inertia ixx="{ixx}" ixy="0" ixz="0" iyy="{iyy}" iyz="0" izz="{izz}"/>\n'
            f'    </inertial>\n')


def geometry(shape):
    kind = shape[0]
    if kind == "box":
        return f'<box size="{v3(*shape[1:])}"/>'
    return f'<cylinder radius="{num(shape[1])}" length="{num(shape[2])}"/>'


def shape_blocks(shape, xyz, rpy, material, collision):
    g = geometry(shape)
    out = (f'    <visual>\n'
           f'      <origin xyz="{v3(*xyz)}" rpy="{v3(*rpy)}"/>\n'
           f'      <geometry>{g}</geometry>\n'
           f'      <material name="{material}"/>\n'
           f'    </visual>\n')
    if collision:
        out += (f'    <collision>\n'
                f'      <origin xyz="{v3(*xyz)}" rpy="{v3(*rpy)}"/>\n'
                f'      <geometry>{g}</geometry>\n'
                f'    </collision>\n')
    return out


def link(name, mass=None, shape=None, xyz=(0, 0, 0), rpy=(0, 0, 0), material="grey",
         collision=True):
    if mass is None:
        return f'  <link name="{name}"/>\n'
    if shape[0] == "box":
        diag = inertia_box(mass, *shape[1:])
    else:
        diag = inertia_cyl(mass, shape[1], shape[2])
    return (f'  <link name="{name}">\n' + inertial(mass, xyz, diag, rpy) +
            shape_blocks(shape, xyz, rpy, material, collision) + '  </link>\n')


def joint(name, kind, parent, child, xyz, rpy=(0, 0, 0), axis=None, limit=None):
    out = (f'  <joint name="{name}" type="{kind}">\n'
           f'    <parent link="{parent}"/>\n'
           f'    <child link="{child}"/>\n'
           f'    <origin xyz="{v3(*xyz)}" rpy="{v3(*rpy)}"/>\n')
    if axis:
        out += f'    <axis xyz="{v3(*axis)}"/>\n'
    if limit:
        lo, hi, effort, velocity = limit
        out += (f'    <limit lower="{num(lo)}" upper="{num(hi)}" effort="{num(effort)}" '
                f'velocity="{num(velocity)}"/>\n')
    return out + '  </joint>\n'


# Arm: (joint, child link, joint origin z in the parent, axis, (lower, upper, effort, velocity),
#       link shape, link mass). All arm links point up (+z) at the zero configuration.
ARM = [
    ("shoulder_pan_joint", "shoulder_link", 0.05, (0, 0, 1), (-2.967, 2.967, 40, 1.5),
     ("cylinder", 0.05, 0.09), 1.2),
    ("shoulder_lift_joint", "upper_arm_link", 0.09, (0, 1, 0), (-2.0, 2.0, 60, 1.2),
     ("cylinder", 0.04, 0.32), 1.5),
    ("elbow_joint", "forearm_link", 0.32, (0, 1, 0), (-2.6, 2.6, 40, 1.5),
     ("cylinder", 0.035, 0.30), 1.0),
    ("wrist_pitch_joint", "wrist_link", 0.30, (0, 1, 0), (-2.0, 2.0, 15, 2.0),
     ("cylinder", 0.035, 0.05), 0.4),
    ("wrist_roll_joint", "gripper_link", 0.05, (0, 0, 1), (-2.967, 2.967, 8, 2.5),
     ("box", 0.06, 0.14, 0.04), 0.5),
]
TCP_OFFSET = 0.11  # tcp_link above gripper_link: between the finger pads


def build_urdf():
    bx, by, bz = BASE_SIZE
    half_pi = round(math.pi / 2, 4)
    out = ['<?xml version="1.0"?>\n',
           '<!-- rcl example robot: a household mobile manipulator. Written by\n'
           '     generate_world.py; edit that script, not this file.\n'
           '     base_link: on the floor at the centre of rotation, x forward, z up.\n'
           '     Footprint: the base_link collision box, 0.45 m x 0.35 m, 0.30 m high.\n'
           '     Arm: 5 revolute joints from arm_base_link to tcp_link, reach 0.78 m from the\n'
           '     shoulder_lift_joint axis (0.44 m above the floor).\n'
           '     Gripper: finger_joint (prismatic, 0.0-0.08 m) is the jaw opening; the left jaw\n'
           '     slides, the right jaw is fixed, so at 0.08 m the jaws are centred on tcp_link. -->\n',
           '<robot name="rcl_household_manipulator">\n',
           '  <material name="grey"><color rgba="0.55 0.55 0.58 1"/></material>\n',
           '  <material name="dark"><color rgba="0.15 0.15 0.17 1"/></material>\n',
           '  <material name="orange"><color rgba="0.95 0.5 0.1 1"/></material>\n',
           '  <material name="white"><color rgba="0.92 0.92 0.92 1"/></material>\n']
    # Base.
    out.append(link("base_link", 20.0, ("box", bx, by, bz), (0, 0, bz / 2), material="white"))
    for side, y in (("left", 0.145), ("right", -0.145)):
        out.append(link(f"{side}_wheel_link", 0.8, ("cylinder", 0.08, 0.04), (0, 0, 0),
                        (half_pi, 0, 0), material="dark", collision=False))
        out.append(joint(f"{side}_wheel_joint", "continuous", "base_link", f"{side}_wheel_link",
                         (0, y, 0.08), axis=(0, 1, 0)))
    out.append(link("laser_link", 0.2, ("cylinder", 0.035, 0.04), (0, 0, 0), material="dark",
                    collision=False))
    out.append(joint("laser_joint", "fixed", "base_link", "laser_link", (0.185, 0, 0.24)))
    out.append(link("mast_link", 1.0, ("cylinder", 0.03, 0.90), (0, 0, 0.45)))
    out.append(joint("mast_joint", "fixed", "base_link", "mast_link", (-0.15, 0, bz)))
    out.append(link("camera_link", 0.15, ("box", 0.04, 0.12, 0.03), (0, 0, 0), material="dark",
                    collision=False))
    out.append(joint("camera_joint", "fixed", "mast_link", "camera_link", (0.04, 0, 0.92),
                     (0, 0.6, 0)))
    # Arm.
    out.append(link("arm_base_link", 1.0, ("cylinder", 0.06, 0.05), (0, 0, 0.025),
                    material="dark"))
    out.append(joint("arm_mount_joint", "fixed", "base_link", "arm_base_link", ARM_MOUNT))
    parent = "arm_base_link"
    for jname, child, z, axis, limit, shape, mass in ARM:
        length = shape[3] if shape[0] == "box" else shape[2]
        out.append(link(child, mass, shape, (0, 0, length / 2), material="orange"))
        out.append(joint(jname, "revolute", parent, child, (0, 0, z), axis=axis, limit=limit))
        parent = child
    out.append(link("tcp_link"))
    out.append(joint("tcp_joint", "fixed", "gripper_link", "tcp_link", (0, 0, TCP_OFFSET)))
    # Gripper jaws: inner faces at y = -0.04 (fixed) and y = -0.04 + opening (sliding).
    finger = ("box", 0.02, 0.015, 0.08)
    out.append(link("right_finger_link", 0.05, finger, (0, -0.0075, 0.04), material="dark"))
    out.append(joint("right_finger_joint", "fixed", "gripper_link", "right_finger_link",
                     (0, -GRIPPER_MAX / 2, 0.04)))
    out.append(link("left_finger_link", 0.05, finger, (0, 0.0075, 0.04), material="dark"))
    out.append(joint("finger_joint", "prismatic", "gripper_link", "left_finger_link",
                     (0, -GRIPPER_MAX / 2, 0.04), axis=(0, 1, 0),
                     limit=(0.0, GRIPPER_MAX, 40, 0.05)))
    out.append('</robot>\n')
    return "".join(out)


# ---------------------------------------------------------------------------------------------
# World file
# ---------------------------------------------------------------------------------------------
def build_world():
    lines = [
        "# rcl example world: a four-room flat (living room, kitchen, hallway, bedroom).",
        "# Written by generate_world.py; edit that script, not this file. See README.md.",
        "# No octomap yet: arm checks cover reach, IK and joint limits only.",
        "map: house.yaml",
        "truth: house_truth.yaml",
        "robot:",
        "  urdf: robot.urdf",
        "  base_link: base_link",
        "  arm: {root: arm_base_link, tip: tcp_link}",
        "  gripper_joint: finger_joint",
        f"  footprint_margin: {num(FOOTPRINT_MARGIN)}",
        f"  lidar_range: {num(LIDAR_RANGE)}",
        f"start: {{x: {num(START['x'])}, y: {num(START['y'])}, yaw: {START['yaw']}}}",
        "objects:",
    ]
    for name, x, y, z, sx, sy, sz, visible, _on in ITEMS:
        extra = "" if visible else ", visible: false"
        lines.append(f"  - {{name: {name}, x: {num(x)}, y: {num(y)}, z: {num(z)}, "
                     f"size: [{num(sx)}, {num(sy)}, {num(sz)}]{extra}}}")
    for name, cx, cy, sx, sy, h in FURNITURE:
        lines.append(f"  - {{name: {name}, x: {num(cx)}, y: {num(cy)}, z: 0.0, "
                     f"size: [{num(sx)}, {num(sy)}, {num(h)}]}}")
    lines.append('user_inputs: ["bring me the bottle"]')
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------------------------
# Self-checks: the claims README.md makes about this world
# ---------------------------------------------------------------------------------------------
def footprint_rect(x, y, yaw_deg, margin):
    """Axis-aligned footprint for yaw 0/90/180/270 (enough for the checks below)."""
    lx, ly = BASE_SIZE[0] / 2 + margin, BASE_SIZE[1] / 2 + margin
    if yaw_deg % 180 == 90:
        lx, ly = ly, lx
    return (x - lx, y - ly, x + lx, y + ly)


def cells_overlapping(rect):
    x0, y0, x1, y1 = rect
    i0, j0 = int(math.floor(x0 / RESOLUTION)), int(math.floor(y0 / RESOLUTION))
    i1, j1 = int(math.ceil(x1 / RESOLUTION)), int(math.ceil(y1 / RESOLUTION))
    return [(i, j) for j in range(j0, j1) for i in range(i0, i1)]


def check(truth, start_map):
    def require(ok, what):
        if not ok:
            raise SystemExit(f"generate_world.py: self-check failed: {what}")

    fp = footprint_rect(START["x"], START["y"], START["yaw"], FOOTPRINT_MARGIN)
    require(all(start_map.get(i, j) == FREE for i, j in cells_overlapping(fp)),
            "the start footprint is known free in the start map")
    for name, cx, cy, sx, sy, _h in HIDDEN:
        rect = box_rect(cx, cy, sx, sy)
        n = (cells(rect[2]) - cells(rect[0])) * (cells(rect[3]) - cells(rect[1]))
        require(start_map.count(rect, UNKNOWN) == n, f"{name} is unknown in the start map")
        require(truth.count(rect, OCCUPIED) == n, f"{name} is occupied in the truth map")
        require(rect[1] < fp[3] and rect[3] > fp[1], f"{name} lies on the straight drive east")
        seen = scan(truth, START["x"], START["y"], LIDAR_RANGE)
        x0, y0, x1, y1 = (cells(c) for c in rect)
        require(not any(seen[j * W + i] for j in range(y0, y1) for i in range(x0, x1)),
                f"{name} is beyond the simulated LiDAR's reach from the start")
    circum = math.hypot(BASE_SIZE[0], BASE_SIZE[1])
    narrow = DOORWAYS["hallway_bedroom"]
    width = narrow[3] - narrow[1]
    require(BASE_SIZE[1] + 2 * FOOTPRINT_MARGIN < width < circum,
            "the narrow door is wider than the robot but narrower than its circumscribed circle")
    furniture = {f[0]: f for f in FURNITURE}
    for name, x, y, z, sx, sy, sz, _vis, on in ITEMS:
        _n, cx, cy, fsx, fsy, fh = furniture[on]
        r = box_rect(cx, cy, fsx, fsy)
        eps = 1e-9
        require(r[0] - eps <= x - sx / 2 and x + sx / 2 <= r[2] + eps
                and r[1] - eps <= y - sy / 2 and y + sy / 2 <= r[3] + eps
                and abs(z - fh) < eps, f"{name} stands on the {on}")
    require(start_map.count(box_rect(*furniture["kitchen_table"][1:5]), UNKNOWN) > 0,
            "the kitchen table is not fully known at start")
    cx, cy = START["x"], START["y"]
    require(math.hypot(furniture["coffee_table"][1] - cx, furniture["coffee_table"][2] - cy)
            < START_MAP_RANGE, "the coffee table is seen at start")


def write(name, data):
    path = os.path.join(HERE, name)
    mode = "wb" if isinstance(data, bytes) else "w"
    kwargs = {} if isinstance(data, bytes) else {"encoding": "utf-8", "newline": "\n"}
    with open(path, mode, **kwargs) as f:
        f.write(data)
    size = len(data) if isinstance(data, bytes) else len(data.encode())
    print(f"wrote {name} ({size} bytes)")


def main():
    truth = build_truth()
    start_map = build_start_map(truth)
    check(truth, start_map)
    write("house_truth.pgm", truth.pgm())
    write("house_truth.yaml", map_yaml("house_truth.pgm"))
    write("house.pgm", start_map.pgm())
    write("house.yaml", map_yaml("house.pgm"))
    write("robot.urdf", build_urdf())
    write("rcl-world.yaml", build_world())

    sys.dont_write_bytecode = True
    sys.path.insert(0, HERE)
    import render_preview  # noqa: E402  (next to this script)
    for stem in ("house_truth", "house"):
        render_preview.pgm_to_png(os.path.join(HERE, stem + ".pgm"),
                                  os.path.join(HERE, stem + ".png"))
        print(f"wrote {stem}.png ({os.path.getsize(os.path.join(HERE, stem + '.png'))} bytes)")
    known = sum(1 for v in start_map.v if v != UNKNOWN)
    print(f"map {W} x {H} cells at {RESOLUTION} m; start map knows {known} of {W * H} cells "
          f"({100 * known // (W * H)}%)")


if __name__ == "__main__":
    main()
