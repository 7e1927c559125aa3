#!/usr/bin/env python3
"""Regenerates the seed corpora in tests/fuzz/corpus/<target>/ from the tests and examples.

Run from anywhere: python3 tests/fuzz/make_corpus.py. It rewrites every seed it makes and leaves
other files alone: corpus/compile/regression_* are inputs the fuzzers found, kept as found, and
corpus/octomap/*.bt were written once by octomap::OcTree::writeBinary (three
small trees, 0.05 m and 0.2 m resolution, occupied and free leaves). Seeds are kept small: the
fuzzers mutate them, and CI starts every run from all of them.
"""
import pathlib, struct, zlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
CORPUS = ROOT / "tests/fuzz/corpus"


def put(target, name, data):
    folder = CORPUS / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_bytes(data if isinstance(data, bytes) else data.encode())


def rcl_programs():
    for folder in ["tests/golden", "tests/codegen_corpus", "examples/programs"]:
        for path in sorted((ROOT / folder).rglob("*.rcl")):
            if path.stat().st_size <= 16384:
                yield path


# --- compiler: every program the tests have, plus lexical oddities -----------------------
for path in rcl_programs():
    rel = path.relative_to(ROOT).with_suffix("")
    name = "_".join(rel.parts[1:]) + ".rcl"
    text = path.read_bytes()
    put("compile", name, text)
    put("mutate", name, text)

odd = {
    "nul_bytes.rcl": b"x = 1;\0\nsay \"a\0b\";\n\0",
    "invalid_utf8.rcl": b"say \"\xff\xfe\";\nx\xc3 = 1;\n\xed\xa0\x80\n",
    "bom_crlf.rcl": b"\xef\xbb\xbfslam;\r\nif True:\r\n    say 1;\r\n",
    "tabs.rcl": b"if True:\n\tsay 1;\n        say 2;\n",
    "deep_parens.rcl": b"x = " + b"(" * 300 + b"1" + b")" * 300 + b";\n",
    "unclosed.rcl": b"x = [1, (2, \"3\n",
    "long_number.rcl": b"wait 1" + b"0" * 400 + b";\n",
    "deep_blocks.rcl": b"".join(b" " * i + b"while True:\n" for i in range(25)) + b" " * 25 + b"break;\n",
    "unicode_names.rcl": "caf\u00e9 = 1;\nsay \u201chi\u201d;\n\U0001F600 = 2;\n".encode(),
}
for name, data in odd.items():
    put("compile", name, data)

# --- JSON-RPC framing: first byte odd = delimited transcript, even = Content-Length -------
def frame(body, header="Content-Length"):
    return f"{header}: {len(body.encode())}\r\n\r\n{body}"

init = '{"jsonrpc":"2.0","id":1,"method":"initialize","params":{"capabilities":{}}}'
lsp = {
    "initialize": frame(init),
    "session": frame(init) + frame('{"jsonrpc":"2.0","method":"initialized","params":{}}')
    + frame('{"jsonrpc":"2.0","id":"two","method":"shutdown"}')
    + frame('{"jsonrpc":"2.0","method":"exit"}'),
    "responses": frame('{"jsonrpc":"2.0","id":7,"result":null}')
    + frame('{"jsonrpc":"2.0","id":8,"error":{"code":-32601,"message":"no"}}'),
    "bad_json": frame('{"jsonrpc":"2.0","id":1,') + frame("[1,2"),
    "invalid_request": frame('{"jsonrpc":"1.0","id":{},"method":3}') + frame("[]") + frame("null"),
    "bare_lf_and_headers": "content-length: 2\nContent-Type: application/vscode-jsonrpc; charset=utf-8\n\n{}",
    "garbage_then_frame": "hello\r\nX: y\r\n\r\n" + frame(init),
    "huge_length": "Content-Length: 9223372036854775808\r\n\r\n{}" + frame(init),
    "negative_length": "Content-Length: -5\r\n\r\n" + frame(init),
    "truncated": "Content-Length: 100\r\n\r\n{\"jsonrpc\"",
    "deep": frame('{"jsonrpc":"2.0","id":1,"method":"m","params":' + "[" * 200 + "]" * 200 + "}"),
    "throwing_handler": frame('{"jsonrpc":"2.0","id":3,"method":"throw"}')
    + frame('{"jsonrpc":"2.0","method":"throw"}'),
    "unicode": frame('{"jsonrpc":"2.0","id":1,"method":"m","params":{"t":"\\ud83d\\ude00 \u00e9"}}'),
}
for name, stream in lsp.items():
    put("lsp-transport", name, b"\0" + stream.encode())
    put("lsp-server", "framing_" + name, b"\0" + stream.encode())
