#!/usr/bin/env python3
"""Golden test: `rclc check --format json FILE` must print FILE's .json twin.

Run from tests/golden so the "file" field is the path relative to it. With RCL_UPDATE_GOLDEN=1
the expected file is (re)written from the actual output instead; review the diff before
committing it.
"""
import json
import os
import subprocess
import sys


def main() -> int:
    rclc, rcl_file = sys.argv[1], sys.argv[2]
    expected_file = os.path.splitext(rcl_file)[0] + ".json"
    run = subprocess.run([rclc, "check", "--format", "json", rcl_file],
                         capture_output=True, text=True, timeout=60)
    if run.returncode not in (0, 1):
        print(f"rclc exited {run.returncode}: {run.stderr}")
        return 1
    actual = json.loads(run.stdout)
    has_error = any(d["severity"] == "error" for d in actual["diagnostics"])
    if run.returncode != (1 if has_error else 0):
        print(f"exit status {run.returncode} does not match the diagnostics")
        return 1
    if os.environ.get("RCL_UPDATE_GOLDEN"):
        with open(expected_file, "w", encoding="utf-8") as out:
            json.dump(actual, out, indent=2, ensure_ascii=False)
            out.write("\n")
        print(f"updated {expected_file}")
        return 0
    with open(expected_file, encoding="utf-8") as f:
        expected = json.load(f)
    if actual == expected:
        return 0
    print(f"{rcl_file}: diagnostics differ from {expected_file}")
    print("expected:", json.dumps(expected, indent=2, ensure_ascii=False))
    print("actual:  ", json.dumps(actual, indent=2, ensure_ascii=False))
    return 1


if __name__ == "__main__":
    sys.exit(main())
