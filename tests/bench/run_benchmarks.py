#!/usr/bin/env python3
"""Runs the performance suite and prints docs/performance.md (one markdown table, goal per row).

    tests/bench/run_benchmarks.py [BUILD_DIR] [--anchors DIR] [--repetitions N] [--keystrokes N]
                                  [--only REGEX] [--suite REGEX] [--cpu N] [--table-only]

BUILD_DIR (default: build) must already hold the bench binaries and rcl-lsp; nothing is built
here. The ANTLR4 anchor (tests/bench/anchors, built by its own build.sh into build-anchors/ at
the repository root, or --anchors DIR) adds its rows and the goals measured against it when it
is there; without it those rows say "anchor not built".

Rows come from three places (tests/bench/README.md, "Adding rows"):
- the Google Benchmark binaries and the keystroke bench named below (BUILTIN);
- suite files, tests/bench/**/*.suite.json: whole processes this script runs and measures
  itself, programs that print their own rows as JSON lines, and further Google Benchmark
  binaries, each row with its goals;
- GOALS below: the goals of issue 16 (and the floors of issue 8 they did not replace) for the
  built-in rows, by benchmark case name.

Every row's peak memory comes from a process of its own (one Google Benchmark case through
--benchmark_filter, one whole-process run, or the server's VmHWM for the language server),
because the peak resident memory the kernel keeps is per process (wait4).

Google Benchmark rows and whole-process rows run pinned to one CPU (--cpu, default 0; -1 leaves
them free): the two vCPUs of the project's VM have been measured 1.5x apart in speed at the same
moment. The keystroke rows are not pinned: the bench and the server are two processes that take
turns. The front end's times come from one process per benchmark family with the sizes'
repetitions randomly interleaved, so that the VM's speed drifting during the run does not read
as nonlinear growth (family_timings).

The document goes to stdout (--table-only: the table alone), progress to stderr. Standard
library only.
"""

import argparse
import datetime
import glob
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time

KIB = 1024
HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_ROOT = os.path.dirname(os.path.dirname(HERE))

# Relative to the build dir.
FRONTEND = "tests/bench/rcl-bench-frontend"
MOTION = "tests/bench/motion/rcl-bench-motion"
VERIFY = "tests/bench/verifier/rcl-bench-verify"
KEYSTROKE = "tests/bench/lsp/rcl-lsp-keystroke-bench"
PROGRAM_WRITER = "tests/bench/rcl-bench-program"
SERVER = "bin/rcl-lsp"

# A row's label, by the benchmark's name without its size.
LABELS = {
    "BM_Lex": "lex",
    "BM_LexParse": "lex + parse",
    "BM_FullCheck": "full check (lex, parse, semantic analysis: every diagnostic)",
    "BM_CheckAndCfg": "full check + control-flow graph (what codegen and the verifier use)",
    "BM_GotoWarm": "goto across the map, warm",
    "BM_GotoCold": "goto across the map, cold (first goto on a map version)",
    "BM_GotoUnreachableWarm": "goto to a walled-in goal, warm",
    "BM_GotoUnreachableCold": "goto to a walled-in goal, cold (both beliefs' fields)",
    "BM_ClearanceTransform": "distance transform alone",
    "BM_MapFields": "per-map fields (transform, passable, regions)",
    "BM_SweepStraight10m": "`forward` 10 m sweep",
    "BM_SweepFullTurn": "full-turn sweep",
    "BM_Verify200Instructions/warm": "verify a 200-instruction program, warm",
    "BM_Verify200Instructions/cold": "verify a 200-instruction program, cold",
}

# Linear growth is read as: time per line at most LINEAR_SLACK times the 1k-line document's, so
# a cache effect of a few tens of percent passes and a quadratic step (x10 per line at 100k)
# does not.
LINEAR_SLACK = 1.5

# Goals of the built-in rows, by case name ("{size}" in an "of" is the row's own size). The
# goal grammar is the suite files' (tests/bench/README.md): metric and at_most / at_least /
# at_most_times + of / speedup_at_least + of, or linear. "why" names the issue that set it.
_FULL_CHECK_GOALS = [
    {"metric": "mbps", "at_least": 56, "why": "#16"},
    {"metric": "mbps", "at_least_times": 10, "of": "BM_AntlrParse/{size}", "why": "#16"},
    {"linear": LINEAR_SLACK, "why": "#16"},
]
GOALS = {
    "BM_LexParse/*": [{"metric": "mbps", "at_least": 50, "why": "#8"},
                      {"linear": LINEAR_SLACK, "why": "#8"}],
    "BM_FullCheck/*": _FULL_CHECK_GOALS,
    "BM_GotoCold/4000": [{"metric": "cpu_ms", "at_most": 20, "why": "#16"}],
    "BM_GotoWarm/2000": [{"metric": "cpu_ms", "at_most": 50, "why": "#8"}],
    "BM_GotoCold/2000": [{"metric": "cpu_ms", "at_most": 50, "why": "#8"}],
    "BM_GotoUnreachableWarm/2000": [{"metric": "cpu_ms", "at_most": 50, "why": "#8"}],
    "BM_GotoUnreachableCold/2000": [{"metric": "cpu_ms", "at_most": 50, "why": "#8"}],
    "keystroke/10000": [{"metric": "p99_ms", "at_most": 5, "why": "#16"}],
    "keystroke/open10": [{"metric": "peak_rss_mib", "at_most": 200, "why": "#8"}],
}

