#!/usr/bin/env python3
"""A scripted MCP client for rcl-mcp over stdio (one JSON-RPC message per line).

Usage: mcp_client.py RCL_MCP RCLC EXAMPLES_DIR

Checks the lifecycle (initialize, notifications/initialized, ping), tools/list, every tool's
answer against the rclc command it stands for (byte for byte), and that bad tool names, bad
arguments and garbage lines get JSON-RPC errors while the server keeps running.
"""
import json
import os
import queue
import subprocess
import sys
import tempfile
import threading

MCP, RCLC, EXAMPLES = sys.argv[1], sys.argv[2], sys.argv[3]
WORLD = os.path.join(EXAMPLES, "world", "rcl-world.yaml")
PROGRAMS = os.path.join(EXAMPLES, "programs")
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


class Server:
    def __init__(self):
        self.proc = subprocess.Popen([MCP], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE)
        self.lines = queue.Queue()
        threading.Thread(target=self._read, daemon=True).start()
        self.next_id = 1

    def _read(self):
        for line in self.proc.stdout:
            self.lines.put(line)
        self.lines.put(None)

    def send_raw(self, text):
        self.proc.stdin.write(text.encode() + b"\n")
        self.proc.stdin.flush()

    def receive(self, timeout=120):
        line = self.lines.get(timeout=timeout)
        if line is None:
            raise RuntimeError("rcl-mcp closed its output")
        check(line.endswith(b"\n") and line.count(b"\n") == 1, "one message per line")
        return json.loads(line)

    def request(self, method, params=None):
        message = {"jsonrpc": "2.0", "id": self.next_id, "method": method}
        if params is not None:
            message["params"] = params
        self.next_id += 1
        self.send_raw(json.dumps(message))
        reply = self.receive()
        check(reply.get("id") == message["id"], f"{method}: reply carries the request's id")
        return reply

    def tool(self, name, arguments):
        return self.request("tools/call", {"name": name, "arguments": arguments})


def rclc(*args):
    return subprocess.run([RCLC, *args], capture_output=True, text=True).stdout


def tool_text(reply, what):
    result = reply.get("result")
    check(result is not None, f"{what}: a result, not an error: {reply.get('error')}")
    if result is None:
        return None
    content = result.get("content", [])
    check(len(content) == 1 and content[0].get("type") == "text", f"{what}: one text item")
    check(result.get("isError") is False, f"{what}: isError false")
    return content[0]["text"]


def error_code(reply):
    return reply.get("error", {}).get("code")


server = Server()

# Before initialize only ping and initialize are served.
check(error_code(server.request("tools/list")) == -32002, "tools/list before initialize")

init = server.request("initialize", {"protocolVersion": "2024-11-05", "capabilities": {},
                                     "clientInfo": {"name": "test", "version": "1"}})
result = init.get("result", {})
check(result.get("protocolVersion") == "2024-11-05", "initialize echoes 2024-11-05")
check("tools" in result.get("capabilities", {}), "initialize announces tools")
check(result.get("serverInfo", {}).get("name") == "rcl-mcp", "serverInfo.name")
server.send_raw(json.dumps({"jsonrpc": "2.0", "method": "notifications/initialized"}))
check(server.request("ping").get("result") == {}, "ping answers {}")

tools = server.request("tools/list").get("result", {}).get("tools", [])
names = sorted(t["name"] for t in tools)
check(names == ["rcl_check", "rcl_feedback", "rcl_prompt", "rcl_verify"], f"tool names {names}")
for t in tools:
    schema = t.get("inputSchema", {})
    check(schema.get("type") == "object" and "properties" in schema, f"{t['name']} inputSchema")
    check(bool(t.get("description")), f"{t['name']} description")

# Every tool gives what the command line gives.
fetch = os.path.join(PROGRAMS, "fetch_bottle.rcl")
hidden = os.path.join(PROGRAMS, "drive_into_hidden_box.rcl")
check(tool_text(server.tool("rcl_check", {"path": fetch}), "rcl_check path") ==
      rclc("check", "--format", "json", fetch), "rcl_check == rclc check --format json")
