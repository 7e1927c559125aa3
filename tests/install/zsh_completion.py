#!/usr/bin/env python3
"""The zsh completion rcl ships (packaging/gen_cli_docs.py writes it; packaging/CMakeLists.txt
installs it into share/zsh/vendor-completions) completes in a real, interactive zsh:

  - `rclc ch<TAB>` becomes `rclc check `, `rclc ver<TAB>` becomes `rclc verify `;
  - an option: `rclc check --fo<TAB>` becomes `rclc check --format `, `rclc verify --wo<TAB>`
    becomes `rclc verify --world `;
  - an option's value: `rclc check --format sa<TAB>` becomes `rclc check --format sarif `;
  - rcl-lsp's own completion loads too: `rcl-lsp --ver<TAB>` becomes `rcl-lsp --version `;
  - and zsh reports no error from the completion functions (a broken _arguments spec prints
    `_arguments:...` on the terminal instead of completing).

zsh completes only inside its line editor, so the test runs `zsh -f -i` on a pseudo-terminal
(rc files off: the user's own setup plays no part), puts the completion folder first on
`fpath`, runs `compinit`, types each line followed by TAB and then a key bound to a widget that
prints the edit buffer between markers. What TAB inserted is what a user would see.

Run: zsh_completion.py COMPLETION_DIR BIN_DIR  (COMPLETION_DIR holds _rclc and _rcl-lsp)"""
import os
import pty
import re
import select
import shutil
import sys
import tempfile
import time

FAILURES = []

# Each line typed, and the buffer TAB must leave (a unique match is inserted with a space after).
CASES = [
    ("rclc ch", "rclc check "),
    ("rclc ver", "rclc verify "),
    ("rclc check --fo", "rclc check --format "),
    ("rclc verify --wo", "rclc verify --world "),
    ("rclc check --format sa", "rclc check --format sarif "),
    ("rcl-lsp --ver", "rcl-lsp --version "),
]


def read_until(fd, pattern, timeout):
    """Reads the terminal until `pattern` (a compiled regex) matches what was read so far."""
    out = b""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        ready, _, _ = select.select([fd], [], [], 0.2)
        if not ready:
            continue
        try:
            chunk = os.read(fd, 4096)
        except OSError:  # the shell has exited
            break
        if not chunk:
            break
        out += chunk
        if pattern.search(out):
            break
    return out


def main():
    completion_dir, bin_dir = sys.argv[1], sys.argv[2]
    zsh = shutil.which("zsh")
    if not zsh:
        print("FAIL: zsh is not installed; `bash .ci/install-deps.sh tests` installs it")
        sys.exit(1)
    for name in ("_rclc", "_rcl-lsp"):
        if not os.path.isfile(os.path.join(completion_dir, name)):
            print(f"FAIL: {completion_dir}/{name} is missing (target rcl-cli-docs writes it)")
            sys.exit(1)

    with tempfile.TemporaryDirectory() as home:
        env = {"HOME": home, "TERM": "xterm", "PATH": bin_dir + os.pathsep + os.environ["PATH"],
               "LANG": "C.UTF-8", "ZDOTDIR": home}
        pid, fd = pty.fork()
        if pid == 0:
            os.execve(zsh, [zsh, "-f", "-i"], env)
        setup = (
            "PS1='rcl%% '; unsetopt beep\n"
            f"fpath=({completion_dir} $fpath); autoload -U compinit; compinit -u -D\n"
            # The widget prints the buffer between markers, then clears the line.
            "rcl-show() { print -rn -- $'\\n'\"<<BUF[$BUFFER]>>\"$'\\n'; BUFFER=; }\n"
            "zle -N rcl-show; bindkey '^T' rcl-show; bindkey '^I' complete-word\n"
            "print READY-$((6*7))\n")
        os.write(fd, setup.encode())
        ready = read_until(fd, re.compile(rb"READY-42"), 60)
        if b"READY-42" not in ready:
            print(f"FAIL: zsh did not start and load compinit: {ready[-600:]!r}")
            sys.exit(1)
        transcript = ready
        for typed, expected in CASES:
            # TAB, a pause for the completion to finish (zle reads keys as they come), the widget.
            os.write(fd, typed.encode() + b"\t")
            time.sleep(0.5)
            os.write(fd, b"\x14")
            out = read_until(fd, re.compile(rb"<<BUF\[(.*?)\]>>"), 60)
            transcript += out
            m = re.search(rb"<<BUF\[(.*?)\]>>", out)
            got = m.group(1).decode(errors="replace") if m else None
            if got != expected:
                FAILURES.append(f"{typed}<TAB> gives {got!r}, expected {expected!r}; terminal: "
                                f"{out[-400:]!r}")
        os.write(fd, b"exit\n")
        transcript += read_until(fd, re.compile(rb"$^"), 5)
        os.waitpid(pid, 0)
        text = transcript.decode(errors="replace")
        for complaint in ("_arguments:", "_describe:", "command not found", "parse error",
                          "no such file"):
            if complaint in text:
                FAILURES.append(f"zsh printed {complaint!r} while completing: {text[-800:]!r}")

    for f in FAILURES:
        print("FAIL:", f)
    print(f"zsh_completion: {len(CASES)} lines completed, {len(FAILURES)} failure(s)")
    sys.exit(1 if FAILURES else 0)


if __name__ == "__main__":
    main()
