#!/usr/bin/env python3
"""Start-up of the tools as a user meets it: whole processes (issue 16).

    tests/bench/startup/startup_bench.py [BUILD_DIR] [--runs N] [--rows]

Rows, in the columns of tests/bench/run_benchmarks.py (it can append them to its table):
- `rclc check` of a one-line file: CPU time (user + system, from wait4) and wall time of the
  whole process, median of N runs; floor 12 ms CPU (about 1.5x a bare ANTLR4 parse of it).
- `rcl-lsp` answering `initialize`: wall time from the start of the process to the reply, over
  real pipes; floor 20 ms. The CPU column is the server's whole process (initialize, shutdown,
  exit).
- `rclc verify` of a one-line program on the example world, for scale: rclc hands it to its
  part rclc-world (tools/rclc/part.h), which loads the verifier's libraries.
Peak RSS comes from one more run under /usr/bin/time (GNU time's %M): the ru_maxrss that wait4
gives a child of this script counts the Python process it was forked from, which exec does not
reset. Below the table: how many shared objects each process maps (ldd) and what the dynamic
loader spends (LD_DEBUG=statistics).

BUILD_DIR (default: build) must hold bin/rclc and bin/rcl-lsp; nothing is built here. The table
goes to stdout, progress to stderr. With --rows the rows are printed instead as the JSON lines
tests/bench/run_benchmarks.py reads (tests/bench/README.md, "rows"), each with its goal; that is
how startup.suite.json beside this script puts them in docs/performance.md. Standard library
only.
"""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

KIB = 1024
CHECK_FLOOR_MS = 12.0
INITIALIZE_FLOOR_MS = 20.0


def log(message):
    print(message, file=sys.stderr, flush=True)


def fmt_ms(ms):
    if ms >= 100:
        return f"{ms:.0f} ms"
    if ms >= 10:
        return f"{ms:.1f} ms"
    return f"{ms:.2f} ms"


def fmt_mb(kib):
    return f"{kib / KIB:.1f} MB" if kib else "?"


def row(benchmark, size, time_, throughput="—", latency="—", rss="—", floor="—", met="—",
        report=None):
    """A row of the table; `report` is the same row as run_benchmarks.py reads it (--rows)."""
    return {"cells": [benchmark, size, time_, throughput, latency, rss, floor, met],
            "report": report}


def report(row_id, label, size, goals=(), **values):
    """A row in the JSON form of run_benchmarks.py's "rows" (tests/bench/README.md)."""
    data = {"rcl_bench_row": 1, "id": row_id, "label": label, "size": size}
    data.update({k: v for k, v in values.items() if v is not None})
    data["goals"] = list(goals)
    return data


def verdict(ok):
    return "met" if ok else "**NOT met**"


def cpu_ms(usage):
    return (usage.ru_utime + usage.ru_stime) * 1000.0


def run_once(argv, stdin_bytes=b""):
    """(exit status, CPU ms, wall ms, peak KiB) of one whole process."""
    with tempfile.TemporaryFile() as out:
        started = time.perf_counter()
        process = subprocess.Popen(argv, stdin=subprocess.PIPE, stdout=out,
                                   stderr=subprocess.DEVNULL)
        process.stdin.write(stdin_bytes)
        process.stdin.close()
        _, status, usage = os.wait4(process.pid, 0)
        wall = (time.perf_counter() - started) * 1000.0
        process.returncode = os.waitstatus_to_exitcode(status)
        return process.returncode, cpu_ms(usage), wall, usage.ru_maxrss


GNU_TIME = "/usr/bin/time"


