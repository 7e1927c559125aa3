#!/usr/bin/env python3
"""The allowlist of check_python.py must refuse what the emitter must never write.

    check_python_selftest.py COMMANDS_YAML

Each snippet is the body of `def run(robot):`; the corpus test only ever sees what rclc writes,
so without this a too-lenient allowlist would pass unnoticed.
"""
import ast
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_python  # noqa: E402

ACCEPTED = [
    "pass",
    "robot.slam()\nrobot.goto(1.0, 2.0, 90.0)",
    "v_x = robot.get_objects()\nif ('a' in v_x):\n    robot.grasp('a')\nelse:\n    pass",
    "_t1 = robot.get_position('cup')\nrobot.goto(_t1[0], _t1[1], _t1[2])",
    "v_l = [1.0, (2.0, 3.0)]\nv_x = v_l[int(v_i + 1.0)]",
    "while True:\n    if (not v_x):\n        break\n    continue",
    "for v_item in [\"a\", 'b']:\n    robot.say(v_item)",
    "v_x = (not v_a) or (v_b and (-v_c + (+v_d)) % 2.0 != 1.0)",
    "v_x = v_a not in v_b\nv_y = v_a <= v_b\nv_z = True",
]

REFUSED = [
    "import os",
    "from os import system",
    "v_x = __import__('os')",
    "robot.say(print)",
    "print('x')",
    "v_x = len(v_l)",
    "v_x = int(v_y)",                       # int only as an index
    "v_x = v_l[v_i]",                        # an index must be int(...) or an int constant
    "v_x = v_l[0.0]",
    "v_x = v_l[True]",
    "v_x = 1",                               # int constants only as indices
    "v_x = None",
    "v_x = b'bytes'",
    "v_x = u'text'",
    "v_x = f'{v_y}'",
    "v_x = robot",
    "robot = 1.0",
    "v_x = robot.__class__",
    "robot.__class__()",
    "robot.slam.__self__()",
    "robot.fly()",
    "v_x = robot.slam()",                   # a command is a statement, not a value
    "robot.get_objects()",                   # a query is a value, not a statement
    "robot.goto(1.0, 2.0)",                  # argument count from the table
    "robot.goto(*v_p)",
    "robot.say(message='x')",
    "v_x = v_y.attr",
    "v_x = lambda: 1.0",
    "v_x = [v for v in v_l]",
    "v_x = {1.0: 2.0}",
    "v_x = {1.0}",
    "v_x = (v_y := 1.0)",
    "v_x = v_a if v_b else v_c",
    "v_x = v_a < v_b < v_c",
    "v_x = v_a is v_b",
    "v_x = v_a ** 2.0",
    "v_x = v_a // 2.0",
    "v_x = v_a & v_b",
    "v_x = ~v_a",
    "v_x, v_y = v_p",
    "v_x = v_y = 1.0",
    "v_x += 1.0",
    "v_x: float = 1.0",
    "v_l[0] = 1.0",
    "del v_x",
    "global v_x",
    "return v_x",
    "yield v_x",
    "raise v_x",
    "assert v_x",
    "try:\n    pass\nexcept:\n    pass",
    "with v_x:\n    pass",
    "while v_x:\n    pass\nelse:\n    pass",
    "for v_x in v_l:\n    pass\nelse:\n    pass",
    "for robot in v_l:\n    pass",
    "def inner():\n    pass",
    "class C:\n    pass",
    "v_x = v_l[1:2]",
    "v_x = ...",
    "exec('x')",
    "x = 1.0",                               # not a v_ or _t name
]


def module(body):
    return "def run(robot):\n" + "".join("    " + line + "\n" for line in body.split("\n"))


def main():
    commands, queries = check_python.read_command_table(sys.argv[1])
    expected = {"slam": 0, "goto": 3, "say": 1, "grasp": 1}
    for name, arity in expected.items():
        if commands.get(name) != arity:
            print(f"command table reader: {name} has {commands.get(name)} arguments")
            return 1
    if queries.get("get_position") != 1 or queries.get("get_objects") != 0:
        print(f"command table reader: queries {queries}")
        return 1
    failures = 0
    for body in ACCEPTED:
        try:
            check_python.check_module(ast.parse(module(body)), commands, queries)
        except check_python.Refused as e:
            print(f"refused, but the emitter may write it: {body!r}: {e}")
            failures += 1
    for body in REFUSED:
        try:
            check_python.check_module(ast.parse(module(body)), commands, queries)
        except check_python.Refused:
            continue
        print(f"accepted, but the emitter must never write it: {body!r}")
        failures += 1
    for whole in ["import os\ndef run(robot):\n    pass\n", "def run(robot, x):\n    pass\n",
                  "def run():\n    pass\n", "def main(robot):\n    pass\n",
                  "@decorator\ndef run(robot):\n    pass\n", "def run(robot=1):\n    pass\n",
                  "async def run(robot):\n    pass\n",
                  "def run(robot):\n    pass\ndef run(robot):\n    pass\n"]:
        try:
            check_python.check_module(ast.parse(whole), commands, queries)
        except check_python.Refused:
            continue
        print(f"accepted a module of the wrong shape: {whole!r}")
        failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
