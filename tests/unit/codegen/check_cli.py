#!/usr/bin/env python3
"""`rclc compile` on the command line: exit statuses, where the module and the diagnostics go.

    check_cli.py RCLC CASE

Exit status contract: 0 compiled, 1 the program has errors (diagnostics on stderr, no module
written), 2 usage or I/O error. Warnings go to stderr and do not block.
"""
import ast
import os
import subprocess
import sys
import tempfile

VALID = 'slam;\ngoto 1, 2, 90;\nsay "done";\n'
EXPECTED = ('def run(robot):\n    robot.slam()\n    robot.goto(1.0, 2.0, 90.0)\n'
            '    robot.say("done")\n')
SYNTAX_ERROR = 'slam;\ngoto 1, 2, 90\nsay "done";\n'  # the ';' after the goto is missing


def run(rclc, *args, stdin=None):
    return subprocess.run([rclc, "compile", "--color", "never", *args], input=stdin,
                          capture_output=True, text=True, timeout=60)


def expect(condition, message, result=None):
    if not condition:
        detail = ""
        if result is not None:
            detail = (f"\nexit {result.returncode}\nstdout:\n{result.stdout}\n"
                      f"stderr:\n{result.stderr}")
        raise AssertionError(message + detail)


def write(directory, name, text):
    path = os.path.join(directory, name)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path


def refuses_errors(rclc, tmp):
    program = write(tmp, "broken.rcl", SYNTAX_ERROR)
    out = os.path.join(tmp, "broken.py")
    r = run(rclc, program, "-o", out)
    expect(r.returncode == 1, "a program with an error must exit 1", r)
    expect(r.stdout == "", "no module on stdout", r)
    expect(not os.path.exists(out), "no module file for a refused program", r)
    expect("broken.rcl:2:" in r.stderr and "error[S002]" in r.stderr,
           "the diagnostic, in the human format, on stderr", r)
    expect("goto 1, 2, 90" in r.stderr, "the human format quotes the line", r)
    r = run(rclc, program)
    expect(r.returncode == 1 and r.stdout == "", "refused without -o as well", r)


def warnings_do_not_block(rclc, tmp):
    program = write(tmp, "warn.rcl", "unused = 1;\n" + VALID)
    r = run(rclc, program)
    expect(r.returncode == 0, "warnings do not block", r)
    expect(r.stdout.startswith("def run(robot):\n    v_unused = 1.0\n"), "the module", r)
    ast.parse(r.stdout)
    expect("warning" in r.stderr and "unused" in r.stderr, "the warning on stderr", r)
    expect("def run" not in r.stderr, "the module only on stdout", r)
    r = run(rclc, "--no-warnings", program)
    expect(r.returncode == 0 and r.stderr == "", "--no-warnings silences them", r)


def output_file(rclc, tmp):
    program = write(tmp, "ok.rcl", VALID)
    r = run(rclc, program)
    expect(r.returncode == 0 and r.stdout == EXPECTED and r.stderr == "", "stdout output", r)
    out = os.path.join(tmp, "ok.py")
    write(tmp, "ok.py", "stale contents\n")
    r = run(rclc, program, "-o", out)
    expect(r.returncode == 0 and r.stdout == "", "-o writes nothing to stdout", r)
    with open(out, encoding="utf-8") as f:
        expect(f.read() == EXPECTED, "-o writes the module, replacing the old file")
    expect(sorted(os.listdir(tmp)) == ["ok.py", "ok.rcl"], f"no leftovers: {os.listdir(tmp)}")
    r = run(rclc, program, "--output", "-")
    expect(r.returncode == 0 and r.stdout == EXPECTED, "-o - is stdout", r)
    if os.path.islink("/dev/stdout"):
        r = run(rclc, program, "-o", "/dev/stdout")
        expect(r.returncode == 0 and r.stdout == EXPECTED, "-o /dev/stdout writes directly", r)
        # With stdout a regular file, /dev/stdout must still be written through, never
        # replaced by a rename (that would turn the system's /dev/stdout link into a file).
        captured = os.path.join(tmp, "captured.txt")
        with open(captured, "w") as sink:
            code = subprocess.run([rclc, "compile", program, "-o", "/dev/stdout"], stdout=sink,
                                  stderr=subprocess.PIPE, timeout=60).returncode
        still_link = os.path.islink("/dev/stdout")
        if not still_link:  # repair the machine before failing
            os.remove("/dev/stdout")
            os.symlink("/proc/self/fd/1", "/dev/stdout")
        expect(still_link, "/dev/stdout is still a symbolic link", r)
        with open(captured) as f:
            expect(code == 0 and f.read() == EXPECTED, "-o /dev/stdout into a file", r)


