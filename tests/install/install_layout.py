#!/usr/bin/env python3
"""The installed layout works: `cmake --install` into a temporary prefix puts rclc, rcl-lsp and
rcl-mcp in BINDIR and rclc's parts in PARTSDIR, and the installed rclc runs every subcommand,
the verifier's ones through its parts, from there alone (the build tree moved away cannot be
what it finds). The installed rcl-lsp runs rcl.runtimeVerify through the installed rclc-world
too (lsp/server/runtime_verify.h), and says so when that part is missing.
Run: install_layout.py CMAKE BUILD_DIR SOURCE_DIR BINDIR PARTSDIR"""
import json
import os
import subprocess
import sys
import tempfile

FAILURES = []


def expect(ok, what, run=None):
    if not ok:
        detail = "" if run is None else (f"\n  exit {run.returncode}\n  stdout: {run.stdout[:400]!r}"
                                         f"\n  stderr: {run.stderr[:400]!r}")
        FAILURES.append(what + detail)


def frame(message):
    body = json.dumps(message).encode()
    return b"Content-Length: %d\r\n\r\n%s" % (len(body), body)


def replies(out):
    """The JSON bodies of rcl-lsp's Content-Length frames."""
    messages = []
    while out:
        header, _, rest = out.partition(b"\r\n\r\n")
        length = int(header.split(b":")[1])
        messages.append(json.loads(rest[:length]))
        out = rest[length:]
    return messages


def runtime_verify(lsp, program, world):
    """The reply to rcl.runtimeVerify of `program` (its text) against `world`, and the run."""
    uri = "file:///tmp/install-layout/v.rcl"
    session = b"".join(frame(m) for m in (
        {"jsonrpc": "2.0", "id": 1, "method": "initialize",
         "params": {"processId": None, "rootUri": None, "capabilities": {}}},
        {"jsonrpc": "2.0", "method": "initialized", "params": {}},
        {"jsonrpc": "2.0", "method": "textDocument/didOpen",
         "params": {"textDocument": {"uri": uri, "languageId": "rcl", "version": 1,
                                     "text": program}}},
        {"jsonrpc": "2.0", "id": 2, "method": "workspace/executeCommand",
         "params": {"command": "rcl.runtimeVerify", "arguments": [uri, world]}},
        {"jsonrpc": "2.0", "id": 3, "method": "shutdown"},
        {"jsonrpc": "2.0", "method": "exit"}))
    p = subprocess.run([lsp], input=session, capture_output=True, timeout=240)
    reply = next((m for m in replies(p.stdout) if m.get("id") == 2), {})
    return reply, p


def main():
    cmake, build, source, bindir, partsdir = sys.argv[1:6]
    world = os.path.join(source, "examples", "world", "rcl-world.yaml")
    fetch = os.path.join(source, "examples", "programs", "fetch_bottle.rcl")
    with tempfile.TemporaryDirectory() as tmp:
        prefix = os.path.join(tmp, "usr")
        r = subprocess.run([cmake, "--install", build, "--prefix", prefix],
                           capture_output=True, text=True, timeout=240)
        expect(r.returncode == 0, "cmake --install succeeds", r)
        for name in ("rclc", "rcl-lsp", "rcl-mcp"):
            expect(os.access(os.path.join(prefix, bindir, name), os.X_OK), f"{bindir}/{name}")
        for name in ("rclc-world", "rclc-repair"):
            expect(os.access(os.path.join(prefix, partsdir, name), os.X_OK), f"{partsdir}/{name}")
        rclc = os.path.join(prefix, bindir, "rclc")

        def run(*args):
            return subprocess.run([rclc, *args], capture_output=True, text=True, timeout=240)

        r = run("check", fetch)
        expect(r.returncode == 0, "the installed rclc checks", r)
        r = run("verify", fetch, "--world", world, "--format", "json")
        expect(r.returncode == 0 and json.loads(r.stdout or "{}").get("status") == "suspended",
               "the installed rclc verifies through its installed part", r)
        r = run("feedback", fetch, "--world", world)
        expect(r.returncode == 0, "feedback --world through the part", r)
        r = run("repair", "--help")
        expect(r.returncode == 0 and "--endpoint" in r.stdout, "repair --help", r)

        lsp = os.path.join(prefix, bindir, "rcl-lsp")
        with open(fetch, encoding="utf-8") as f:
            program = f.read()
        reply, p = runtime_verify(lsp, program, world)
        expect(p.returncode == 0 and reply.get("result", {}).get("status") == "suspended"
               and reply["result"].get("world") == world and "<svg" in reply["result"].get("svg", ""),
               f"the installed rcl-lsp's rcl.runtimeVerify runs the installed rclc-world: "
               f"{json.dumps(reply)[:300]}")

        # A part that is missing is a clear error, not a crash or a silent fallback.
        part = os.path.join(prefix, partsdir, "rclc-world")
        os.rename(part, part + ".away")
        reply, p = runtime_verify(lsp, program, world)
        message = reply.get("error", {}).get("message", "")
        expect(p.returncode == 0 and f"cannot run {part}" in message
               and "installed completely" in message,
               f"rcl-lsp without its part: rcl.runtimeVerify names it: {json.dumps(reply)[:300]}")
        r = run("verify", fetch, "--world", world)
        expect(r.returncode == 2 and "rclc-world" in r.stderr and "cannot run" in r.stderr,
               "a missing part: exit 2 naming it", r)
        r = run("check", fetch)
        expect(r.returncode == 0, "check needs no part", r)
        # rclc found through a symbolic link still finds its parts beside the real file.
        os.rename(part + ".away", part)
        link = os.path.join(tmp, "rclc-link")
        os.symlink(rclc, link)
        r = subprocess.run([link, "verify", fetch, "--world", world], capture_output=True,
                           text=True, timeout=240)
        expect(r.returncode == 0 and "status: suspended" in r.stdout,
               "rclc run through a symbolic link", r)

    for failure in FAILURES:
        print("FAIL:", failure)
    print(f"{len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
