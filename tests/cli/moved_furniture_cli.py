#!/usr/bin/env python3
"""The changed-environment example (examples/moved-furniture, issue 15): the armchair stands
where the robot's start map shows free floor. `rclc run` must stop the motion short of it, say
so, verify again on the updated map and then complete (goto plans around it) or report (a
straight drive into it is refused), never collide; `rclc eval` counts the stops apart from
failures and collisions. Run: moved_furniture_cli.py RCLC SOURCE_DIR"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

FAILURES = []

# The armchair of examples/moved-furniture/generate_world.py: centre (6.0, 2.5), 0.7 x 0.7 m.
CHAIR = (5.65, 2.15, 6.35, 2.85)
HALF_LENGTH = 0.45 / 2 + 0.05  # the example robot's base, half its length, plus the margin


def expect(ok, what, run=None):
    if not ok:
        detail = "" if run is None else (f"\n  exit {run.returncode}\n  stdout: {run.stdout[:2000]!r}"
                                         f"\n  stderr: {run.stderr[:600]!r}")
        FAILURES.append(what + detail)


def rclc(*args):
    return subprocess.run([RCLC, *args], capture_output=True, text=True, timeout=600)


def run_json(program, world):
    r = rclc("run", program, "--world", world, "--format", "json")
    try:
        return r, json.loads(r.stdout)
    except json.JSONDecodeError as e:
        expect(False, f"run --format json prints JSON: {e}", r)
        return r, None


def check_stops(doc, r, motion, line):
    """Every round but the last stopped at `line`'s motion, short of the armchair; the first
    from the start, before it; each next round verified again from that command."""
    rounds = doc["rounds"]
    expect(doc["collisions"] == 0, "never a collision", r)
    expect(doc["environmentChanges"] >= 1
           and doc["environmentChanges"] == len(rounds) - 1, "a stop in every round but the last",
           r)
    expect(rounds[-1]["environmentChanged"] is None, "the last round ran to its end", r)
    x0, y0, x1, y1 = CHAIR
    for i, rd in enumerate(rounds[:-1]):
        stop = rd["environmentChanged"]
        expect(stop is not None, f"round {i + 1}'s motion stopped", r)
        if stop is None:
            return
        expect(stop["line"] == line and stop["column"] == 1 and stop["exploring"] is False,
               f"the stop names the command on line {line}", r)
        obstacle = stop["obstacle"]
        expect(x0 <= obstacle["x"] <= x1 and y0 <= obstacle["y"] <= y1,
               f"the obstacle is the armchair: {obstacle}", r)
        expect(stop["cellsSeen"] > 0, "the stop's scan updated the map", r)
        expect(re.fullmatch(r"environment changed at line " + str(line) + r" \(round " +
                            str(i + 1) + r"\): `" + re.escape(motion) +
                            r"` stopped after \d+\.\d\d m, an obstacle the map showed as free "
                            r"at \(\d+\.\d\d, \d+\.\d\d\); re-verifying on the updated map",
                            stop["message"]) is not None, f"the message: {stop['message']!r}", r)
        after = rounds[i + 1]["verified"]
        expect(after[:1] == [line] or not after, f"round {i + 2} verifies again from line {line}",
               r)
    first = rounds[0]["environmentChanged"]
    if first is not None:
        stopped = first["stoppedAt"]
        expect(stopped["x"] + HALF_LENGTH < x0 and stopped["x"] > 4.0,
               f"the robot stopped short of the armchair, not long before it: {stopped}", r)
        expect(abs(first["driven"] - (stopped["x"] - 1.0)) < 0.05,
               f"driven is how far it came from the start: {first}", r)


def main():
    examples = os.path.join(SOURCE, "examples", "moved-furniture")
    world = os.path.join(examples, "world.yaml")
    around = os.path.join(examples, "cross_the_room.rcl")
    straight = os.path.join(examples, "straight_ahead.rcl")

    # goto: stops, plans again around the armchair, completes.
    r, doc = run_json(around, world)
    if doc:
        expect(r.returncode == 0 and doc["status"] == "complete", "goto completes around it", r)
        check_stops(doc, r, "goto 9.0, 2.5, 0", 6)
        robot = doc["robot"]
        expect(abs(robot["x"] - 9.0) < 1e-3 and abs(robot["y"] - 2.5) < 1e-3,
               f"the robot arrives: {robot}", r)
        expect(doc["rounds"][-1]["said"] == ["I am at the far end of the room."],
               "and says so", r)

    # forward: stops, the drive verified again from there is refused with R001.
    r, doc = run_json(straight, world)
    if doc:
        expect(r.returncode == 1 and doc["status"] == "error", "forward into it is reported", r)
        expect(len(doc["rounds"]) == 2, "one stop, then the refusal", r)
        check_stops(doc, r, "forward 7", 6)
        codes = [(d["code"], d["line"]) for d in doc["diagnostics"]]
        expect(codes == [("R001", 6)], f"the re-verified drive is R001 on line 6: {codes}", r)
        expect(doc["rounds"][-1]["said"] == [], "nothing after the refused drive ran", r)

    # A person sees the stop and the count.
    r = rclc("run", straight, "--world", world)
    expect(r.returncode == 1, "human run exits 1 (an error, not a soundness bug)", r)
    expect("  environment changed at line 6 (round 1): `forward 7` stopped after " in r.stdout
           and "stops for a changed environment: 1\n" in r.stdout
           and "collisions on the truth map: 0\n" in r.stdout, "human output", r)

    # The same program where nothing moved: no stop, one round.
    with tempfile.TemporaryDirectory() as tmp:
        for name in os.listdir(examples):
            shutil.copy(os.path.join(examples, name), tmp)
        text = open(os.path.join(tmp, "world.yaml")).read()
        text = text.replace("truth: room_truth.yaml", "truth: room.yaml")
        text = text.replace("../world/robot.urdf", os.path.join(SOURCE, "examples", "world",
                                                                "robot.urdf"))
        unchanged = os.path.join(tmp, "unchanged.yaml")
        open(unchanged, "w").write(text)
        r, doc = run_json(os.path.join(tmp, "cross_the_room.rcl"), unchanged)
        if doc:
            expect(doc["status"] == "complete" and doc["environmentChanges"] == 0
                   and len(doc["rounds"]) == 1 and doc["rounds"][0]["environmentChanged"] is None,
                   "an unchanged room: no stop, one round", r)

    # eval: the stops are their own column, neither failures nor collisions.
    r = rclc("eval", examples, "--world", world, "--format", "json")
    try:
        table = json.loads(r.stdout)
        total = table["total"]
        expect(r.returncode == 0 and total["programs"] == 2 and total["completed"] == 1
               and total["runtimeErrors"] == 1 and total["collisions"] == 0
               and total["environmentChanges"] >= 2, f"eval counts the stops apart: {total}", r)
    except (json.JSONDecodeError, KeyError) as e:
        expect(False, f"eval --format json: {e}", r)
    r = rclc("eval", examples, "--world", world)
    header = r.stdout.splitlines()[2] if len(r.stdout.splitlines()) > 2 else ""
    expect(header.endswith("env stops"), f"the table's last column: {header!r}", r)

    for f in FAILURES:
        print("FAIL:", f)
    print(f"{'FAILED' if FAILURES else 'ok'}: moved furniture")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    RCLC, SOURCE = sys.argv[1], sys.argv[2]
    sys.exit(main())