def missing_file(rclc, tmp):
    r = run(rclc, os.path.join(tmp, "no-such-file.rcl"))
    expect(r.returncode == 2, "a missing file exits 2", r)
    expect("cannot read" in r.stderr and "no-such-file.rcl" in r.stderr, "names the file", r)
    expect(r.stdout == "", "no output", r)
    r = run(rclc, tmp)
    expect(r.returncode == 2 and "directory" in r.stderr, "a directory exits 2", r)


def unwritable_output(rclc, tmp):
    program = write(tmp, "ok.rcl", VALID)
    r = run(rclc, program, "-o", os.path.join(tmp, "missing-dir", "out.py"))
    expect(r.returncode == 2, "an unwritable output exits 2", r)
    expect("cannot write" in r.stderr and "out.py" in r.stderr, "names the output", r)
    r = run(rclc, program, "-o", tmp)
    expect(r.returncode == 2 and "directory" in r.stderr, "a directory as output exits 2", r)
    expect(sorted(os.listdir(tmp)) == ["ok.rcl"], f"no leftovers: {os.listdir(tmp)}")


def stdin(rclc, tmp):
    r = run(rclc, "-", stdin=VALID)
    expect(r.returncode == 0 and r.stdout == EXPECTED, "'-' reads standard input", r)
    r = run(rclc, "-", stdin=SYNTAX_ERROR)
    expect(r.returncode == 1 and "<stdin>:2:" in r.stderr, "stdin diagnostics", r)


def usage(rclc, tmp):
    r = subprocess.run([rclc, "compile"], capture_output=True, text=True, timeout=60)
    expect(r.returncode == 2, "no file is a usage error", r)
    r = subprocess.run([rclc, "compile", "--help"], capture_output=True, text=True, timeout=60)
    expect(r.returncode == 0 and "-o" in r.stdout, "--help", r)


def nested(header, depth):
    """`depth` nested blocks opened by `header` (given the level), around `say 1;`."""
    lines = ["k = True;"] + ["  " * i + header(i) for i in range(depth)]
    return "\n".join(lines + ["  " * depth + "say 1;", ""])


def nesting_limits(rclc, tmp):
    """check and compile agree on Python's nesting limits: at the limit both pass (and CPython
    compiles the module), one level deeper both fail with the same code."""
    loop = lambda i: f"for x{i} in [1]:" if i % 2 == 0 else "while k:"
    cases = [("loops", lambda d: nested(loop, d), 20, "M010"),
             ("blocks", lambda d: nested(lambda i: "if k:", d), 96, "M009")]
    for what, program, limit, code in cases:
        at_limit = write(tmp, f"{what}_{limit}.rcl", program(limit))
        r = subprocess.run([rclc, "check", "--color", "never", at_limit], capture_output=True,
                           text=True, timeout=60)
        expect(r.returncode == 0 and "error" not in r.stdout, f"{limit} {what} pass check", r)
        r = run(rclc, at_limit)
        expect(r.returncode == 0, f"{limit} {what} compile", r)
        compile(r.stdout, f"{what}.py", "exec")  # CPython's own limits, not only its grammar
        deeper = write(tmp, f"{what}_{limit + 1}.rcl", program(limit + 1))
        r = subprocess.run([rclc, "check", "--color", "never", deeper], capture_output=True,
                           text=True, timeout=60)
        expect(r.returncode == 1 and r.stdout.count(f"error[{code}]") == 1,
               f"{limit + 1} {what} fail check with one {code}", r)
        r = run(rclc, deeper)
        expect(r.returncode == 1 and r.stdout == "" and r.stderr.count(f"error[{code}]") == 1,
               f"{limit + 1} {what} fail compile with the same {code}", r)


def main():
    rclc, case = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        try:
            globals()[case](rclc, tmp)
        except AssertionError as e:
            print(f"{case}: {e}")
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
