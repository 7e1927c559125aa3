#!/usr/bin/env python3
"""Corpus test for `rclc compile`: the module it writes must be safe and must do what the program says.

    check_python.py RCLC COMMANDS_YAML PROGRAM.rcl

PROGRAM.rcl has a twin PROGRAM.calls.json:

    {"returns": {"get_objects": [["bottle"]], "get_position": [[1.0, 2.0, 0.5]],
                 "query_user": ["yes"]},          # optional: what each query returns, in turn
     "calls": [["slam", []], ["goto", [1.0, 4.0, 90.0]], ...]}

or, for a program the compiler must refuse, {"exit": 1, "stderr": "text stderr must hold"}.

The test (a) runs `rclc compile PROGRAM.rcl`, (b) checks the module is printable ASCII and parses
with `ast.parse`, (c) walks its syntax tree and fails on anything outside the allowlist below,
(d) runs `run(robot)` against a recording robot and compares the exact call sequence.

The allowlist is what codegen/python_emitter.h promises: one `def run(robot):`; assignments to
`v_*` variables and `_t<n>` temporaries; `robot.<command>(...)` statements and
`robot.<query>(...)` expressions with the command table's names and argument counts; if, while,
for (no else on loops), break, continue, pass; and / or / not; + - * / %; one comparison per
Compare (== != < <= > >= in, not in); unary - and +; subscripts whose index is `int(expr)` or
an int constant; names; float, str and bool constants; tuples and lists. Nothing else: no
imports, no attributes but robot.<name>, no other calls, no lambdas, comprehensions, f-strings,
walrus, conditional expressions, starred or keyword arguments.

Python 3 standard library only. Walks are iterative: the module of a hostile program can be
deep. RCL_SHOW=1 prints the module and the recorded calls.
"""
import ast
import json
import os
import re
import subprocess
import sys

VARIABLE = re.compile(r"^(v_[A-Za-z0-9_]+|_t[0-9]+)$")
LOOP_VARIABLE = re.compile(r"^v_[A-Za-z0-9_]+$")

NODE_TYPES = {
    ast.Module, ast.FunctionDef, ast.arguments, ast.arg, ast.Assign, ast.Expr, ast.If,
    ast.While, ast.For, ast.Break, ast.Continue, ast.Pass, ast.BoolOp, ast.And, ast.Or,
    ast.BinOp, ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Mod, ast.UnaryOp, ast.USub, ast.UAdd,
    ast.Not, ast.Compare, ast.Eq, ast.NotEq, ast.Lt, ast.LtE, ast.Gt, ast.GtE, ast.In,
    ast.NotIn, ast.Call, ast.Attribute, ast.Subscript, ast.Name, ast.Constant, ast.Tuple,
    ast.List, ast.Load, ast.Store,
}
BINARY = (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Mod)
UNARY = (ast.USub, ast.UAdd, ast.Not)
COMPARE = (ast.Eq, ast.NotEq, ast.Lt, ast.LtE, ast.Gt, ast.GtE, ast.In, ast.NotIn)


class Refused(Exception):
    pass


def read_command_table(path):
    """{name: argument count} for commands and for queries, from grammar/commands.yaml.

    The file's layout is fixed (one `- name:` per entry, one `- {name: ...}` line per argument),
    so a line reader is enough and keeps this script to the standard library.
    """
    tables = {"commands": {}, "queries": {}}
    section = None
    current = None
    in_args = False
    with open(path, encoding="utf-8") as f:
        for raw in f:
            line = raw.rstrip("\n")
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            top = re.match(r"^(commands|queries):\s*$", line)
            if top:
                section, current, in_args = top.group(1), None, False
                continue
            if not line.startswith(" "):
                section = None
                continue
            entry = re.match(r"^  - name:\s*([A-Za-z_][A-Za-z0-9_]*)\s*$", line)
            if entry and section:
                current = entry.group(1)
                tables[section][current] = 0
                in_args = False
                continue
            if re.match(r"^    args:\s*$", line):
                in_args = True
                continue
            if in_args and current and re.match(r"^      - \{name:", line):
                tables[section][current] += 1
                continue
            if re.match(r"^    [a-z]", line):
                in_args = False
    if not tables["commands"] or not tables["queries"]:
        raise SystemExit(f"{path}: no commands or queries found")
    return tables["commands"], tables["queries"]


def fail(node, message):
    where = f" (line {node.lineno})" if hasattr(node, "lineno") else ""
    raise Refused(message + where)


def check_robot_call(call, table, what):
    func = call.func
    if not (isinstance(func, ast.Attribute) and isinstance(func.value, ast.Name)
            and func.value.id == "robot" and isinstance(func.value.ctx, ast.Load)
            and isinstance(func.ctx, ast.Load)):
        fail(call, f"a call of something other than robot.<{what}>")
    if func.attr not in table:
        fail(call, f"robot.{func.attr} is not a {what} of the command table")
    if call.keywords or any(isinstance(a, ast.Starred) for a in call.args):
        fail(call, "keyword or starred arguments")
    if len(call.args) != table[func.attr]:
        fail(call, f"robot.{func.attr} takes {table[func.attr]} arguments, got {len(call.args)}")
    return call.args