for program in (fetch, hidden):
    check(tool_text(server.tool("rcl_verify", {"path": program, "world": WORLD}), "rcl_verify") ==
          rclc("verify", program, "--world", WORLD, "--format", "json"),
          f"rcl_verify == rclc verify --format json ({os.path.basename(program)})")
    check(tool_text(server.tool("rcl_feedback", {"path": program, "world": WORLD}),
                    "rcl_feedback") == rclc("feedback", program, "--world", WORLD),
          f"rcl_feedback == rclc feedback --world ({os.path.basename(program)})")

wrong = "slam;\ngoto 1, 4;\n"
wrong_file = os.path.join(tempfile.mkdtemp(), "wrong.rcl")
with open(wrong_file, "w") as f:
    f.write(wrong)
text = tool_text(server.tool("rcl_check", {"source": wrong}), "rcl_check source")
diagnostics = json.loads(text)["diagnostics"] if text else []
check(any(d["code"] == "S014" for d in diagnostics), "rcl_check source reports S014")
check(tool_text(server.tool("rcl_feedback", {"source": wrong}), "rcl_feedback source") ==
      rclc("feedback", wrong_file), "rcl_feedback source == rclc feedback")
verify = json.loads(tool_text(server.tool("rcl_verify", {"source": wrong, "world": WORLD}),
                              "rcl_verify with compile errors") or "{}")
check(verify.get("status") == "error", "rcl_verify of a program with compile errors: error")

check(tool_text(server.tool("rcl_prompt", {"task": "bring me the cup", "world": WORLD}),
                "rcl_prompt") == rclc("prompt", "--task", "bring me the cup", "--world", WORLD),
      "rcl_prompt == rclc prompt --task --world")
check(tool_text(server.tool("rcl_prompt", {}), "rcl_prompt bare") == rclc("prompt"),
      "rcl_prompt {} == rclc prompt")

# A failure to run is a result with isError; a program's errors are not.
missing = server.tool("rcl_verify", {"source": "slam;\n", "world": "/nonexistent/world.yaml"})
check(missing.get("result", {}).get("isError") is True, "unloadable world: isError true")
check("nonexistent" in missing.get("result", {}).get("content", [{}])[0].get("text", ""),
      "unloadable world: the message names the file")
unreadable = server.tool("rcl_check", {"path": "/nonexistent/x.rcl"})
check(unreadable.get("result", {}).get("isError") is True, "unreadable path: isError true")

# Protocol errors: unknown tools and arguments that do not fit the schema.
check(error_code(server.tool("rcl_nope", {})) == -32602, "unknown tool: -32602")
check(error_code(server.tool("rcl_check", {})) == -32602, "neither source nor path: -32602")
check(error_code(server.tool("rcl_check", {"source": "x", "path": "y"})) == -32602,
      "both source and path: -32602")
check(error_code(server.tool("rcl_check", {"source": 5})) == -32602, "source not a string")
check(error_code(server.tool("rcl_verify", {"source": "slam;"})) == -32602, "verify without world")
check(error_code(server.tool("rcl_check", {"source": "slam;", "colour": 1})) == -32602,
      "unknown argument")
check(error_code(server.request("tools/call", {"arguments": {}})) == -32602, "call without name")
check(error_code(server.request("resources/list")) == -32601, "unknown method: -32601")

# Garbage lines are answered and the server goes on.
server.send_raw("this is not json")
reply = server.receive()
check(error_code(reply) == -32700 and reply.get("id") is None, "garbage: parse error, id null")
server.send_raw('{"jsonrpc": "2.0", "id": 77, "method": 5}')
reply = server.receive()
check(error_code(reply) == -32600 and reply.get("id") == 77, "method not a string: invalid request")
server.send_raw("")  # a blank line is skipped, not answered
server.send_raw("[1, 2")
check(error_code(server.receive()) == -32700, "truncated JSON: parse error")
check(server.request("ping").get("result") == {}, "still answering after garbage")

server.proc.stdin.close()
check(server.proc.wait(timeout=60) == 0, "exits 0 at end of input")
os.remove(wrong_file)
print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
