#!/usr/bin/env python3
"""Every VS Code snippet, expanded with its default placeholders, is a program rclc accepts.

  check_snippets.py RCLC SNIPPETS.json
$0 (where the cursor ends) becomes `pass;`, so a snippet that ends inside a block still checks
as a whole program; `condition` and `items`, the names the small snippets leave to the user,
are defined first.
"""
import json
import re
import subprocess
import sys
import tempfile


def expand(body):
    text = "\n".join(body)
    defaults = {}
    for m in re.finditer(r"\$\{(\d+):([^}]*)\}", text):
        defaults.setdefault(m.group(1), m.group(2))
    # Placeholders inside defaults ("I put the $5 on the $7.") resolve too.
    for _ in range(3):
        text = re.sub(r"\$\{(\d+):([^}]*)\}", lambda m: m.group(2), text)
        text = re.sub(r"\$(\d+)", lambda m: "pass;" if m.group(1) == "0" else defaults.get(m.group(1), "x"), text)
    text = text.replace("\t", "    ")
    return text + "\n"


def main(rclc, path):
    snippets = json.load(open(path, encoding="utf-8"))
    failures = 0
    for name, snippet in snippets.items():
        program = expand(snippet["body"])
        if re.search(r"\bcondition\b", program):
            program = "condition = True;\n" + program
        if re.search(r"\bitems\b", program):
            program = "items = [1, 2];\n" + program
        with tempfile.NamedTemporaryFile("w", suffix=".rcl", delete=False, encoding="utf-8") as f:
            f.write(program)
        r = subprocess.run([rclc, "check", "--no-warnings", f.name], capture_output=True, text=True)
        if r.returncode == 0:
            print(f"ok - snippet '{name}' checks clean")
        else:
            failures += 1
            print(f"not ok - snippet '{name}'\n{program}{r.stdout}{r.stderr}")
    print(f"{len(snippets) - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