def check_module(tree, commands, queries):
    for node in ast.walk(tree):  # breadth-first with a queue: no recursion
        if type(node) not in NODE_TYPES:
            fail(node, f"{type(node).__name__} is not allowed in generated code")
    if not isinstance(tree, ast.Module) or len(tree.body) != 1 or tree.type_ignores:
        fail(tree, "the module must hold exactly one function")
    fn = tree.body[0]
    if not isinstance(fn, ast.FunctionDef) or fn.name != "run":
        fail(fn, "the module must define run")
    a = fn.args
    if (a.posonlyargs or a.vararg or a.kwonlyargs or a.kw_defaults or a.kwarg or a.defaults
            or len(a.args) != 1 or a.args[0].arg != "robot" or a.args[0].annotation):
        fail(fn, "run must take exactly one argument, robot")
    if fn.decorator_list or fn.returns or fn.type_comment or getattr(fn, "type_params", []):
        fail(fn, "run must be a plain function")

    stack = [("stmt", s) for s in fn.body]
    while stack:
        role, node = stack.pop()
        if role == "stmt":
            if isinstance(node, ast.Assign):
                if len(node.targets) != 1 or not isinstance(node.targets[0], ast.Name):
                    fail(node, "an assignment must bind one name")
                target = node.targets[0]
                if not isinstance(target.ctx, ast.Store) or not VARIABLE.match(target.id):
                    fail(node, f"assignment to {target.id!r}")
                stack.append(("expr", node.value))
            elif isinstance(node, ast.Expr):
                if not isinstance(node.value, ast.Call):
                    fail(node, "an expression statement that is not a command")
                stack.extend(("expr", e) for e in check_robot_call(node.value, commands, "command"))
            elif isinstance(node, ast.If):
                stack.append(("expr", node.test))
                stack.extend(("stmt", s) for s in node.body + node.orelse)
            elif isinstance(node, ast.While):
                if node.orelse:
                    fail(node, "while ... else")
                stack.append(("expr", node.test))
                stack.extend(("stmt", s) for s in node.body)
            elif isinstance(node, ast.For):
                if node.orelse or node.type_comment:
                    fail(node, "for ... else")
                if not isinstance(node.target, ast.Name) or not LOOP_VARIABLE.match(node.target.id):
                    fail(node, "a for loop must bind one RCL variable")
                stack.append(("expr", node.iter))
                stack.extend(("stmt", s) for s in node.body)
            elif not isinstance(node, (ast.Break, ast.Continue, ast.Pass)):
                fail(node, f"statement {type(node).__name__}")
            continue
        # expressions
        if isinstance(node, ast.BoolOp):
            stack.extend(("expr", v) for v in node.values)
        elif isinstance(node, ast.BinOp):
            if not isinstance(node.op, BINARY):
                fail(node, f"operator {type(node.op).__name__}")
            stack.extend([("expr", node.left), ("expr", node.right)])
        elif isinstance(node, ast.UnaryOp):
            if not isinstance(node.op, UNARY):
                fail(node, f"operator {type(node.op).__name__}")
            stack.append(("expr", node.operand))
        elif isinstance(node, ast.Compare):
            if len(node.ops) != 1 or not isinstance(node.ops[0], COMPARE):
                fail(node, "a chained or unknown comparison")
            stack.extend([("expr", node.left), ("expr", node.comparators[0])])
        elif isinstance(node, ast.Call):
            stack.extend(("expr", e) for e in check_robot_call(node, queries, "query"))
        elif isinstance(node, ast.Subscript):
            if not isinstance(node.ctx, ast.Load):
                fail(node, "a subscript that is not read")
            index = node.slice
            if isinstance(index, ast.Constant):
                if type(index.value) is not int:
                    fail(node, "a constant index that is not an int")
            elif (isinstance(index, ast.Call) and isinstance(index.func, ast.Name)
                  and index.func.id == "int" and isinstance(index.func.ctx, ast.Load)
                  and len(index.args) == 1 and not index.keywords
                  and not isinstance(index.args[0], ast.Starred)):
                stack.append(("expr", index.args[0]))
            else:
                fail(node, "an index must be int(expr) or an int constant")
            stack.append(("expr", node.value))
        elif isinstance(node, ast.Name):
            if not isinstance(node.ctx, ast.Load) or not VARIABLE.match(node.id):
                fail(node, f"name {node.id!r}")
        elif isinstance(node, ast.Constant):
            if type(node.value) not in (float, str, bool) or node.kind is not None:
                fail(node, f"constant {node.value!r}")
        elif isinstance(node, (ast.Tuple, ast.List)):
            if not isinstance(node.ctx, ast.Load):
                fail(node, "a tuple or list that is not read")
            stack.extend(("expr", e) for e in node.elts)
        else:
            fail(node, f"expression {type(node).__name__}")