put("lsp-transport", "delimited", b"\1// comment\n" + init.encode() + b"\n---\n"
    + b'{"jsonrpc":"2.0","method":"exit"}\n---\n')
put("lsp-transport", "delimited_bad", b"\1{\n---\n---\n[1]\n")

# --- map images: the fixtures, small PGMs and PNGs of every colour type ---------------------
for name in ["house.pgm", "house_truth.pgm"]:
    put("map-image", name, (ROOT / "tests/data/world" / name).read_bytes())
for name in ["house.png", "house_truth.png"]:
    put("map-image", "example_" + name, (ROOT / "examples/world" / name).read_bytes())
put("map-image", "p2.pgm", "P2\n# comment\n3 2\n255\n0 128 255\n254 205 1\n")
put("map-image", "p5_16bit.pgm", b"P5\n2 2\n65535\n" + struct.pack(">4H", 0, 1000, 65535, 30000))
put("map-image", "p5_maxval_1.pgm", b"P5 3 1 1\n\x00\x01\x00")


def png(width, height, colour, depth, rows, interlace=0, palette=None, trns=None):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(
            ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(
        ">IIBBBBB", width, height, depth, colour, 0, 0, interlace))
    if palette:
        out += chunk(b"PLTE", palette)
    if trns:
        out += chunk(b"tRNS", trns)
    out += chunk(b"IDAT", zlib.compress(b"".join(b"\0" + r for r in rows)))
    return out + chunk(b"IEND", b"")


put("map-image", "grey8.png", png(3, 2, 0, 8, [b"\x00\x80\xff", b"\xfe\xcd\x01"]))
put("map-image", "grey16.png", png(2, 1, 0, 16, [struct.pack(">2H", 0, 65535)]))
put("map-image", "grey1.png", png(8, 1, 0, 1, [b"\xa5"]))
put("map-image", "grey_alpha.png", png(2, 1, 4, 8, [b"\x00\xff\xff\x00"]))
put("map-image", "rgb.png", png(2, 1, 2, 8, [b"\x00\x00\x00\xff\xff\xff"]))
put("map-image", "rgba.png", png(1, 2, 6, 8, [b"\x10\x20\x30\x40", b"\xff\xff\xff\xff"]))
put("map-image", "palette.png", png(2, 2, 3, 8, [b"\x00\x01", b"\x01\x00"],
                                    palette=b"\x00\x00\x00\xff\xff\xff", trns=b"\x80"))
# Adam7 on a 1 x 1 image is the one pixel in pass 1.
put("map-image", "interlaced.png", png(1, 1, 0, 8, [b"\x42"], interlace=1))

# --- map YAML (next to house.pgm in the fuzzer's folder) -----------------------------------
house = (ROOT / "tests/data/world/house.yaml").read_text()
put("map-yaml", "house.yaml", house)
put("map-yaml", "negate_scale.yaml", house.replace("negate: 0", "negate: 1\nmode: scale"))
put("map-yaml", "raw.yaml", "image: house.pgm\nmode: raw\nresolution: 0.05\norigin: [0, 0, 0]\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n")
put("map-yaml", "flow.yaml", "{image: house_truth.pgm, resolution: 1e-3, origin: [1e3, -2, 3.14],"
    " occupied_thresh: 1, free_thresh: 0, extra: [a, {b: c}]}\n")

