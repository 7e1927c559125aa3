#!/usr/bin/env python3
"""Writes the moved-furniture example world (README.md): one room whose start map, yesterday's
SLAM map, is complete and right but for one thing: the armchair now stands in the middle of the
room, where that map shows free floor. Only the truth map (the simulator's) has it there.

Standard library only, deterministic: `python3 generate_world.py` rewrites
room.pgm, room.yaml, room_truth.pgm, room_truth.yaml and world.yaml beside it."""
import os

RESOLUTION = 0.05
WIDTH_M, HEIGHT_M = 10.0, 5.0
FREE, OCCUPIED = 254, 0

WALL = 0.1  # the outer walls' thickness
# Furniture both maps know: (name, centre x, centre y, size x, size y, height).
FURNITURE = [
    ("sofa", 2.0, 4.5, 1.8, 0.8, 0.85),
    ("table", 8.0, 0.6, 1.2, 0.8, 0.75),
]
# Moved since the start map was made: in the truth map only, where that map shows free floor,
# 4.65 m ahead of the start, beyond the LiDAR's 3 m there.
MOVED = [("armchair", 6.0, 2.5, 0.7, 0.7, 0.9)]
START = {"x": 1.0, "y": 2.5, "yaw": 0}
LIDAR_RANGE = 3.0

W, H = round(WIDTH_M / RESOLUTION), round(HEIGHT_M / RESOLUTION)


def cells(v):
    c = v / RESOLUTION
    n = int(round(c))
    if abs(c - n) > 1e-6:
        raise ValueError(f"{v} m is not on the {RESOLUTION} m grid")
    return n


def grid(boxes):
    g = bytearray([FREE]) * (W * H)

    def fill(x0, y0, x1, y1):
        for j in range(cells(y0), cells(y1)):
            for i in range(cells(x0), cells(x1)):
                g[j * W + i] = OCCUPIED

    fill(0, 0, WIDTH_M, WALL)
    fill(0, HEIGHT_M - WALL, WIDTH_M, HEIGHT_M)
    fill(0, 0, WALL, HEIGHT_M)
    fill(WIDTH_M - WALL, 0, WIDTH_M, HEIGHT_M)
    for _name, cx, cy, sx, sy, _h in boxes:
        fill(cx - sx / 2, cy - sy / 2, cx + sx / 2, cy + sy / 2)
    return g


def pgm(g):
    header = f"P5\n# CREATOR: rcl examples/moved-furniture/generate_world.py\n{W} {H}\n255\n"
    rows = [bytes(g[j * W:(j + 1) * W]) for j in range(H - 1, -1, -1)]  # north row first
    return header.encode() + b"".join(rows)


def map_yaml(image):
    return (f"image: {image}\nresolution: {RESOLUTION}\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n")


def world_yaml():
    objects = "".join(
        f"  - {{name: {n}, x: {cx}, y: {cy}, z: 0.0, size: [{sx}, {sy}, {h}]}}\n"
        for n, cx, cy, sx, sy, h in FURNITURE)
    return ("# rcl example world: furniture moved since the start map was made (README.md).\n"
            "# Written by generate_world.py; edit that script, not this file.\n"
            "map: room.yaml\n"
            "truth: room_truth.yaml\n"
            "robot:\n"
            "  urdf: ../world/robot.urdf\n"
            "  base_link: base_link\n"
            "  arm: {root: arm_base_link, tip: tcp_link}\n"
            "  gripper_joint: finger_joint\n"
            "  footprint_margin: 0.05\n"
            f"  lidar_range: {LIDAR_RANGE}\n"
            f"start: {{x: {START['x']}, y: {START['y']}, yaw: {START['yaw']}}}\n"
            "objects:\n" + objects)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    files = {
        "room.pgm": pgm(grid(FURNITURE)),
        "room.yaml": map_yaml("room.pgm").encode(),
        "room_truth.pgm": pgm(grid(FURNITURE + MOVED)),
        "room_truth.yaml": map_yaml("room_truth.pgm").encode(),
        "world.yaml": world_yaml().encode(),
    }
    for name, content in files.items():
        with open(os.path.join(here, name), "wb") as f:
            f.write(content)


if __name__ == "__main__":
    main()