class ScriptExhausted(Exception):
    pass


def as_value(value):
    """A scripted JSON value as the robot returns it: numbers are floats, positions tuples."""
    if isinstance(value, bool) or isinstance(value, str):
        return value
    if isinstance(value, (int, float)):
        return float(value)
    return [as_value(v) for v in value]


class RecordingRobot:
    def __init__(self, commands, queries, returns):
        self.calls = []
        self.returns = {name: list(values) for name, values in returns.items()}
        for name, arity in commands.items():
            setattr(self, name, self._method(name, arity, None))
        for name, arity in queries.items():
            setattr(self, name, self._method(name, arity, name))

    def _method(self, name, arity, query):
        def method(*args):
            if len(args) != arity:
                raise TypeError(f"{name} takes {arity} arguments, got {len(args)}")
            self.calls.append([name, list(args)])
            if query is None:
                return None
            script = self.returns.get(query, [])
            if not script:
                raise ScriptExhausted(f"no scripted value left for {query} (call {len(self.calls)})")
            value = as_value(script.pop(0))
            return tuple(value) if query == "get_position" else value
        return method


def plain(value):
    """A recorded argument as JSON would hold it; ints are reported, since RCL has none."""
    if isinstance(value, tuple):
        return [plain(v) for v in value]
    if isinstance(value, list):
        return [plain(v) for v in value]
    if type(value) is int:
        return {"int": value}
    return value


def same(actual, expected):
    """Equality that keeps bools, numbers, strings and lists apart (True == 1.0 in Python)."""
    if isinstance(actual, bool) or isinstance(expected, bool):
        return type(actual) is type(expected) and actual == expected
    if isinstance(actual, list) and isinstance(expected, list):
        return len(actual) == len(expected) and all(map(same, actual, expected))
    if isinstance(actual, float) and isinstance(expected, (int, float)):
        return actual == expected
    return type(actual) is type(expected) and actual == expected


def main():
    rclc, yaml_path, program = sys.argv[1], sys.argv[2], sys.argv[3]
    show = bool(os.environ.get("RCL_SHOW"))
    expected_path = os.path.splitext(program)[0] + ".calls.json"
    with open(expected_path, encoding="utf-8") as f:
        expected = json.load(f)
    commands, queries = read_command_table(yaml_path)

    run = subprocess.run([rclc, "compile", "--color", "never", program],
                         capture_output=True, timeout=120)
    stderr = run.stderr.decode("utf-8", "replace")
    want_exit = expected.get("exit", 0)
    if run.returncode != want_exit:
        print(f"rclc compile exited {run.returncode}, expected {want_exit}:\n{stderr}")
        return 1
    if want_exit != 0:
        if run.stdout:
            print("a refused program must print no module")
            return 1
        if expected.get("stderr", "") not in stderr:
            print(f"stderr lacks {expected.get('stderr')!r}:\n{stderr}")
            return 1
        return 0

    raw = run.stdout
    bad = [b for b in raw if not (b == 0x0A or 0x20 <= b <= 0x7E)]
    if bad:
        print(f"the module holds bytes other than printable ASCII and LF: {bad[:10]}")
        return 1
    source = raw.decode("ascii")
    if show:
        print(source)
    try:
        tree = ast.parse(source, filename=program)
        check_module(tree, commands, queries)
        code = compile(tree, program, "exec")
    except (SyntaxError, Refused, RecursionError, ValueError) as e:
        print(f"{program}: generated Python rejected: {type(e).__name__}: {e}")
        print(source[:4000])
        return 1

    robot = RecordingRobot(commands, queries, expected.get("returns", {}))
    namespace = {"__builtins__": {"int": int}}
    exec(code, namespace)
    try:
        namespace["run"](robot)
    except ScriptExhausted as e:
        print(f"{program}: {e}")
        return 1
    except Exception as e:  # the program itself failed: compare with what is expected
        if expected.get("raises") != type(e).__name__:
            print(f"{program}: run(robot) raised {type(e).__name__}: {e}")
            return 1
    else:
        if "raises" in expected:
            print(f"{program}: run(robot) should have raised {expected['raises']}")
            return 1
    actual = [[name, plain(args)] for name, args in robot.calls]
    if show:
        print(json.dumps(actual, ensure_ascii=False))
    if not same(actual, expected["calls"]):
        print(f"{program}: robot calls differ from {expected_path}")
        want = expected["calls"]
        first = next((i for i, (a, w) in enumerate(zip(actual, want)) if not same(a, w)),
                     min(len(actual), len(want)))
        print(f"{len(want)} calls expected, {len(actual)} made; the first difference is call "
              f"{first + 1}:")
        print("expected:", json.dumps(want[first:first + 5], ensure_ascii=False)[:2000])
        print("actual:  ", json.dumps(actual[first:first + 5], ensure_ascii=False)[:2000])
        return 1
    leftover = {k: v for k, v in robot.returns.items() if v}
    if leftover:
        print(f"{program}: scripted values never used: {leftover}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
