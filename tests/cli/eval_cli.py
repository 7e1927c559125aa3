#!/usr/bin/env python3
"""rclc eval end to end on the example world (docs/eval.md): two "model" folders of programs
(tests/cli/eval/model-a, model-b) that pass, fail to compile in each phase, fail at runtime and
explore; the table's numbers exactly, the human table against tests/cli/eval/expected_table.txt,
--shard + --merge equal to one run, --jobs 1 equal to --jobs 2, the jsonl records built from
`rclc run --format json`, and bad input. Run: eval_cli.py RCLC SOURCE_DIR

RCL_UPDATE_GOLDEN=1 rewrites expected_table.txt (review the diff)."""
import json
import os
import shutil
import subprocess
import sys
import tempfile

FAILURES = []


def expect(ok, what, run=None):
    if not ok:
        detail = "" if run is None else (f"\n  exit {run.returncode}\n  stdout: {run.stdout[:1500]!r}"
                                         f"\n  stderr: {run.stderr[:600]!r}")
        FAILURES.append(what + detail)


def rclc(*args, cwd=None):
    return subprocess.run([RCLC, *args], capture_output=True, text=True, timeout=600, cwd=cwd)


def counts(programs=0, passed=0, lexical=0, syntax=0, semantic=0, runtime=0, by_code=None,
           stuck=0, not_evaluated=0, completed=0, suspended=0, explored=0, collisions=0,
           environment_changes=0):
    return {"programs": programs, "passedFirstTime": passed,
            "compileErrors": {"lexical": lexical, "syntax": syntax, "semantic": semantic},
            "runtimeErrors": runtime, "runtimeErrorsByCode": by_code or {}, "stuck": stuck,
            "notEvaluated": not_evaluated, "completed": completed, "suspended": suspended,
            "explored": explored, "collisions": collisions,
            "environmentChanges": environment_changes}


def row(category, **kw):
    return {"category": category, **counts(**kw)}


# What each fixture program does on the example world (tests/cli/eval/README.md).
EXPECTED_MODELS = [
    {"model": "model-a",
     "total": counts(programs=4, passed=2, lexical=1, runtime=1, by_code={"R001": 1},
                     completed=2, suspended=2, explored=1),
     "categories": [
         # look_for_cup: a branch on get_objects suspends until the robot reports
         row("exploration", programs=1, passed=1, completed=1, suspended=1),
         # fetch_bottle: the kitchen is unknown at the start, the loop explores through it
         row("mobile_manipulation", programs=1, passed=1, completed=1, suspended=1, explored=1),
         # degree_sign: an illegal character; wall: collides in the first pass
         row("navigation", programs=2, lexical=1, runtime=1, by_code={"R001": 1}),
     ]},
    {"model": "model-b",
     "total": counts(programs=5, passed=3, syntax=1, semantic=1, runtime=1, by_code={"R001": 1},
                     completed=2, suspended=2, explored=2),
     "categories": [
         # find_remote: explores the bedroom for a hidden remote
         row("exploration", programs=1, passed=1, completed=1, suspended=1, explored=1),
         # negative_distance: semantic; hidden_box: passes first, then exploration shows the box
         row("mobile_manipulation", programs=2, passed=1, semantic=1, runtime=1,
             by_code={"R001": 1}, suspended=1, explored=1),
         # missing_yaw: goto with 2 arguments, a syntax error
         row("navigation", programs=1, syntax=1),
         # wave_hello: no category comment
         row("uncategorized", programs=1, passed=1, completed=1),
     ]},
]
EXPECTED_TOTAL = counts(programs=9, passed=5, lexical=1, syntax=1, semantic=1, runtime=2,
                        by_code={"R001": 2}, completed=4, suspended=4, explored=3)
EXPECTED_FAILING = [  # (file, outcome, line, column, code)
    ("model-a/tasks/degree_sign.rcl", "lexical", 4, 13, "L006"),
    ("model-a/wall.rcl", "runtime", 6, 1, "R001"),
    ("model-b/hidden_box.rcl", "runtime", 7, 1, "R001"),
    ("model-b/missing_yaw.rcl", "syntax", 3, 1, "S014"),
    ("model-b/negative_distance.rcl", "semantic", 3, 9, "M004"),
]