# --- URDF ----------------------------------------------------------------------------------
put("urdf", "robot.urdf", (ROOT / "tests/data/world/robot.urdf").read_bytes())
example_urdf = (ROOT / "examples/world/robot.urdf").read_bytes()
if len(example_urdf) <= 16384:
    put("urdf", "example_robot.urdf", example_urdf)

# --- world YAML (next to the fixtures) -----------------------------------------------------
put("world", "world_minimal.yaml", (ROOT / "tests/data/world/world_minimal.yaml").read_bytes())
put("world", "world_full.yaml", """map: house.yaml
truth: house_truth.yaml
robot:
  urdf: robot.urdf
  base_link: base_link
  arm: {root: arm_base_link, tip: tcp_link}
  gripper_joint: finger_joint
  footprint_margin: 0.05
  lidar_range: 4.0
start: {x: 0.0, y: 0.0, yaw: 90}
objects:
  - {name: bottle, x: 1.0, y: 0.5, z: 0.75, size: [0.07, 0.07, 0.25]}
  - {name: remote, x: 0.5, y: 1.0, z: 0.5, size: [0.05, 0.15, 0.02], visible: false}
user_inputs: ["bring me the bottle", ""]
""")
put("world", "world_anchors.yaml", """map: &m house.yaml
truth: *m
robot: {urdf: robot.urdf, arm: {root: arm_base_link, tip: tcp_link}, gripper_joint: finger_joint}
start: {x: 0.5, y: 0.5}
objects: []
""")

# --- the whole language server: sessions an editor would send ------------------------------
import json


def msg(method, params=None, id=None):
    m = {"jsonrpc": "2.0", "method": method}
    if id is not None:
        m["id"] = id
    if params is not None:
        m["params"] = params
    return frame(json.dumps(m))


URI = "file:///w/prog.rcl"
PROGRAM = (ROOT / "examples/programs/fetch_bottle_llm.rcl").read_text()
doc = {"textDocument": {"uri": URI}}
at = lambda line, ch: dict(doc, position={"line": line, "character": ch})
opened = (msg("initialize", {"processId": None, "rootUri": None, "capabilities": {}}, 1)
          + msg("initialized", {})
          + msg("textDocument/didOpen", {"textDocument": {"uri": URI, "languageId": "rcl",
                                                          "version": 1, "text": PROGRAM}}))
sessions = {
    "features": opened + msg("textDocument/hover", at(3, 2), 2)
    + msg("textDocument/completion", at(4, 0), 3)
    + msg("textDocument/documentSymbol", doc, 4)
    + msg("textDocument/semanticTokens/full", doc, 5)
    + msg("textDocument/foldingRange", doc, 6)
    + msg("textDocument/formatting", dict(doc, options={"tabSize": 4, "insertSpaces": True}), 7)
    + msg("textDocument/definition", at(5, 4), 8)
    + msg("textDocument/codeAction", dict(doc, range={"start": {"line": 0, "character": 0},
                                                      "end": {"line": 9, "character": 0}},
                                          context={"diagnostics": []}), 9)
    + msg("shutdown", None, 10) + msg("exit"),
    "edits": opened + msg("textDocument/didChange", {
        "textDocument": {"uri": URI, "version": 2},
        "contentChanges": [{"range": {"start": {"line": 1, "character": 0},
                                      "end": {"line": 1, "character": 3}}, "text": "goto"}]})
    + msg("textDocument/didChange", {"textDocument": {"uri": URI, "version": 1},
                                     "contentChanges": [{"text": "slam;\n"}]})
    + msg("textDocument/hover", at(400, 99), 2) + msg("$/cancelRequest", {"id": 2})
    + msg("textDocument/didClose", doc) + msg("textDocument/hover", at(0, 0), 3),
    "lifecycle": msg("textDocument/hover", at(0, 0), 1) + msg("initialize", {}, 2)
    + msg("initialize", {}, 3) + msg("nonexistent/method", {}, 4)
    + msg("shutdown", None, 5) + msg("textDocument/hover", at(0, 0), 6) + msg("exit"),
}
for name, stream in sessions.items():
    put("lsp-server", name, b"\0" + stream.encode())
