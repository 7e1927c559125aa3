#!/usr/bin/env python3
"""rclc repair against a scripted OpenAI-compatible chat server on loopback.

Usage: repair_cli.py RCLC EXAMPLES_DIR

The server plays recorded replies in order and records every request, so the test can assert
how many iterations ran, that the feedback sent back is exactly what `rclc feedback --world`
prints for the previous program, the JSON log, and the exit status.
"""
import http.server
import json
import os
import subprocess
import sys
import tempfile
import threading

RCLC, EXAMPLES = sys.argv[1], sys.argv[2]
WORLD = os.path.join(EXAMPLES, "world", "rcl-world.yaml")
with open(os.path.join(EXAMPLES, "programs", "fetch_bottle.rcl")) as f:
    GOOD = f.read()
COMPILE_ERROR = "slam;\ngoto 1, 4;\n"          # S014: goto needs a heading
RUNTIME_ERROR = "slam;\ngoto 100, 100, 0;\n"   # the target is outside the map
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def completion(text):
    return 200, json.dumps({"id": "x", "object": "chat.completion",
                            "choices": [{"index": 0, "finish_reason": "stop",
                                         "message": {"role": "assistant", "content": text}}]})


class Script:
    """Replies (status, body) played in order; the last one repeats."""

    def __init__(self, replies):
        self.replies = replies
        self.requests = []