def main():
    fixtures = os.path.join(SOURCE, "tests", "cli", "eval")
    world = os.path.relpath(os.path.join(SOURCE, "examples", "world", "rcl-world.yaml"), fixtures)
    folders = ["model-a", "model-b"]

    def evaluate(*args, cwd=fixtures):
        return rclc("eval", *folders, "--world", world, *args, cwd=cwd)

    # The aggregate, exactly.
    r = evaluate("--format", "json", "--jobs", "2")
    expect(r.returncode == 0, "eval exits 0 when it ran, whatever the programs did", r)
    expect(r.stderr == "", "no progress bar or message on a stderr that is not a terminal", r)
    doc = json.loads(r.stdout) if r.stdout.startswith("{") else {}
    expect(list(doc) == ["world", "programs", "total", "models", "failing", "clearance"],
           "aggregate keys", r)
    expect(doc.get("world") == world and doc.get("programs") == 9, "world and program count", r)
    # Clearance margins are checked against the records below; the counts here without them.
    without = lambda c: {k: v for k, v in c.items() if k != "minClearance"}
    expect(without(doc.get("total", {})) == EXPECTED_TOTAL, f"total row: {doc.get('total')}", r)
    for got, want in zip(doc.get("models", []), EXPECTED_MODELS):
        got = {**got, "total": without(got["total"]),
               "categories": [without(c) for c in got["categories"]]}
        expect(got == want, f"model row {want['model']}:\n  got  {got}\n  want {want}")
    expect(len(doc.get("models", [])) == 2, "two models", r)
    failing = [(f["file"], f["outcome"], f["line"], f["column"], f["code"])
               for f in doc.get("failing", [])]
    expect(failing == EXPECTED_FAILING, f"failing programs: {failing}", r)
    for f in doc.get("failing", []):
        expect(f["message"] != "", f"{f['file']}: the failure has its message")

    # The human table, against the expected file.
    r = evaluate("--jobs", "2")
    expected_path = os.path.join(fixtures, "expected_table.txt")
    if os.environ.get("RCL_UPDATE_GOLDEN"):
        with open(expected_path, "w", encoding="utf-8") as f:
            f.write(r.stdout)
    with open(expected_path, encoding="utf-8") as f:
        expected_table = f.read()
    expect(r.returncode == 0 and r.stdout == expected_table,
           "the human table equals expected_table.txt", r)
    human = r.stdout

    # One record per program, in the sorted order, built from rclc run's JSON.
    r = evaluate("--format", "jsonl", "--jobs", "2")
    jsonl_two_jobs = r.stdout
    records = [json.loads(line) for line in r.stdout.splitlines()]
    expect(r.returncode == 0 and len(records) == 9, "nine records", r)
    expect([rec["index"] for rec in records] == list(range(9)), "records in index order", r)
    expect(all(list(rec) == ["index", "of", "file", "model", "category", "world", "run"]
               for rec in records), "record keys", r)
    files = [rec["file"] for rec in records]
    expect(files == sorted(files), "sorted by model, then path", r)
    expect(files[0] == "model-a/fetch_bottle.rcl" and files[2] == "model-a/tasks/look_for_cup.rcl",
           "recursive: programs in subfolders are found", r)
    # Clearance margins: each run's minClearance is the smallest of its rounds' motions, and the
    # aggregate's rows, failing list and per-program list are read from the records.
    margins = {}
    for rec in records:
        if "run" not in rec:
            continue
        run = rec["run"]
        motions = [m for rnd in run["rounds"] for m in rnd["clearance"]]
        measured = [m["metres"] for m in motions if m["metres"] is not None]
        expect(run["minClearance"] == (min(measured) if measured else None),
               f"{rec['file']}: minClearance is the smallest motion's margin", r)
        expect(all(0 <= m < 1 for m in measured), f"{rec['file']}: margins in [0, 1) m", r)
        margins[rec["file"]] = run["minClearance"]
    expect(margins["model-a/fetch_bottle.rcl"] is not None, "fetch_bottle passes furniture", r)
    expect([(c["file"], c["minClearance"]) for c in doc["clearance"]] == list(margins.items()),
           f"the per-program clearance list: {doc['clearance']}", r)
    for f in doc["failing"]:
        expect(f["minClearance"] == margins.get(f["file"]), f"{f['file']}: failing entry's margin")

    def smallest(files):
        values = [margins[f] for f in files if margins.get(f) is not None]
        return min(values) if values else None
    expect(doc["total"]["minClearance"] == smallest(margins), "total minClearance", r)
    for m in doc["models"]:
        expect(m["total"]["minClearance"] ==
               smallest([f for f in margins if f.startswith(m["model"] + "/")]),
               f"{m['model']}: minClearance", r)
    closest = min((v, f) for f, v in margins.items() if v is not None)
    expect(f"smallest clearance to a known obstacle: {closest[0]:.3f} m ({closest[1]}:" in human,
           "the table names the program nearest an obstacle", r)

    for rec in records:
        if rec["file"] in ("model-a/wall.rcl", "model-b/find_remote.rcl"):
            run = rclc("run", rec["file"], "--world", world, "--format", "json", cwd=fixtures)
            expect(json.loads(run.stdout) == rec["run"],
                   f"{rec['file']}: the record's run is rclc run --format json", run)

    # --jobs 1 equals --jobs 2.
    r = evaluate("--format", "jsonl", "--jobs", "1")
    expect(r.returncode == 0 and r.stdout == jsonl_two_jobs, "--jobs 1 equals --jobs 2", r)

    with tempfile.TemporaryDirectory() as tmp:
        # --shard 1/2 and 2/2, merged, equal the unsharded run in every format.
        shards = []
        for k in (1, 2):
            r = evaluate("--format", "jsonl", "--shard", f"{k}/2")
            path = os.path.join(tmp, f"shard{k}.jsonl")
            with open(path, "w", encoding="utf-8") as f:
                f.write(r.stdout)
            shards.append(path)
            indices = [json.loads(line)["index"] for line in r.stdout.splitlines()]
            expect(r.returncode == 0 and indices == list(range(k - 1, 9, 2)),
                   f"shard {k}/2 takes the indices {k - 1} mod 2: {indices}", r)
        r = rclc("eval", "--merge", *shards, cwd=fixtures)
        expect(r.returncode == 0 and r.stdout == human, "merged shards: the same table", r)
        r = rclc("eval", "--merge", shards[1], shards[0], "--format", "json", cwd=fixtures)
        expect(r.returncode == 0 and json.loads(r.stdout) == doc,
               "merged shards (in any order): the same JSON", r)
        r = rclc("eval", "--merge", *shards, "--format", "jsonl", cwd=fixtures)
        expect(r.returncode == 0 and r.stdout == jsonl_two_jobs, "merged shards: the same jsonl", r)

        # Merging wrongly: a shard missing, a shard twice, a line that is not a record.
        r = rclc("eval", "--merge", shards[0])
        expect(r.returncode == 2 and "4 of 9 programs are in none of the files (index 1, 3, 5, 7)"
               in r.stderr, "a missing shard is named", r)
        r = rclc("eval", "--merge", shards[0], shards[0])
        expect(r.returncode == 2 and "shard1.jsonl:1: program 0 ('model-a/fetch_bottle.rcl') is "
               "also at" in r.stderr, "a shard merged twice", r)
        garbage = os.path.join(tmp, "garbage.jsonl")
        with open(garbage, "w", encoding="utf-8") as f:
            f.write(open(shards[0], encoding="utf-8").readline() + "{not json\n")
        r = rclc("eval", "--merge", garbage)
        expect(r.returncode == 2 and "garbage.jsonl:2: not a record" in r.stderr,
               "a bad line is named by file and line", r)

        # Bad input: an unreadable program is named and counted, the others evaluated.
        model = os.path.join(tmp, "model-c")
        os.mkdir(model)
        shutil.copy(os.path.join(fixtures, "model-b", "wave_hello.rcl"), model)
        os.symlink(os.path.join(tmp, "nowhere.rcl"), os.path.join(model, "broken.rcl"))
        abs_world = os.path.join(fixtures, world)
        r = rclc("eval", model, "--world", abs_world, "--format", "json")
        expect(r.returncode == 1, "an unreadable program: exit 1", r)
        expect(f"rclc: cannot read '{model}/broken.rcl': No such file or directory" in r.stderr,
               "the unreadable file is named with the reason", r)
        agg = json.loads(r.stdout) if r.stdout.startswith("{") else {}
        expect(agg.get("total", {}).get("notEvaluated") == 1
               and agg.get("total", {}).get("completed") == 1, "counted as not evaluated", r)
        r = rclc("eval", model, "--world", abs_world)
        expect(r.returncode == 1 and "not evaluated" in r.stdout.splitlines()[2], "human: the "
               "not-evaluated column appears", r)

        # A world that does not load, a folder without programs, usage errors: exit 2.
        bad_world = os.path.join(tmp, "bad.yaml")
        with open(bad_world, "w", encoding="utf-8") as f:
            f.write("map: [\n")
        r = rclc("eval", model, "--world", bad_world)
        expect(r.returncode == 2 and "bad.yaml" in r.stderr and r.stdout == "",
               "a broken world is named, nothing evaluated", r)
        r = rclc("eval", model, "--world", os.path.join(tmp, "none.yaml"))
        expect(r.returncode == 2 and "none.yaml" in r.stderr, "a missing world is named", r)
        empty = os.path.join(tmp, "empty")
        os.mkdir(empty)
        r = rclc("eval", empty, "--world", abs_world)
        expect(r.returncode == 2 and f"no .rcl files under '{empty}'" in r.stderr,
               "a folder without programs", r)
        r = rclc("eval", os.path.join(tmp, "nofolder"), "--world", abs_world)
        expect(r.returncode == 2 and "nofolder" in r.stderr, "a folder that does not exist", r)
        for args, what in (([model], "no --world"), ([], "nothing to evaluate"),
                           ([model, "--world", abs_world, "--shard", "3/2"], "--shard 3/2"),
                           ([model, "--world", abs_world, "--shard", "x"], "--shard x"),
                           (["--merge", shards[0], "--world", abs_world], "--merge with --world")):
            r = rclc("eval", *args)
            expect(r.returncode == 2 and r.stderr != "", f"usage error: {what}", r)

    r = rclc("--help")
    expect(r.returncode == 0 and "eval" in r.stdout, "rclc --help lists eval", r)
    r = rclc("eval", "--help")
    expect(r.returncode == 0 and "--shard" in r.stdout and "Exit status" in r.stdout,
           "rclc eval --help", r)

    for failure in FAILURES:
        print("FAIL:", failure)
    if FAILURES:
        return 1
    print("eval_cli: all checks passed")
    return 0


if __name__ == "__main__":
    RCLC, SOURCE = sys.argv[1], sys.argv[2]
    sys.exit(main())