METRICS = {  # name: (how the goal text names it, formatter)
    "cpu_ms": ("CPU", lambda v: fmt_ms(v)),
    "wall_ms": ("wall", lambda v: fmt_ms(v)),
    "p50_ms": ("p50", lambda v: fmt_ms(v)),
    "p99_ms": ("p99", lambda v: fmt_ms(v)),
    "peak_rss_mib": ("peak RSS", lambda v: f"{v:.1f} MiB"),
    "mbps": ("", lambda v: f"{v:.0f} MB/s" if v == int(v) else f"{v:.1f} MB/s"),
}


def log(message):
    print(message, file=sys.stderr, flush=True)


PIN_CPU = None  # the CPU Google Benchmark and whole-process rows run on; None: any


def run_measured(argv, pin=None, stdin=None):
    """Runs argv to completion: (stdout, stderr, exit status, peak RSS in KiB, CPU s, wall s).

    The child is reaped with os.wait4, whose rusage is that one process's (and its waited-for
    children's): RUSAGE_CHILDREN would be the largest of every row so far. CPU is user + system.
    """
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        preexec = (lambda: os.sched_setaffinity(0, {pin})) if pin is not None else None
        stdin_file = open(stdin, "rb") if stdin else subprocess.DEVNULL
        try:
            started = time.monotonic()
            process = subprocess.Popen(argv, stdin=stdin_file, stdout=out, stderr=err,
                                       preexec_fn=preexec)
            _, status, usage = os.wait4(process.pid, 0)
            wall = time.monotonic() - started
        finally:
            if stdin:
                stdin_file.close()
        process.returncode = os.waitstatus_to_exitcode(status)  # reaped: Popen must not wait
        out.seek(0)
        err.seek(0)
        return (out.read().decode(errors="replace"), err.read().decode(errors="replace"),
                process.returncode, usage.ru_maxrss, usage.ru_utime + usage.ru_stime, wall)


def first_line(path, prefix):
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            for line in f:
                if line.startswith(prefix):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "?"


def cmake_cache(build, key):
    try:
        with open(os.path.join(build, "CMakeCache.txt"), encoding="utf-8") as f:
            for line in f:
                if line.startswith(key + ":"):
                    return line.split("=", 1)[1].strip()
    except OSError:
        pass
    return ""


def machine_line(build, load, anchors):
    model = first_line("/proc/cpuinfo", "model name")
    mem = first_line("/proc/meminfo", "MemTotal")
    mem_gib = int(mem.split()[0]) / KIB / KIB if mem != "?" else 0
    compiler = cmake_cache(build, "CMAKE_CXX_COMPILER")
    version = "?"
    if compiler:
        try:
            version = subprocess.run([compiler, "--version"], capture_output=True,
                                     text=True).stdout.splitlines()[0]
        except (OSError, IndexError):
            pass
    build_type = cmake_cache(build, "CMAKE_BUILD_TYPE") or "?"
    # The sources the binaries were built from, which need not be this script's checkout.
    source = cmake_cache(build, "CMAKE_HOME_DIRECTORY") or SOURCE_ROOT
    try:
        commit = subprocess.run(["git", "describe", "--always", "--dirty"], cwd=source,
                                capture_output=True, text=True).stdout.strip() or "?"
    except OSError:
        commit = "?"
    anchor = "ANTLR4 anchor not built"
    if anchors:
        anchor = f"ANTLR4 anchor: antlr4 {package_version('antlr4')}, runtime " \
                 f"{package_version('libantlr4-runtime-dev')}"
    date = datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")
    return (f"Machine: {os.cpu_count()} cores ({model}), {mem_gib:.1f} GiB RAM, "
            f"Linux {platform.release()}; load average at start "
            f"{load[0]:.2f} / {load[1]:.2f} / {load[2]:.2f} (1 / 5 / 15 min); {version}; "
            f"{build_type}; commit {commit}; {anchor}; {date}.")


def package_version(name):
    try:
        return subprocess.run(["dpkg-query", "-W", "-f=${Version}", name], capture_output=True,
                              text=True).stdout.strip() or "?"
    except OSError:
        return "?"


