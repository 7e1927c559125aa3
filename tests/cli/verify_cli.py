#!/usr/bin/env python3
"""rclc verify, run, feedback --world and prompt --world on the example world, as a user and a
repair loop meet them: statuses, exit codes, the JSON shapes of verify and run, the feedback text
and the world's description in the prompt. Run: verify_cli.py RCLC SOURCE_DIR"""
import ast
import json
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ElementTree

FAILURES = []


def expect(ok, what, run=None):
    if not ok:
        detail = "" if run is None else f"\n  exit {run.returncode}\n  stdout: {run.stdout[:600]!r}\n  stderr: {run.stderr[:400]!r}"
        FAILURES.append(what + detail)


def rclc(*args, stdin=None):
    return subprocess.run([RCLC, *args], input=stdin, capture_output=True, text=True, timeout=300)


def main():
    world = os.path.join(SOURCE, "examples", "world", "rcl-world.yaml")
    programs = os.path.join(SOURCE, "examples", "programs")
    fetch = os.path.join(programs, "fetch_bottle.rcl")
    broken = os.path.join(programs, "fetch_bottle_llm.rcl")
    box = os.path.join(programs, "drive_into_hidden_box.rcl")
    with tempfile.TemporaryDirectory() as tmp:
        wall = os.path.join(tmp, "wall.rcl")
        with open(wall, "w") as f:  # the living room's south wall is 1.85 m from the start
            f.write("slam;\nturnright 90;\nforward 3;\n")

        # verify: one pass from the start. The kitchen is unknown at start: explore first.
        r = rclc("verify", fetch, "--world", world, "--format", "json")
        doc = json.loads(r.stdout)
        expect(r.returncode == 0 and doc["status"] == "suspended", "fetch_bottle suspends", r)
        expect(doc["suspendedAt"]["kind"] == "explore" and doc["suspendedAt"]["line"] == 6,
               "it waits at the goto into the kitchen", r)
        expect(len(doc["explore"]) == 1 and 3.0 < doc["explore"][0]["x"] <= 6.3,
               "the exploration step goes toward the kitchen, in known space", r)
        expect(doc["verified"] == [4], "slam is verified", r)
        expect(set(doc["robot"]) == {"x", "y", "yaw", "holding"}, "robot state fields", r)

        # A collision: R001 with the safe distance, exit 1, in every format.
        r = rclc("verify", wall, "--world", world, "--format", "json")
        doc = json.loads(r.stdout)
        expect(r.returncode == 1 and doc["status"] == "error", "a collision is an error", r)
        errors = [d for d in doc["diagnostics"] if d["severity"] == "error"]
        expect(len(errors) == 1 and errors[0]["code"] == "R001" and errors[0]["line"] == 3
               and errors[0]["phase"] == "runtime", "one R001 on line 3", r)
        expect("collides with an obstacle after" in errors[0]["message"]
               and "facing -90°" in errors[0]["message"], "the message says what and where", r)
        expect("forward 1." in errors[0].get("hint", ""), "the hint gives the safe distance", r)
        r = rclc("verify", wall, "--world", world)
        expect(r.returncode == 1 and "error[R001]" in r.stdout and "status: error" in r.stdout,
               "human output", r)
        r = rclc("verify", wall, "--world", world, "--format", "llm")
        expect(r.stdout.startswith("Your RCL program has 1 error.") and "runtime error" in r.stdout,
               "llm output", r)

        # A program with compile errors is not verified; its diagnostics are the compiler's.
        r = rclc("verify", broken, "--world", world, "--format", "json")
        doc = json.loads(r.stdout)
        check = json.loads(rclc("check", broken, "--format", "json").stdout)
        expect(r.returncode == 1 and doc["status"] == "error" and doc["verified"] == [],
               "compile errors stop verification", r)
        expect([d["code"] for d in doc["diagnostics"]] == [d["code"] for d in check["diagnostics"]],
               "the same diagnostics as rclc check", r)

        # feedback --world adds the runtime errors to the text an LLM gets.
        r = rclc("feedback", wall, "--world", world)
        expect(r.returncode == 1 and "at line 3" in r.stdout and "forward 1." in r.stdout,
               "feedback --world reports the runtime error and its fix", r)
        r = rclc("feedback", fetch, "--world", world)
        expect(r.returncode == 0 and r.stdout.startswith("Your RCL program has no errors"),
               "a suspended pass is no error", r)

        # prompt --world describes the start.
        r = rclc("prompt", "--world", world, "--task", "bring me the bottle")
        expect(r.returncode == 0 and "The robot is at x = 3, y = 2" in r.stdout
               and '"bottle" at (8.7, 2.6, 0.75)' in r.stdout and '"remote"' not in r.stdout,
               "the prompt lists the start and the detected objects only", r)

        # Bad worlds: exit 2 naming the file.
        r = rclc("verify", fetch, "--world", os.path.join(tmp, "none.yaml"))
        expect(r.returncode == 2 and "none.yaml" in r.stderr, "a missing world is exit 2", r)
        bad = os.path.join(tmp, "bad.yaml")
        with open(bad, "w") as f:
            f.write("map: 3\n")
        r = rclc("feedback", fetch, "--world", bad)
        expect(r.returncode == 2 and "bad.yaml" in r.stderr, "a bad world file is exit 2", r)

        # run: the closed loop on the simulated robot, with the truth map.
        r = rclc("run", fetch, "--world", world, "--format", "json")
        doc = json.loads(r.stdout)
        expect(r.returncode == 0 and doc["status"] == "complete", "fetch_bottle completes", r)
        expect(doc["collisions"] == 0, "no motion hits the truth map", r)
        expect(len(doc["rounds"]) >= 2 and doc["rounds"][0]["explore"], "it explores first", r)
        expect(doc["robot"]["holding"] is None, "the bottle was put down", r)
        for i, round_ in enumerate(doc["rounds"]):
            try:
                tree = ast.parse(round_["python"])
                expect(isinstance(tree.body[0], ast.FunctionDef) and tree.body[0].name == "run",
                       f"round {i} is a run(robot) module")
            except SyntaxError as e:
                expect(False, f"round {i} python parses: {e}")
        said = [s for round_ in doc["rounds"] for s in round_["said"]]
        expect(said == ["I put the bottle on the coffee table."], "the robot says the success line", r)

        # run --svg: every round on the map as the robot revealed it.
        picture = os.path.join(tmp, "run.svg")
        r = rclc("run", fetch, "--world", world, "--svg", picture)
        try:
            root = ElementTree.parse(picture).getroot()
            tags = {element.tag.split("}")[-1] for element in root.iter()}
            expect(r.returncode == 0 and root.tag.endswith("svg") and "polyline" in tags
                   and "rect" in tags, "run --svg draws the map and the paths", r)
        except (OSError, ElementTree.ParseError) as e:
            expect(False, f"run --svg writes a well-formed SVG: {e}", r)

        r = rclc("run", box, "--world", world, "--format", "json")
        doc = json.loads(r.stdout)
        codes = [(d["code"], d["line"]) for d in doc["diagnostics"] if d["severity"] == "error"]
        expect(r.returncode == 1 and doc["status"] == "error" and codes == [("R001", 6)],
               "the hidden box is found after exploring, at line 6", r)
        expect(doc["collisions"] == 0, "and never hit", r)

        # A hidden object shows up once the simulated LiDAR sees it, through the narrow door.
        r = rclc("run", os.path.join(programs, "explore_find_remote.rcl"), "--world", world,
                 "--format", "json")
        doc = json.loads(r.stdout)
        revealed = [o for round_ in doc["rounds"] for o in round_["revealedObjects"]]
        expect(r.returncode == 0 and doc["status"] == "complete" and "remote" in revealed
               and doc["collisions"] == 0, "the remote is found by exploring", r)

        r = rclc("run", wall, "--world", world)
        expect(r.returncode == 1 and "status: error" in r.stdout, "run human output", r)

    for failure in FAILURES:
        print("FAIL:", failure)
    print(f"{len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    RCLC = sys.argv[1]
    SOURCE = sys.argv[2]
    sys.exit(main())
