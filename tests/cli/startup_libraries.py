#!/usr/bin/env python3
"""What rclc loads (issue 16): rclc, which runs check, cfg, compile, format, feedback and prompt,
maps none of the verifier's libraries (FCL, OMPL, OctoMap, urdfdom, Boost, libpng, libcurl);
rclc-world, which runs verify, run, feedback --world and prompt --world, maps the verifier but
not libcurl; rclc-repair maps libcurl. A subcommand that needs the world runs in rclc-world and
one that does not never starts it (LD_DEBUG=libs lists what each process loads). rcl-lsp maps
none of the verifier's libraries either: its rcl.runtimeVerify runs the verifier in rclc-world
(lsp/server/runtime_verify.h), and a whole session (initialize, a document with world object
completion, shutdown) loads none of them.
Run: startup_libraries.py RCLC RCLC_WORLD RCLC_REPAIR SOURCE_DIR RCL_LSP"""
import json
import os
import re
import subprocess
import sys
import tempfile

FAILURES = []
VERIFIER = ("libfcl", "libompl", "liboctomap", "liburdfdom", "libboost", "libccd", "libpng",
            "libcurl", "libconsole_bridge", "libtinyxml")


def expect(ok, what):
    if not ok:
        FAILURES.append(what)


def mapped(executable):
    out = subprocess.run(["ldd", executable], capture_output=True, text=True, check=True).stdout
    return {line.split()[0] for line in out.splitlines() if line.strip()}


def loaded(argv):
    """The shared objects every process of `argv` loads (an exec'ed part included)."""
    env = dict(os.environ, LD_DEBUG="libs")
    err = subprocess.run(argv, capture_output=True, text=True, env=env, timeout=120).stderr
    return set(re.findall(r"calling init: (\S+)", err))


def frame(message):
    body = json.dumps(message).encode()
    return b"Content-Length: %d\r\n\r\n%s" % (len(body), body)


def lsp_session(world):
    """initialize (with the world for completion), a document, a completion inside a string
    (which reads the world's object names), shutdown and exit."""
    uri = "file:///tmp/startup-libraries/a.rcl"
    messages = [
        {"jsonrpc": "2.0", "id": 1, "method": "initialize",
         "params": {"processId": None, "rootUri": None, "capabilities": {},
                    "initializationOptions": {"rcl": {"world": world}}}},
        {"jsonrpc": "2.0", "method": "initialized", "params": {}},
        {"jsonrpc": "2.0", "method": "textDocument/didOpen",
         "params": {"textDocument": {"uri": uri, "languageId": "rcl", "version": 1,
                                     "text": "slam;\ngrasp \"\";\n"}}},
        {"jsonrpc": "2.0", "id": 2, "method": "textDocument/completion",
         "params": {"textDocument": {"uri": uri}, "position": {"line": 1, "character": 7}}},
        {"jsonrpc": "2.0", "id": 3, "method": "shutdown"},
        {"jsonrpc": "2.0", "method": "exit"},
    ]
    return b"".join(frame(m) for m in messages)


def main():
    rclc, world_part, repair_part, source, server = sys.argv[1:6]
    world = os.path.join(source, "examples", "world", "rcl-world.yaml")
    program = os.path.join(source, "examples", "programs", "fetch_bottle.rcl")

    libs = mapped(rclc)
    for lib in libs:
        expect(not lib.startswith(VERIFIER), f"rclc maps {lib}")
    world_libs = mapped(world_part)
    expect(any(l.startswith("libfcl") for l in world_libs), "rclc-world maps FCL")
    expect(not any(l.startswith("libcurl") for l in world_libs), "rclc-world does not map libcurl")
    expect(any(l.startswith("libcurl") for l in mapped(repair_part)), "rclc-repair maps libcurl")

    with tempfile.TemporaryDirectory() as tmp:
        one = os.path.join(tmp, "one.rcl")
        with open(one, "w") as f:
            f.write("slam;\n")
        for argv in (["check", one], ["format", one], ["cfg", one], ["compile", one],
                     ["feedback", one], ["prompt"], ["--help"], ["verify", "--help"]):
            inits = loaded([rclc, *argv])
            heavy = sorted(i for i in inits if os.path.basename(i).startswith(VERIFIER))
            expect(not heavy, f"rclc {' '.join(argv)} loads {heavy}")
            expect(inits, f"LD_DEBUG=libs reported nothing for rclc {' '.join(argv)}")
        for argv in (["verify", program, "--world", world], ["feedback", program, "--world", world],
                     ["prompt", "--world", world]):
            inits = loaded([rclc, *argv])
            expect(any(os.path.basename(i).startswith("libfcl") for i in inits),
                   f"rclc {' '.join(argv)} runs in rclc-world")
            expect(not any(os.path.basename(i).startswith("libcurl") for i in inits),
                   f"rclc {' '.join(argv)} does not load libcurl")

    for lib in mapped(server):
        expect(not lib.startswith(VERIFIER), f"rcl-lsp maps {lib}")
    env = dict(os.environ, LD_DEBUG="libs")
    session = subprocess.run([server], input=lsp_session(world), capture_output=True, env=env,
                             timeout=120)
    inits = set(re.findall(r"calling init: (\S+)", session.stderr.decode(errors="replace")))
    heavy = sorted(i for i in inits if os.path.basename(i).startswith(VERIFIER))
    expect(session.returncode == 0, f"rcl-lsp exited {session.returncode}")
    expect(inits, "LD_DEBUG=libs reported nothing for rcl-lsp")
    expect(not heavy, f"an rcl-lsp session with world completion loads {heavy}")
    expect(b"bottle" in session.stdout,
           "rcl-lsp completes the example world's object names (bottle; the text has none)")

    for failure in FAILURES:
        print("FAIL:", failure)
    print(f"{len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