def split_name(name):
    """(prefix, size) of a case name: BM_GotoCold/500/iterations:10 is (BM_GotoCold, 500)."""
    parts = [p for p in name.split("/") if ":" not in p]
    for i, part in enumerate(parts):
        if part.isdigit():
            return "/".join(parts[:i]), int(part)
    return "/".join(parts), None


def lines_label(lines, nbytes):
    if lines < 1000:
        return f"{lines} line{'s' if lines != 1 else ''} ({nbytes:.0f} B)"
    return f"{lines // 1000}k lines ({nbytes / 1000:.0f} KB)"


def side_label(side):
    return f"{side}² ({side * 0.05:.0f} m)"


def fmt_ms(ms):
    if ms >= 100:
        return f"{ms:.0f} ms"
    if ms >= 10:
        return f"{ms:.1f} ms"
    if ms >= 1:
        return f"{ms:.2f} ms"
    return f"{ms * 1000:.0f} µs"


def fmt_mb(kib):
    return f"{kib / KIB:.1f} MiB" if kib else "?"


def to_ms(value, unit):
    return value * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[unit]


# --- rows and goals ---------------------------------------------------------------------------

def new_row(row_id, benchmark, size, **values):
    """A row: what the table shows, the figures goals read (values), and its goals."""
    return {"id": row_id, "benchmark": benchmark, "size": size, "time": "—", "throughput": "—",
            "latency": "—", "rss": "—", "error": None, "values": values, "goals": []}


def error_row(row_id, benchmark, size, message, peak_kib=0):
    r = new_row(row_id, benchmark, size)
    r["error"] = message
    r["rss"] = fmt_mb(peak_kib) if peak_kib else "—"
    return r


def case_id(name):
    """A case's name without Google Benchmark's settings: BM_GotoCold/4000/iterations:10 is
    BM_GotoCold/4000, the id its row has and goals name."""
    return "/".join(p for p in name.split("/") if ":" not in p)


def goals_for(name):
    """The GOALS of a built-in case: its id, or PREFIX/* for every size."""
    prefix, _ = split_name(name)
    return list(GOALS.get(case_id(name), [])) + list(GOALS.get(prefix + "/*", []))


def fmt_limit(metric, limit):
    """A goal's number as the issue wrote it: "20 ms", "50 MiB", "56 MB/s"."""
    unit = {"peak_rss_mib": "MiB", "mbps": "MB/s"}.get(metric, "ms")
    if limit == int(limit):
        return f"{int(limit)} {unit}"
    return METRICS[metric][1](limit)


def evaluate(goal, r, rows_by_id):
    """(goal text, measured text, True / False / None when it cannot be judged)."""
    why = f" ({goal['why']})" if goal.get("why") else ""
    values = r["values"]
    size = values.get("size_key")
    if "linear" in goal:
        slack = goal["linear"]
        base = rows_by_id.get(goal.get("of", r["id"].rsplit("/", 1)[0] + "/1000"))
        text = f"linear (per line ≤ {slack}× 1k){why}"
        if base is None or "ns_per_line" not in values or "ns_per_line" not in base["values"]:
            return text, "—", None
        growth = values["ns_per_line"] / base["values"]["ns_per_line"]
        return text, f"×{growth:.2f} per line vs 1k", growth <= slack
    metric = goal["metric"]
    name, fmt = METRICS[metric]
    value = values.get(metric)
    label = f"{name} " if name else ""
    if "at_most" in goal or "at_least" in goal:
        most = "at_most" in goal
        limit = goal["at_most" if most else "at_least"]
        shown = fmt_limit(metric, limit)
        text = f"{label}{'≤' if most else '≥'} {shown}{why}"
        if value is None:
            return text, "—", None
        return text, fmt(value), value <= limit if most else value >= limit
    of_id = goal["of"].replace("{size}", str(size))
    other = rows_by_id.get(of_id)
    other_name = other["benchmark"] if other else of_id
    if other and other.get("short"):
        other_name = other["short"]
    other_value = other["values"].get(metric) if other and not other["error"] else None
    if "at_most_times" in goal or "at_least_times" in goal:
        most = "at_most_times" in goal
        k = goal["at_most_times" if most else "at_least_times"]
        text = f"{label}{'≤' if most else '≥'} {k}× {other_name}{why}"
        if value is None or not other_value:
            return text, "— (anchor not built)" if other is None else "—", None
        ratio = value / other_value
        return (text, f"{fmt(value)} = ×{ratio:.2f} of {fmt(other_value)}",
                ratio <= k if most else ratio >= k)
    if "speedup_at_least" in goal:
        k = goal["speedup_at_least"]
        text = f"{label}{k}× less than {other_name}{why}"
        if not value or not other_value:
            return text, "— (anchor not built)" if other is None else "—", None
        speedup = other_value / value
        return text, f"{fmt(value)} vs {fmt(other_value)}: ×{speedup:.1f}", speedup >= k
    raise ValueError(f"goal not understood: {goal}")


