#!/usr/bin/env python3
"""The Debian package works as installed: `cpack -G DEB` builds it from this build directory,
`dpkg -x` unpacks it into a temporary root (no root rights, nothing touches the system), and
from that root alone
  - the package's control data names it and its library dependencies (dpkg-shlibdeps ran);
  - it holds rclc and its parts, rcl-lsp, rcl-mcp, the man pages, the bash and zsh completions,
    the Neovim and Emacs runtime files (and the .vsix, when the build has made it);
  - the installed `rclc check` reports the LLM-written example's errors (exit 1, its codes) and
    passes the corrected one (exit 0); `rclc verify` runs through the installed part;
  - the installed rcl-lsp answers an `initialize` request with its capabilities and name, links
    its diagnostics' codes to the packaged docs/diagnostics.md, runs rcl.runtimeVerify through
    the packaged rclc-world, and shuts down cleanly;
  - the installed bash completion completes subcommands, options and option values
    (the zsh one is loaded in a real zsh by zsh_completion.py, ctest install/zsh_completion);
  - every man page renders without a warning (groff via man, when installed).
Run: package_deb.py CPACK BUILD_DIR SOURCE_DIR CMAKE WITH_VSIX (1: build target rcl-package-vsix
first, and the package must hold it)"""
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile

FAILURES = []


def expect(ok, what, run=None):
    if not ok:
        detail = "" if run is None else (f"\n  exit {run.returncode}\n  stdout: {run.stdout[:600]!r}"
                                         f"\n  stderr: {run.stderr[:600]!r}")
        FAILURES.append(what + detail)
    return ok


def lsp_message(payload):
    body = json.dumps(payload).encode()
    return b"Content-Length: %d\r\n\r\n" % len(body) + body


def lsp_replies(data):
    """The JSON messages of an LSP byte stream (Content-Length framing)."""
    out = []
    while data:
        head, sep, rest = data.partition(b"\r\n\r\n")
        if not sep:
            break
        length = next(int(line.split(b":")[1]) for line in head.split(b"\r\n")
                      if line.lower().startswith(b"content-length:"))
        out.append(json.loads(rest[:length]))
        data = rest[length:]
    return out


