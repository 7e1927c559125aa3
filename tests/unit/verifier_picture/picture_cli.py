#!/usr/bin/env python3
"""rclc verify --svg on the example world: every example program's picture parses as XML and
holds what its verify JSON says (map, paths, exploration targets, failure point, legend).

Usage: picture_cli.py RCLC EXAMPLES_DIR
"""
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

RCLC, EXAMPLES = sys.argv[1], sys.argv[2]
WORLD = os.path.join(EXAMPLES, "world", "rcl-world.yaml")
NS = {"svg": "http://www.w3.org/2000/svg"}
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def by_id(root, ident):
    return root.find(f".//*[@id='{ident}']")


def classes(element):
    return (element.get("class") or "").split()


RSVG = shutil.which("rsvg-convert")
if RSVG is None:
    print("FAIL: rsvg-convert is missing (librsvg2-bin, .ci/install-deps.sh)")
    sys.exit(1)
seen = {"error": 0, "explore": 0, "paths": 0}
out_dir = tempfile.mkdtemp()
HERE = os.path.dirname(os.path.abspath(__file__))
PROGRAMS = sorted(glob.glob(os.path.join(EXAMPLES, "programs", "*.rcl"))) + \
    sorted(glob.glob(os.path.join(HERE, "programs", "*.rcl")))
for program in PROGRAMS:
    name = os.path.basename(program)
    svg_path = os.path.join(out_dir, name + ".svg")
    proc = subprocess.run([RCLC, "verify", program, "--world", WORLD, "--format", "json",
                           "--svg", svg_path], capture_output=True, text=True)
    check(proc.returncode in (0, 1), f"{name}: exit {proc.returncode}: {proc.stderr}")
    verify = json.loads(proc.stdout)
    try:
        root = ET.parse(svg_path).getroot()
    except ET.ParseError as e:
        check(False, f"{name}: the SVG parses as XML: {e}")
        continue
    check(root.tag == "{http://www.w3.org/2000/svg}svg", f"{name}: root is <svg>")
    size = os.path.getsize(svg_path)
    print(f"{name}: {verify['status']}, {size} bytes")
    check(size < 1 << 20, f"{name}: under 1 MB")

    # The map: unknown background, free and occupied runs.
    check(by_id(root, "map") is not None, f"{name}: map group")
    for part in ("map-free", "map-occupied"):
        el = by_id(root, part)
        check(el is not None and el.get("d", "").startswith("M"), f"{name}: {part} has runs")
    legend = by_id(root, "legend")
    entries = legend.findall("svg:g", NS) if legend is not None else []
    check(len(entries) >= 10, f"{name}: legend has its entries ({len(entries)})")
    texts = " ".join("".join(t.itertext()) for t in root.iter("{http://www.w3.org/2000/svg}text"))
    for words in ("free", "occupied", "unknown", "exploration target", "failing instruction"):
        check(words in texts, f"{name}: legend mentions {words!r}")
    check(by_id(root, "start") is not None, f"{name}: start pose")

    # Paths: one polyline per verified motion.
    paths = [p for p in root.iter("{http://www.w3.org/2000/svg}polyline") if "path" in classes(p)]
    seen["paths"] += bool(paths)
    for p in paths:
        check(len(p.get("points", "").split()) >= 2, f"{name}: a path has two points or more")

    # Exploration targets: one marker per entry of "explore".
    targets = [p for p in root.iter("{http://www.w3.org/2000/svg}polygon")
               if "explore-target" in classes(p)]
    check(len(targets) == len(verify["explore"]),
          f"{name}: {len(targets)} explore markers for {len(verify['explore'])} targets")
    for marker, target in zip(targets, verify["explore"]):
        check(marker.get("data-line") == str(target["line"]), f"{name}: explore marker line")
    seen["explore"] += bool(targets)

    # The failing instruction: marked at the line of the first runtime error.
    failure = [g for g in root.iter("{http://www.w3.org/2000/svg}g") if "failure-point" in classes(g)]
    runtime_errors = [d for d in verify["diagnostics"]
                      if d["phase"] == "runtime" and d["severity"] == "error"]
    if verify["status"] == "error" and runtime_errors:
        seen["error"] += 1
        check(len(failure) == 1 and failure[0].get("data-line") == str(runtime_errors[0]["line"]),
              f"{name}: failure point at line {runtime_errors[0]['line']}")
    else:
        check(not failure, f"{name}: no failure point")

    # It renders: rsvg-convert (librsvg, as image viewers use) turns it into a PNG.
    png = svg_path + ".png"
    render = subprocess.run([RSVG, svg_path, "-o", png], capture_output=True, text=True)
    check(render.returncode == 0 and render.stderr == "", f"{name}: renders: {render.stderr}")
    if render.returncode == 0:
        with open(png, "rb") as f:
            head = f.read(24)
        width = int.from_bytes(head[16:20], "big")
        check(head[:8] == b"\x89PNG\r\n\x1a\n" and width > 500, f"{name}: a PNG {width} px wide")

    # Deterministic: the same run gives the same bytes.
    again = svg_path + ".again"
    subprocess.run([RCLC, "verify", program, "--world", WORLD, "--svg", again],
                   capture_output=True)
    with open(svg_path, "rb") as a, open(again, "rb") as b:
        check(a.read() == b.read(), f"{name}: deterministic")

check(seen["paths"] > 0, "some example draws a path")
check(seen["explore"] > 0, "some example explores")
check(seen["error"] > 0, "some example fails with a runtime error")

# An unwritable picture file is an I/O error (exit 2), named in the message.
proc = subprocess.run([RCLC, "verify", os.path.join(EXAMPLES, "programs", "fetch_bottle.rcl"),
                       "--world", WORLD, "--svg", "/nonexistent-dir/x.svg"],
                      capture_output=True, text=True)
check(proc.returncode == 2 and "/nonexistent-dir/x.svg" in proc.stderr,
      f"unwritable --svg: exit 2 ({proc.returncode}, {proc.stderr!r})")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