def serve(script):
    class Handler(http.server.BaseHTTPRequestHandler):
        def do_POST(self):
            body = self.rfile.read(int(self.headers.get("Content-Length", 0)))
            script.requests.append({"path": self.path, "body": json.loads(body)})
            status, text = script.replies[min(len(script.requests) - 1, len(script.replies) - 1)]
            data = text.encode()
            self.send_response(status)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(data)))
            self.end_headers()
            self.wfile.write(data)

        def log_message(self, *args):
            pass

    httpd = http.server.HTTPServer(("127.0.0.1", 0), Handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    return httpd


def run_repair(script, *extra, endpoint_suffix="/v1"):
    httpd = serve(script)
    log = tempfile.NamedTemporaryFile(suffix=".json", delete=False).name
    try:
        proc = subprocess.run(
            [RCLC, "repair", "--task", "bring me the bottle", "--world", WORLD, "--endpoint",
             f"http://127.0.0.1:{httpd.server_address[1]}{endpoint_suffix}", "--model", "scripted",
             "--log", log, "--backoff-ms", "10", *extra],
            capture_output=True, text=True, timeout=240)
        with open(log) as f:
            text = f.read()
        return proc, (json.loads(text) if text else None)
    finally:
        httpd.shutdown()
        os.remove(log)


def feedback_of(program):
    with tempfile.NamedTemporaryFile("w", suffix=".rcl", delete=False) as f:
        f.write(program)
    try:
        return subprocess.run([RCLC, "feedback", f.name, "--world", WORLD], capture_output=True,
                              text=True).stdout
    finally:
        os.remove(f.name)


def prompt():
    return subprocess.run([RCLC, "prompt", "--task", "bring me the bottle", "--world", WORLD],
                          capture_output=True, text=True).stdout


# 1. A compile error, then a runtime error, then a program that passes.
script = Script([completion(f"Here you go:\n```rcl\n{COMPILE_ERROR}```"),
                 completion(f"```\n{RUNTIME_ERROR}```"),
                 completion(f"Sorry, fixed:\n```rcl\n{GOOD}```\n")])
proc, log = run_repair(script)
check(proc.returncode == 0, f"wrong, wrong, right: exit 0 (got {proc.returncode}: {proc.stderr})")
check(proc.stdout == GOOD, "the passing program is printed")
check(len(script.requests) == 3, f"three requests (got {len(script.requests)})")
check(all(r["path"] == "/v1/chat/completions" for r in script.requests), "base URL completed")
first = script.requests[0]["body"]
check(first["model"] == "scripted", "the model is sent")
check(first["messages"] == [{"role": "user", "content": prompt()}],
      "the first message is rclc prompt --task --world")
second = script.requests[1]["body"]["messages"]
check([m["role"] for m in second] == ["user", "assistant", "user"], "conversation grows")
check(second[2]["content"] == feedback_of(COMPILE_ERROR),
      "feedback 1 == rclc feedback --world of the compile error")
check("goto" in second[2]["content"], "feedback 1 names the goto")
third = script.requests[2]["body"]["messages"]
check(third[4]["content"] == feedback_of(RUNTIME_ERROR),
      "feedback 2 == rclc feedback --world of the runtime error")
check("runtime error" in third[4]["content"], "feedback 2 is a runtime error")
check(log is not None and log["passed"] is True and log["error"] is None, "log: passed")
its = log["iterations"] if log else []
check([i["status"] for i in its][:2] == ["compile-error", "error"], "log: statuses")
check(len(its) == 3 and its[2]["passed"] and its[2]["status"] in ("complete", "suspended"),
      "log: the third iteration passes")
check([i["extractedFrom"] for i in its] == ["rcl-fence", "fence", "rcl-fence"], "log: extraction")
check(len(its) == 3 and its[0]["program"] == COMPILE_ERROR, "log: the program")
check(len(its) == 3 and its[1]["verification"]["status"] == "error" and
      its[1]["verification"]["diagnostics"], "log: the verify JSON")
check(len(its) == 3 and its[0]["feedback"] == feedback_of(COMPILE_ERROR), "log: the feedback")

# 2. A 500 is retried, then the reply is used; the full URL is taken as given.
script = Script([(500, '{"error": {"message": "overloaded"}}'), completion(GOOD)])
proc, log = run_repair(script, "--retries", "2", endpoint_suffix="/v1/chat/completions")
check(proc.returncode == 0, f"500 then success: exit 0 (got {proc.returncode}: {proc.stderr})")
check(len(script.requests) == 2, "500 then success: two requests")
check(log and len(log["iterations"]) == 1, "500 then success: one iteration")

# 3. Garbage replies stop the loop with a clear error.
for body, words in (("this is not json", "not JSON"), ('{"object": "x"}', "no choices"),
                    ('{"choices": [{"message": {}}]}', "choices[0].message.content")):
    script = Script([(200, body)])
    proc, log = run_repair(script)
    check(proc.returncode == 2, f"garbage {body!r}: exit 2 (got {proc.returncode})")
    check(words in proc.stderr, f"garbage {body!r}: stderr says {words!r}: {proc.stderr!r}")
    check(len(script.requests) == 1, f"garbage {body!r}: not retried")
    check(log and log["error"] and words in log["error"], f"garbage {body!r}: error logged")

# 4. A 400 is not retried; 5xx every time gives up after the retries.
script = Script([(400, '{"error": {"message": "bad model"}}')])
proc, _ = run_repair(script, "--retries", "3")
check(proc.returncode == 2 and len(script.requests) == 1 and "400" in proc.stderr, "400: no retry")
script = Script([(503, "busy")])
proc, _ = run_repair(script, "--retries", "2")
check(proc.returncode == 2 and len(script.requests) == 3 and "gave up after 3" in proc.stderr,
      f"503 always: three attempts then exit 2 ({len(script.requests)}: {proc.stderr!r})")

# 5. A model that never gets it right: exit 1 after --max-iterations.
script = Script([completion(COMPILE_ERROR)])
proc, log = run_repair(script, "--max-iterations", "2")
check(proc.returncode == 1, f"never right: exit 1 (got {proc.returncode})")
check(len(script.requests) == 2 and log and len(log["iterations"]) == 2, "never right: 2 iterations")
check(proc.stdout == "", "never right: nothing on stdout")

# 6. Nobody listening: connection errors are retried, then a clear error.
proc = subprocess.run([RCLC, "repair", "--task", "t", "--world", WORLD, "--endpoint",
                       "http://127.0.0.1:9/v1", "--retries", "1", "--backoff-ms", "10"],
                      capture_output=True, text=True, timeout=120)
check(proc.returncode == 2 and "cannot reach" in proc.stderr, f"refused: {proc.stderr!r}")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