def main():
    cpack, build, source, cmake, with_vsix = sys.argv[1:6]
    with_vsix = with_vsix == "1"
    if with_vsix:
        r = subprocess.run([cmake, "--build", build, "--target", "rcl-package-vsix"],
                           capture_output=True, text=True, timeout=600)
        if not expect(r.returncode == 0, "the package's .vsix builds", r):
            return
    llm = os.path.join(source, "examples", "programs", "fetch_bottle_llm.rcl")
    fetch = os.path.join(source, "examples", "programs", "fetch_bottle.rcl")
    world = os.path.join(source, "examples", "world", "rcl-world.yaml")
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out")
        r = subprocess.run([cpack, "-G", "DEB", "-B", out, "--config",
                            os.path.join(build, "CPackConfig.cmake")],
                           capture_output=True, text=True, timeout=600, cwd=build)
        debs = glob.glob(os.path.join(out, "*.deb"))
        if not expect(r.returncode == 0 and len(debs) == 1, "cpack -G DEB builds one .deb", r):
            return
        deb = debs[0]
        r = subprocess.run(["dpkg-deb", "--field", deb, "Package", "Version", "Depends"],
                           capture_output=True, text=True)
        fields = dict(line.split(": ", 1) for line in r.stdout.splitlines() if ": " in line)
        expect(fields.get("Package") == "rcl", "the package is named rcl", r)
        expect("libc6" in fields.get("Depends", "") and "libcurl" in fields.get("Depends", ""),
               "Depends comes from dpkg-shlibdeps (libc6, libcurl for rclc-repair)", r)

        root = os.path.join(tmp, "root")
        r = subprocess.run(["dpkg", "-x", deb, root], capture_output=True, text=True)
        if not expect(r.returncode == 0, "dpkg -x unpacks the package", r):
            return
        usr = os.path.join(root, "usr")
        for f in ("bin/rclc", "bin/rcl-lsp", "bin/rcl-mcp", "libexec/rcl/rclc-world",
                  "libexec/rcl/rclc-repair"):
            expect(os.access(os.path.join(usr, f), os.X_OK), f"/usr/{f} is an executable")
        for name in ("rclc", "rcl-lsp", "rcl-mcp"):
            for f in (f"share/man/man1/{name}.1.gz", f"share/bash-completion/completions/{name}",
                      f"share/zsh/vendor-completions/_{name}"):
                expect(os.path.isfile(os.path.join(usr, f)), f"/usr/{f} is packaged")
        nvim = os.path.join(usr, "share/nvim/site/pack/rcl/start/rcl")
        for f in ("ftdetect/rcl.vim", "ftplugin/rcl.vim", "indent/rcl.vim", "syntax/rcl.vim",
                  "lua/rcl/init.lua"):
            expect(os.path.isfile(os.path.join(nvim, f)), f"the Neovim runtime file {f}")
        expect(os.path.isfile(os.path.join(usr, "share/emacs/site-lisp/rcl-mode.el")),
               "the Emacs rcl-mode.el")
        if with_vsix:
            vsix = os.path.join(usr, "share/rcl/rcl.vsix")
            expect(os.path.isfile(vsix), "the built .vsix is packaged")
            import zipfile
            with zipfile.ZipFile(vsix) as z:
                names = z.namelist()
            expect("extension/dist/extension.js" in names and
                   not any(n.startswith("extension/server/") for n in names),
                   "the packaged .vsix has the extension and no bundled server")

        # Nothing of the build tree may be what the installed binaries find.
        env = {"PATH": os.path.join(usr, "bin") + ":/usr/bin:/bin", "HOME": tmp, "NO_COLOR": "1"}
        rclc = os.path.join(usr, "bin", "rclc")
        r = subprocess.run([rclc, "check", llm], capture_output=True, text=True, env=env, timeout=120)
        expect(r.returncode == 1 and "error" in r.stdout + r.stderr,
               "the installed rclc check reports the LLM-written example's errors", r)
        r = subprocess.run([rclc, "check", "--format", "json", llm], capture_output=True, text=True,
                           env=env, timeout=120)
        try:
            codes = {d["code"] for d in json.loads(r.stdout)["diagnostics"]}
        except (ValueError, KeyError, TypeError):
            codes = set()
        expect(r.returncode == 1 and "M005" in codes,
               "check --format json reports M005 (goto before slam) in the LLM-written example", r)
        built = subprocess.run([os.path.join(build, "bin", "rclc"), "check", "--format", "json", llm],
                               capture_output=True, text=True, env=env, timeout=120)
        expect(r.stdout == built.stdout, "the installed rclc says what the built one says", r)
        r = subprocess.run([rclc, "check", fetch], capture_output=True, text=True, env=env, timeout=120)
        expect(r.returncode == 0, "the installed rclc check passes the corrected example", r)
        r = subprocess.run([rclc, "verify", fetch, "--world", world, "--format", "json"],
                           capture_output=True, text=True, env=env, timeout=240)
        expect(r.returncode == 0 and '"status"' in r.stdout,
               "the installed rclc verify runs through /usr/libexec/rcl/rclc-world", r)
        r = subprocess.run([rclc, "--version"], capture_output=True, text=True, env=env)
        expect(r.returncode == 0 and fields.get("Version", "?") in r.stdout,
               "rclc --version is the package's version", r)

        lsp = os.path.join(usr, "bin", "rcl-lsp")
        requests = (lsp_message({"jsonrpc": "2.0", "id": 1, "method": "initialize",
                                 "params": {"processId": None, "rootUri": None, "capabilities": {}}})
                    + lsp_message({"jsonrpc": "2.0", "method": "initialized", "params": {}})
                    + lsp_message({"jsonrpc": "2.0", "method": "textDocument/didOpen", "params": {
                        "textDocument": {"uri": "file:///tmp/x.rcl", "languageId": "rcl",
                                         "version": 1, "text": "forward 1\n"}}})
                    + lsp_message({"jsonrpc": "2.0", "method": "textDocument/didOpen", "params": {
                        "textDocument": {"uri": "file:///tmp/v.rcl", "languageId": "rcl",
                                         "version": 1, "text": "slam;\n"}}})
                    + lsp_message({"jsonrpc": "2.0", "id": 3, "method": "workspace/executeCommand",
                                   "params": {"command": "rcl.runtimeVerify",
                                              "arguments": ["file:///tmp/v.rcl", world]}})
                    + lsp_message({"jsonrpc": "2.0", "id": 2, "method": "shutdown"})
                    + lsp_message({"jsonrpc": "2.0", "method": "exit"}))
        p = subprocess.run([lsp], input=requests, capture_output=True, env=env, timeout=120)
        replies = lsp_replies(p.stdout)
        init = next((m for m in replies if m.get("id") == 1), {})
        caps = init.get("result", {}).get("capabilities", {})
        expect(p.returncode == 0, f"rcl-lsp exits 0 after shutdown and exit (exit {p.returncode}, "
               f"stderr {p.stderr[:300]!r})")
        expect(init.get("result", {}).get("serverInfo", {}).get("name") == "rcl-lsp",
               f"initialize answers serverInfo.name rcl-lsp: {init!r:.300}")
        expect("textDocumentSync" in caps and "hoverProvider" in caps and "completionProvider" in caps,
               f"initialize answers the capabilities (sync, hover, completion): {sorted(caps)}")
        expect(any(m.get("id") == 2 and "result" in m for m in replies), "shutdown is answered")
        verified = next((m for m in replies if m.get("id") == 3), {})
        expect(verified.get("result", {}).get("status") == "complete",
               f"rcl.runtimeVerify runs through /usr/libexec/rcl/rclc-world: {verified!r:.300}")
        # A diagnostic's code links to the packaged docs/diagnostics.md, not to the build's source
        # tree (which a user of the package does not have).
        published = [d for m in replies if m.get("method") == "textDocument/publishDiagnostics"
                     for d in m["params"]["diagnostics"]]
        hrefs = {d.get("codeDescription", {}).get("href", "") for d in published}
        page = os.path.join(usr, "share/doc/rcl/diagnostics.md")
        expect(os.path.isfile(page), "/usr/share/doc/rcl/diagnostics.md is packaged")
        expect(bool(published) and all(h.startswith("file://" + page + "#") for h in hrefs),
               f"diagnostic codes link to the packaged {page}: {sorted(hrefs)}")

        completion = os.path.join(usr, "share/bash-completion/completions/rclc")

        def complete(*words):
            script = (f"source {completion}; COMP_WORDS=({' '.join(repr(w) for w in words)}); "
                      f"COMP_CWORD={len(words) - 1}; _rclc; printf '%s\\n' \"${{COMPREPLY[@]}}\"")
            r = subprocess.run(["bash", "-c", script], capture_output=True, text=True, cwd=tmp)
            return r.stdout.split()

        expect(complete("rclc", "ch") == ["check"], f"rclc ch<TAB>: {complete('rclc', 'ch')}")
        expect(set(complete("rclc", "")) >= {"check", "verify", "run", "repair", "format"},
               f"rclc <TAB>: {complete('rclc', '')}")
        expect(complete("rclc", "check", "--format", "") == ["human", "json", "sarif", "llm"],
               f"rclc check --format <TAB>: {complete('rclc', 'check', '--format', '')}")
        expect("--world" in complete("rclc", "verify", "--w"),
               f"rclc verify --w<TAB>: {complete('rclc', 'verify', '--w')}")

        if shutil.which("man") and shutil.which("groff"):
            for name in ("rclc", "rcl-lsp", "rcl-mcp"):
                page = os.path.join(usr, f"share/man/man1/{name}.1.gz")
                r = subprocess.run(["man", "--warnings", "-l", page], capture_output=True, text=True,
                                   env={**env, "MANWIDTH": "80", "MANPAGER": "cat", "PAGER": "cat"})
                expect(r.returncode == 0 and not r.stderr.strip() and "SYNOPSIS" in r.stdout,
                       f"man -l {name}.1.gz renders without warnings", r)
            r = subprocess.run(["man", "-l", os.path.join(usr, "share/man/man1/rclc.1.gz")],
                               capture_output=True, text=True,
                               env={**env, "MANWIDTH": "80", "MANPAGER": "cat", "PAGER": "cat"})
            expect(all(sub in r.stdout for sub in ("check", "verify", "--world", "Exit status")),
                   "rclc's man page documents the subcommands, their options and exit status", r)


if __name__ == "__main__":
    main()
    for f in FAILURES:
        print("FAIL:", f)
    print(f"package_deb: {len(FAILURES)} failure(s)")
    sys.exit(1 if FAILURES else 0)