def judge(rows):
    """Fills each row's goal / measured / met columns."""
    by_id = {r["id"]: r for r in rows if r["id"]}
    for r in rows:
        texts, measured, verdicts = [], [], []
        for goal in r["goals"]:
            text, got, ok = evaluate(goal, r, by_id)
            texts.append(text)
            measured.append(got)
            verdicts.append(ok)
        r["goal"] = "; ".join(texts) if texts else "—"
        if len(verdicts) > 1:  # say which of several goals failed
            measured = [m + (" ✗" if ok is False else "") for m, ok in zip(measured, verdicts)]
        r["measured"] = "; ".join(measured) if measured else "—"
        if r["error"]:
            r["met"] = f"error: {r['error']}"
        elif not verdicts:
            r["met"] = "—"
        elif any(v is False for v in verdicts):
            r["met"] = "**NOT met**"
        elif any(v is None for v in verdicts):
            r["met"] = "not judged"
        else:
            r["met"] = "met"


# --- Google Benchmark -------------------------------------------------------------------------

def parse_benchmark_json(out):
    try:
        return json.loads(out)["benchmarks"], None
    except (ValueError, KeyError):
        return None, "no JSON output"


def google_benchmark(path, name, repetitions):
    """One case as its own process: (median entry or None, error text or None, peak KiB)."""
    argv = [path, f"--benchmark_filter=^{re.escape(name)}$", "--benchmark_format=json",
            f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=true"]
    out, err, code, peak, _, _ = run_measured(argv, PIN_CPU)
    if code != 0:
        return None, f"exit {code}: {err.strip()[-200:]}", peak
    entries, error = parse_benchmark_json(out)
    if error:
        return None, error, peak
    for entry in entries:
        if entry.get("error_occurred"):
            return None, entry.get("error_message", "error"), peak
    for entry in entries:
        if entry.get("aggregate_name") == "median":
            return entry, None, peak
    # One repetition reports the run itself.
    for entry in entries:
        if entry.get("run_type", "iteration") == "iteration":
            return entry, None, peak
    return None, "no result", peak


def list_cases(path):
    out, err, code, _, _, _ = run_measured([path, "--benchmark_list_tests=true"])
    if code != 0:
        raise RuntimeError(f"{path} --benchmark_list_tests: exit {code}: {err.strip()}")
    return [line.strip() for line in out.splitlines() if line.strip()]


def family_timings(path, names, repetitions):
    """Medians of every case in `names`, one process, repetitions randomly interleaved.

    The linear-growth goal compares the 1k case with the 100k one. Run minutes apart, they
    measured this VM's speed as much as the code (a core's speed moved 1.5x within a run);
    interleaved in one process, a drift slows every size alike. Returns {name: entry}, or
    {name: error text} for a failed case.
    """
    pattern = "^(" + "|".join(re.escape(n) for n in names) + ")$"
    argv = [path, f"--benchmark_filter={pattern}", "--benchmark_format=json",
            f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=true",
            "--benchmark_enable_random_interleaving=true"]
    out, err, code, _, _, _ = run_measured(argv, PIN_CPU)
    if code != 0:
        return {n: f"exit {code}: {err.strip()[-200:]}" for n in names}
    entries, error = parse_benchmark_json(out)
    if error:
        return {n: error for n in names}
    result = {}
    for entry in entries:
        name = entry.get("run_name", entry.get("name"))
        if entry.get("error_occurred"):
            result[name] = entry.get("error_message", "error")
        elif entry.get("aggregate_name") == "median" or (
                repetitions == 1 and entry.get("run_type", "iteration") == "iteration"):
            result[name] = entry
    return {n: result.get(n, "no result") for n in names}


def peak_rss(path, name):
    """The peak RSS of one case in a process of its own (one short repetition)."""
    argv = [path, f"--benchmark_filter=^{re.escape(name)}$", "--benchmark_repetitions=1",
            "--benchmark_min_time=0.05", "--benchmark_format=json"]
    return run_measured(argv, PIN_CPU)[3]


def throughput_rows(path, repetitions, only, labels=None, goals=None, short=None):
    """Rows of a benchmark over source sizes (bytes/s and per_line counters), sizes interleaved."""
    labels = labels or LABELS
    rows = []
    cases = [n for n in list_cases(path) if not only or re.search(only, n)]
    families = {}
    for name in cases:
        families.setdefault(split_name(name)[0], []).append(name)
    timings = {}
    for prefix, names in families.items():
        log(f"  {prefix} ({len(names)} sizes, interleaved)")
        timings.update(family_timings(path, names, repetitions))
    for name in cases:
        prefix, lines = split_name(name)
        peak = peak_rss(path, name)
        entry = timings[name]
        label = labels.get(prefix, prefix)
        if isinstance(entry, str):
            r = error_row(case_id(name), label, f"{lines} lines", entry, peak)
        else:
            ms = to_ms(entry["cpu_time"], entry["time_unit"])
            mbps = entry["bytes_per_second"] / 1e6
            nbytes = entry["bytes_per_second"] * ms / 1000
            ns_per_line = entry["per_line"] * 1e9
            r = new_row(case_id(name), label, lines_label(lines, nbytes), cpu_ms=ms, mbps=mbps,
                        ns_per_line=ns_per_line, peak_rss_mib=peak / KIB, size_key=lines)
            r["time"] = fmt_ms(ms)
            r["throughput"] = f"{mbps:.1f} MB/s ({ns_per_line:.0f} ns/line)"
            if "tree_bytes_per_line" in entry:  # what a parse keeps (frontend_bench.cpp)
                r["throughput"] += (f"; keeps {entry['tree_bytes_per_line']:.0f} B/line of tree, "
                                    f"{entry['token_bytes_per_line']:.0f} B/line of tokens")
            r["rss"] = fmt_mb(peak)
        r["goals"] = (goals or {}).get(prefix, []) + goals_for(name)
        if short and prefix in short:
            r["short"] = short[prefix].replace("{size}", lines_label(lines, 0).split(" (")[0])
        rows.append(r)
    return rows


def map_rows(path, repetitions, only, labels=None, goals=None):
    """Rows of a benchmark over map sizes, each case in a process of its own."""
    labels = labels or LABELS
    rows = []
    for name in list_cases(path):
        if only and not re.search(only, name):
            continue
        log(f"  {name}")
        prefix, side = split_name(name)
        size = side_label(side) if side else side_label(2000)
        entry, error, peak = google_benchmark(path, name, repetitions)
        label = labels.get(prefix, prefix)
        if error:
            r = error_row(case_id(name), label, size, error, peak)
        else:
            ms = to_ms(entry["cpu_time"], entry["time_unit"])
            r = new_row(case_id(name), label, size, cpu_ms=ms, peak_rss_mib=peak / KIB,
                        size_key=side)
            r["time"] = fmt_ms(ms)
            r["rss"] = fmt_mb(peak)
        r["goals"] = (goals or {}).get(prefix, []) + goals_for(name)
        rows.append(r)
    return rows


# --- the language server's keystroke bench ----------------------------------------------------

def keystroke_rows(bench, server, keystrokes, only):
    rows = []
    for case in ("1000", "10000", "100000", "open10", "oneline"):
        label = ("ten 10k-line documents open (language server)" if case == "open10" else
                 "every request on one 100 000-statement line (rcl-lsp)" if case == "oneline" else
                 "keystroke → diagnostics (rcl-lsp over stdio)")
        row_id = f"keystroke/{case}"
        if only and not re.search(only, row_id):
            continue
        log(f"  {row_id}")
        out, err, code, _, _, _ = run_measured([bench, server, str(keystrokes), f"--case={case}",
                                                "--json"])
        try:
            result = json.loads(out.strip().splitlines()[-1])
        except (ValueError, IndexError):
            result = None
        over_bound = case == "oneline" and result is not None and not result.get("within_bound")
        if (code != 0 and not over_bound) or result is None:
            rows.append(error_row(row_id, label, case, f"exit {code}: {err.strip()[-200:]}"))
            continue
        peak = result["server_peak_rss_kb"]
        if case == "oneline":
            # The bench's own bound on every request's server CPU (it exits 1 when one is over).
            slowest = max(result["requests"].items(), key=lambda kv: kv[1]["server_cpu_ms"])
            r = new_row(row_id, label, f"1 line, {result['statements']} statements "
                                       f"({result['bytes'] / 1e6:.1f} MB)",
                        cpu_ms=result["max_server_cpu_ms"], peak_rss_mib=peak / KIB)
            r["time"] = f"worst {fmt_ms(result['max_server_cpu_ms'])} server CPU ({slowest[0]})"
            r["rss"] = fmt_mb(peak)
            r["goals"] = [{"metric": "cpu_ms", "at_most": result["bound_ms"], "why": "#16"}]
            rows.append(r)
            continue
        if case == "open10":
            r = new_row(row_id, label, "10 × 10k lines", peak_rss_mib=peak / KIB)
            r["rss"] = f"{fmt_mb(peak)} (idle {fmt_mb(result['server_rss_before_kb'])})"
        else:
            lines = result["lines"]
            r = new_row(row_id, label, lines_label(lines, result["bytes"]),
                        cpu_ms=result["server_cpu_ms_per_keystroke"], p50_ms=result["p50_ms"],
                        p99_ms=result["p99_ms"], peak_rss_mib=peak / KIB, size_key=lines)
            r["time"] = f"{fmt_ms(result['server_cpu_ms_per_keystroke'])} server CPU"
            r["latency"] = (f"{fmt_ms(result['p50_ms'])} / {fmt_ms(result['p99_ms'])} "
                            f"({result['keystrokes']} keystrokes)")
            r["rss"] = fmt_mb(peak)
        r["goals"] = goals_for(row_id)
        rows.append(r)
    return rows


# --- suite files ------------------------------------------------------------------------------

class Context:
    """What suite files' placeholders expand to."""

    def __init__(self, build, anchors, workdir):
        self.build = build
        self.anchors = anchors
        self.workdir = workdir
        self.programs = {}
        self.binaries = None

    def find_binary(self, name):
        """{bin:NAME}: the executable NAME anywhere in the build dir (CMake folders aside), so a
        suite survives a program moving between folders."""
        if self.binaries is None:
            self.binaries = {}
            for folder, dirs, files in os.walk(self.build):
                dirs[:] = [d for d in dirs if d != "CMakeFiles" and not d.startswith(".")]
                for f in files:
                    path = os.path.join(folder, f)
                    if f not in self.binaries and os.access(path, os.X_OK):
                        self.binaries[f] = path
        if name not in self.binaries:
            raise MissingPart(f"{name} not built in {self.build}")
        return self.binaries[name]

    def program(self, lines):
        """{program:N}: a file holding the generated N-line program (rcl-bench-program)."""
        if lines not in self.programs:
            writer = os.path.join(self.build, PROGRAM_WRITER)
            if not os.access(writer, os.X_OK):
                raise MissingPart(f"{PROGRAM_WRITER} not built")
            path = os.path.join(self.workdir, f"program-{lines}.rcl")
            with open(path, "wb") as f:
                subprocess.run([writer, str(lines)], stdout=f, check=True)
            self.programs[lines] = path
        return self.programs[lines]

    def expand(self, text):
        def one(match):
            key, _, arg = match.group(1).partition(":")
            if key == "build":
                return self.build
            if key == "source":
                return SOURCE_ROOT
            if key == "tmp":
                return self.workdir
            if key == "anchors":
                if not self.anchors:
                    raise MissingPart("anchor not built (tests/bench/anchors/build.sh)")
                return self.anchors
            if key == "bin":
                return self.find_binary(arg)
            if key == "program":
                return self.program(int(arg))
            raise ValueError(f"unknown placeholder {{{match.group(1)}}}")
        return re.sub(r"\{([a-z]+(?::[^}]*)?)\}", one, text)


class MissingPart(Exception):
    pass


def process_row(spec, context, repetitions):
    """A whole process, run `repetitions` times after one warm-up run: medians of its CPU time
    (user + system) and wall time, and its peak RSS (median)."""
    row_id, label, size = spec["id"], spec["label"], spec.get("size", "—")
    try:
        argv = [context.expand(a) for a in spec["argv"]]
        stdin = context.expand(spec["stdin"]) if spec.get("stdin") else None
    except MissingPart as missing:
        r = error_row(row_id, label, size, None)
        r["error"] = None
        r["skipped"] = str(missing)
        return r
    expected = spec.get("exit", [0])
    runs = spec.get("repetitions", repetitions)
    cpu, wall, peak = [], [], []
    for i in range(runs + 1):
        out, err, code, kib, cpu_s, wall_s = run_measured(argv, PIN_CPU, stdin)
        if code not in expected:
            return error_row(row_id, label, size, f"exit {code}: {(err or out).strip()[-200:]}",
                             kib)
        if i == 0:
            continue  # warm-up: the page cache and the dynamic loader's files
        cpu.append(cpu_s * 1000)
        wall.append(wall_s * 1000)
        peak.append(kib)
    values = {"cpu_ms": statistics.median(cpu), "wall_ms": statistics.median(wall),
              "peak_rss_mib": statistics.median(peak) / KIB}
    if spec.get("bytes_of"):
        nbytes = os.path.getsize(context.expand(spec["bytes_of"]))
        values["mbps"] = nbytes / 1e6 / (values["cpu_ms"] / 1000)
    r = new_row(row_id, label, size, **values)
    r["time"] = f"{fmt_ms(values['cpu_ms'])} ({fmt_ms(values['wall_ms'])} wall)"
    if "mbps" in values:
        r["throughput"] = f"{values['mbps']:.1f} MB/s"
    r["rss"] = fmt_mb(statistics.median(peak))
    return r


def reported_rows(spec, context):
    """A program that prints its own rows: one JSON object a line with "rcl_bench_row": 1."""
    try:
        argv = [context.expand(a) for a in spec["argv"]]
    except MissingPart as missing:
        r = error_row(spec.get("id", ""), spec.get("label", " ".join(spec["argv"])), "—", None)
        r["error"] = None
        r["skipped"] = str(missing)
        return [r]
    out, err, code, kib, _, _ = run_measured(argv, PIN_CPU if spec.get("pin", True) else None)
    rows = []
    for line in out.splitlines():
        line = line.strip()
        if not line.startswith("{"):
            continue
        try:
            data = json.loads(line)
        except ValueError:
            continue
        if data.get("rcl_bench_row") != 1:
            continue
        values = {k: data[k] for k in METRICS if k in data}
        if "peak_rss_kb" in data:
            values["peak_rss_mib"] = data["peak_rss_kb"] / KIB
        r = new_row(data.get("id"), data["label"], data.get("size", "—"), **values)
        r["time"] = data.get("time") or (fmt_ms(values["cpu_ms"]) if "cpu_ms" in values else "—")
        if "wall_ms" in values and not data.get("time"):
            r["time"] += f" ({fmt_ms(values['wall_ms'])} wall)" if "cpu_ms" in values else \
                fmt_ms(values["wall_ms"]) + " wall"
        r["throughput"] = data.get("throughput", "—")
        if "p50_ms" in values and "p99_ms" in values:
            r["latency"] = f"{fmt_ms(values['p50_ms'])} / {fmt_ms(values['p99_ms'])}"
        r["rss"] = fmt_mb(data["peak_rss_kb"]) if "peak_rss_kb" in data else "?"
        r["goals"] = data.get("goals", [])
        r["error"] = data.get("error")
        rows.append(r)
    if code != 0 or not rows:
        rows.append(error_row(spec.get("id", ""), spec.get("label", argv[0]), "—",
                              f"exit {code}: {err.strip()[-200:] or 'no rows printed'}", kib))
    return rows


def suite_rows(path, context, args):
    with open(path, encoding="utf-8") as f:
        suite = json.load(f)
    rows = []
    for spec in suite.get("google_benchmark", []):
        try:
            binary = context.expand(spec["binary"])
        except MissingPart as missing:
            r = error_row("", spec.get("label", spec["binary"]), "—", None)
            r["error"] = None
            r["skipped"] = str(missing)
            rows.append(r)
            continue
        log(f"  {os.path.basename(binary)}")
        kind = throughput_rows if spec.get("sizes") == "lines" else map_rows
        extra = {"short": spec.get("short", {})} if kind is throughput_rows else {}
        rows += kind(binary, args.repetitions, args.only, labels=spec.get("labels", {}),
                     goals=spec.get("goals", {}), **extra)
    for spec in suite.get("process", []):
        if args.only and not re.search(args.only, spec["id"]):
            continue
        log(f"  {spec['id']}")
        r = process_row(spec, context, args.repetitions)
        r["goals"] = spec.get("goals", [])
        if spec.get("short"):
            r["short"] = spec["short"]
        rows.append(r)
    for spec in suite.get("rows", []):
        if args.only and not re.search(args.only, spec.get("id", "") + " " + spec.get("label", "")):
            continue
        log(f"  {spec.get('id') or spec['argv'][0]}")
        rows += reported_rows(spec, context)
    return suite.get("order", 50), rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build", nargs="?", default="build", help="build directory (default: build)")
    parser.add_argument("--anchors", help="the ANTLR4 anchor's build directory (default: "
                        "build-anchors at the repository root, when it is there)")
    parser.add_argument("--repetitions", type=int, default=5,
                        help="Google Benchmark repetitions and whole-process runs; medians shown")
    parser.add_argument("--keystrokes", type=int, default=200,
                        help="keystrokes per document (a quarter of them at 100k lines)")
    parser.add_argument("--only", help="run only the rows whose benchmark name or id matches")
    parser.add_argument("--suite", help="run only the suite files whose path under tests/bench "
                        "matches (e.g. startup), and none of the built-in rows; only what those "
                        "suites name must be built")
    parser.add_argument("--cpu", type=int, default=0,
                        help="CPU the Google Benchmark rows are pinned to (-1: not pinned)")
    parser.add_argument("--table-only", action="store_true",
                        help="print the table, not the whole of docs/performance.md")
    parser.add_argument("--output", help="write the document to this file (at the end, only "
                        "when every row ran) instead of stdout, e.g. docs/performance.md")
    args = parser.parse_args()
    if args.suite and args.output:
        log("--suite runs part of the table: it is printed, never written over --output")
        return 2
    build = os.path.abspath(args.build)
    global PIN_CPU
    PIN_CPU = args.cpu if args.cpu >= 0 else None
    if PIN_CPU is not None and PIN_CPU not in os.sched_getaffinity(0):
        log(f"--cpu {PIN_CPU}: this process may not run there (CPUs {sorted(os.sched_getaffinity(0))})")
        return 2

    builtin = not args.suite
    missing = [p for p in (FRONTEND, MOTION, VERIFY, KEYSTROKE, SERVER, PROGRAM_WRITER)
               if builtin and not os.access(os.path.join(build, p), os.X_OK)]
    if missing:
        log(f"not built in {build}: {', '.join(missing)} (ninja -C {build} rcl-bench-frontend "
            "rcl-bench-program rcl-bench-motion rcl-bench-verify rcl-lsp rcl-lsp-keystroke-bench)")
        return 2
    anchors = args.anchors or os.path.join(SOURCE_ROOT, "build-anchors")
    anchors = os.path.abspath(anchors) if os.path.isdir(anchors) else None
    if args.anchors and not anchors:
        log(f"--anchors {args.anchors}: no such directory (tests/bench/anchors/build.sh)")
        return 2

    load = os.getloadavg()
    started = time.monotonic()
    header = machine_line(build, load, anchors)
    sections = []  # (order, rows)
    with tempfile.TemporaryDirectory(prefix="rcl-bench-") as workdir:
        context = Context(build, anchors, workdir)
        if builtin:
            log("front end")
            sections.append((10, throughput_rows(os.path.join(build, FRONTEND),
                                                 args.repetitions, args.only)))
            log("language server")
            sections.append((40, keystroke_rows(os.path.join(build, KEYSTROKE),
                                                os.path.join(build, SERVER), args.keystrokes,
                                                args.only)))
            log("motion")
            sections.append((60, map_rows(os.path.join(build, MOTION), args.repetitions,
                                          args.only)))
            log("verifier")
            sections.append((70, map_rows(os.path.join(build, VERIFY), args.repetitions,
                                          args.only)))
        for path in sorted(glob.glob(os.path.join(HERE, "**", "*.suite.json"), recursive=True)):
            if args.suite and not re.search(args.suite, os.path.relpath(path, HERE)):
                continue
            log(f"suite {os.path.relpath(path, SOURCE_ROOT)}")
            sections.append(suite_rows(path, context, args))
    end_load = os.getloadavg()
    rows = [r for _, section in sorted(sections, key=lambda s: s[0]) for r in section]
    judge(rows)

    table = [header, "",
             "| benchmark | size | time (CPU, median) | throughput | p50 / p99 | peak RSS | goal | "
             "measured | met |",
             "|---|---|---|---|---|---|---|---|---|"]
    skipped = []
    for r in rows:
        if r.get("skipped"):
            skipped.append(f"{r['benchmark']}: {r['skipped']}")
            continue
        cells = [r["benchmark"], r["size"], r["time"], r["throughput"], r["latency"], r["rss"],
                 r["goal"], r["measured"], r["met"]]
        table.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    table.append("")
    table.append(
        f"Median of {args.repetitions} repetitions of Google Benchmark's CPU time, and of "
        f"{args.repetitions} runs of each whole process after one warm-up (CPU = user + system "
        f"of that process; wall time beside it); MB/s is 10⁶ bytes of source per CPU second; "
        f"linear: time per line at most {LINEAR_SLACK}× the 1k-line document's. "
        f"{'Benchmark and whole-process rows pinned to CPU ' + str(PIN_CPU) if PIN_CPU is not None else 'Not pinned'}; "
        f"keystroke rows not pinned. Peak RSS: the process's own (wait4), the server's VmHWM for "
        f"the language server. Keystrokes: wall-clock round trips, time is the server's CPU per "
        f"keystroke. Goals: (#16) issue 16, (#8) issue 8's floors that #16 did not replace. "
        f"Load average at the end {end_load[0]:.2f}; {time.monotonic() - started:.0f} s in all.")
    if skipped:
        table.append("")
        table.append("Not run: " + "; ".join(sorted(set(skipped))) + ".")
    document = "\n".join(table) if args.table_only else render_document("\n".join(table))
    failed = [r for r in rows if r["error"]]
    if args.output and not failed:
        with open(args.output, "w", encoding="utf-8") as f:
            f.write(document + "\n")
        log(f"wrote {args.output}")
    else:
        if args.output:
            log(f"{len(failed)} rows failed: {args.output} left as it was; the table follows")
        print(document)
    return 1 if failed else 0


def render_document(table):
    """docs/performance.md: the hand-written text around the table is kept in
    tests/bench/performance.md.in; the table replaces its @TABLE@ line."""
    with open(os.path.join(HERE, "performance.md.in"), encoding="utf-8") as f:
        template = f.read()
    if "@TABLE@" not in template:
        raise RuntimeError("tests/bench/performance.md.in has no @TABLE@ line")
    return template.replace("@TABLE@", table)


if __name__ == "__main__":
    sys.exit(main())