def peak_kib(argv, stdin_bytes=b""):
    """The peak RSS of one run of `argv`, in KiB, from GNU time (0 when it is not installed)."""
    if not os.access(GNU_TIME, os.X_OK):
        return 0
    with tempfile.NamedTemporaryFile(mode="r") as report:
        subprocess.run([GNU_TIME, "-o", report.name, "-f", "%M", *argv], input=stdin_bytes,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        text = report.read().strip().splitlines()
    return int(text[-1]) if text and text[-1].isdigit() else 0


def lsp_session():
    """initialize, shutdown and exit, as one byte string."""
    return (frame({"jsonrpc": "2.0", "id": 1, "method": "initialize",
                   "params": {"processId": None, "rootUri": None, "capabilities": {}}}) +
            frame({"jsonrpc": "2.0", "id": 2, "method": "shutdown"}) +
            frame({"jsonrpc": "2.0", "method": "exit"}))


def frame(message):
    body = json.dumps(message).encode()
    return b"Content-Length: %d\r\n\r\n%s" % (len(body), body)


def read_frame(stream):
    length = None
    while True:
        line = stream.readline()
        if not line:
            raise RuntimeError("rcl-lsp closed its output before answering")
        line = line.strip()
        if not line:
            break
        name, _, value = line.partition(b":")
        if name.lower() == b"content-length":
            length = int(value)
    return json.loads(stream.read(length))


def lsp_initialize_once(server):
    """(CPU ms of the whole server process, wall ms to the initialize reply, peak KiB)."""
    started = time.perf_counter()
    process = subprocess.Popen([server], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                               stderr=subprocess.DEVNULL)
    process.stdin.write(frame({"jsonrpc": "2.0", "id": 1, "method": "initialize",
                               "params": {"processId": None, "rootUri": None,
                                          "capabilities": {}}}))
    process.stdin.flush()
    while True:
        message = read_frame(process.stdout)
        if message.get("id") == 1:
            break
    wall = (time.perf_counter() - started) * 1000.0
    if "result" not in message:
        raise RuntimeError(f"initialize failed: {message}")
    process.stdin.write(frame({"jsonrpc": "2.0", "id": 2, "method": "shutdown"}))
    process.stdin.write(frame({"jsonrpc": "2.0", "method": "exit"}))
    process.stdin.close()
    process.stdout.read()
    _, status, usage = os.wait4(process.pid, 0)
    process.returncode = os.waitstatus_to_exitcode(status)
    if process.returncode != 0:
        raise RuntimeError(f"rcl-lsp exited {process.returncode}")
    return cpu_ms(usage), wall, usage.ru_maxrss


def percentile(values, p):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(p / 100.0 * (len(ordered) - 1))))]


def loader_statistics(argv):
    """(shared objects mapped, dynamic loader cycles, relocations) of one run."""
    env = dict(os.environ, LD_DEBUG="statistics")
    err = subprocess.run(argv, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, env=env).stderr.decode(errors="replace")
    cycles = re.search(r"total startup time in dynamic loader:\s*(\d+)", err)
    relocations = re.search(r"final number of relocations:\s*(\d+)", err)
    ldd = subprocess.run(["ldd", argv[0]], capture_output=True, text=True).stdout
    objects = len([line for line in ldd.splitlines() if line.strip()])
    return (objects, int(cycles.group(1)) if cycles else 0,
            int(relocations.group(1)) if relocations else 0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build", nargs="?", default="build", help="build directory (default: build)")
    parser.add_argument("--runs", type=int, default=50, help="runs per row (default 50)")
    parser.add_argument("--rows", action="store_true",
                        help="print the rows as run_benchmarks.py's JSON lines, not a table")
    args = parser.parse_args()
    rclc = os.path.join(args.build, "bin", "rclc")
    server = os.path.join(args.build, "bin", "rcl-lsp")
    source = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
    world = os.path.join(source, "examples", "world", "rcl-world.yaml")
    for path in (rclc, server):
        if not os.access(path, os.X_OK):
            log(f"not built: {path} (ninja -C {args.build} rclc rcl-lsp)")
            return 2

    rows = []
    notes = []
    with tempfile.TemporaryDirectory() as tmp:
        one_line = os.path.join(tmp, "one.rcl")
        with open(one_line, "w") as f:
            f.write("slam;\n")

        log("rclc check")
        check = [run_once([rclc, "check", one_line]) for _ in range(args.runs)]
        objects, cycles, relocations = loader_statistics([rclc, "check", one_line])
        loader = f"{objects} shared objects, {cycles / 1e6:.1f} M cycles in the dynamic loader"
        notes.append(f"`rclc check`: {objects} shared objects (ldd), {cycles / 1e6:.1f} M cycles "
                     f"in the dynamic loader, {relocations} relocations (LD_DEBUG=statistics).")
        label = "`rclc check FILE` of a one-line file, whole process"
        if any(status != 0 for status, *_ in check):
            rows.append(row(label, "1 line", "—", met="error: exit status",
                            report=report("startup/rclc-check", label, "1 line",
                                          error="rclc check exited non-zero")))
        else:
            cpu = statistics.median(c for _, c, _, _ in check)
            walls = [w for _, _, w, _ in check]
            peak = peak_kib([rclc, "check", one_line])
            rows.append(row("`rclc check`, whole process (CPU)", "1 line", fmt_ms(cpu),
                            latency=f"{fmt_ms(percentile(walls, 50))} / "
                                    f"{fmt_ms(percentile(walls, 99))} wall",
                            rss=fmt_mb(peak),
                            floor=f"≤ {CHECK_FLOOR_MS:.0f} ms CPU",
                            met=verdict(cpu <= CHECK_FLOOR_MS),
                            report=report(
                                "startup/rclc-check", label, "1 line (`slam;`)",
                                # 1.5x the ANTLR4 anchor's whole process (about 8 ms
                                # here), as a number so the row is judged without the anchor.
                                [{"metric": "cpu_ms", "at_most": CHECK_FLOOR_MS, "why": "#16"}],
                                cpu_ms=cpu, peak_rss_kb=peak or None,
                                time=f"{fmt_ms(cpu)} ({fmt_ms(percentile(walls, 50))} wall)",
                                throughput=loader)))

        log("rcl-lsp initialize")
        runs = [lsp_initialize_once(server) for _ in range(args.runs)]
        walls = [w for _, w, _ in runs]
        wall = statistics.median(walls)
        cpu = statistics.median(c for c, _, _ in runs)
        peak = peak_kib([server], lsp_session())
        objects, cycles, relocations = loader_statistics([server, "--version"])
        notes.append(f"`rcl-lsp`: {objects} shared objects, {cycles / 1e6:.1f} M cycles in the "
                     f"dynamic loader, {relocations} relocations.")
        label = "`rcl-lsp` start → `initialize` reply, over pipes (wall)"
        rows.append(row("`rcl-lsp` start to `initialize` reply (wall)", "—", fmt_ms(cpu) + " CPU",
                        latency=f"{fmt_ms(percentile(walls, 50))} / {fmt_ms(percentile(walls, 99))}",
                        rss=fmt_mb(peak),
                        floor=f"< {INITIALIZE_FLOOR_MS:.0f} ms", met=verdict(wall < INITIALIZE_FLOOR_MS),
                        report=report(
                            "startup/rcl-lsp-initialize", label, "—",
                            [{"metric": "p50_ms", "at_most": INITIALIZE_FLOOR_MS, "why": "#16"}],
                            p50_ms=percentile(walls, 50), p99_ms=percentile(walls, 99),
                            peak_rss_kb=peak or None,
                            time=f"{fmt_ms(cpu)} CPU (the whole server process)",
                            throughput=f"{objects} shared objects, {cycles / 1e6:.1f} M cycles in "
                                       f"the dynamic loader")))

        log("rclc verify")
        verify = [run_once([rclc, "verify", one_line, "--world", world])
                  for _ in range(max(5, args.runs // 5))]
        label = "`rclc verify` of a one-line file on the example world (rclc → rclc-world)"
        if any(status != 0 for status, *_ in verify):
            rows.append(row("`rclc verify` on the example world", "1 line", "—",
                            met="error: exit status",
                            report=report("startup/rclc-verify", label, "1 line",
                                          error="rclc verify exited non-zero")))
        else:
            walls = [w for _, _, w, _ in verify]
            cpu = statistics.median(c for _, c, _, _ in verify)
            peak = peak_kib([rclc, "verify", one_line, "--world", world])
            rows.append(row("`rclc verify` on the example world (rclc → rclc-world, CPU)",
                            "1 line", fmt_ms(cpu),
                            latency=f"{fmt_ms(percentile(walls, 50))} / "
                                    f"{fmt_ms(percentile(walls, 99))} wall",
                            rss=fmt_mb(peak),
                            report=report("startup/rclc-verify", label, "1 line (`slam;`)",
                                          cpu_ms=cpu, peak_rss_kb=peak or None,
                                          time=f"{fmt_ms(cpu)} ({fmt_ms(percentile(walls, 50))} "
                                               f"wall)")))

    if args.rows:
        for r in rows:
            print(json.dumps(r["report"], ensure_ascii=False))
        return 1 if any(r["cells"][7].startswith("error") for r in rows) else 0
    load = os.getloadavg()
    print(f"Start-up, {args.runs} runs per row, load average {load[0]:.2f}")
    print()
    print("| benchmark | size | time (CPU, median) | throughput | p50 / p99 | peak RSS | floor | "
          "met |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r["cells"]) + " |")
    print()
    for note in notes:
        print(note)
    return 1 if any(r["cells"][7].startswith("error") for r in rows) else 0


if __name__ == "__main__":
    sys.exit(main())
