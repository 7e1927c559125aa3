#!/usr/bin/env python3
"""The words of RCL, read from grammar/ — the one source every editor grammar is made from.

grammar/rcl.grammar names the keywords and operators (quoted tokens); grammar/commands.yaml
names the commands and perception queries. Editors get their highlighting from here, so an
editor cannot call a word a keyword that the compiler does not (or miss one it does).
"""
import json
import pathlib
import re
import sys

import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]
GRAMMAR = ROOT / "grammar" / "rcl.grammar"
COMMANDS = ROOT / "grammar" / "commands.yaml"

# How each quoted word of the grammar is highlighted. A word of the grammar missing here fails
# the generation: a new keyword needs a decision, never a silent default.
WORD_CLASSES = {
    "control": {"if", "elif", "else", "while", "for", "break", "continue", "pass"},
    "operator_word": {"and", "or", "not", "in"},
    "constant": {"True", "False"},
}


def _strip_comments(text):
    return "\n".join(line.split("//", 1)[0] for line in text.splitlines())


def words(grammar_path=GRAMMAR, commands_path=COMMANDS):
    grammar = _strip_comments(pathlib.Path(grammar_path).read_text(encoding="utf-8"))
    quoted = sorted(set(re.findall(r"'([^']+)'", grammar)))
    keywords = [q for q in quoted if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", q)]
    operators = [q for q in quoted if q not in keywords]
    classified = {name: sorted(k for k in keywords if k in members)
                  for name, members in WORD_CLASSES.items()}
    unclassified = sorted(set(keywords) - set().union(*WORD_CLASSES.values()))
    if unclassified:
        sys.exit(f"rcl_words: grammar keywords with no highlighting class: {unclassified} "
                 f"(add them to WORD_CLASSES in {__file__})")
    table = yaml.safe_load(pathlib.Path(commands_path).read_text(encoding="utf-8"))
    commands = [c["name"] for c in table.get("commands", [])]
    queries = [q["name"] for q in table.get("queries", [])]
    return {
        "control": classified["control"],
        "operator_words": classified["operator_word"],
        "constants": classified["constant"],
        "commands": commands,
        "queries": queries,
        "operators": sorted(operators, key=lambda o: (-len(o), o)),
        "escapes": ["\\\\", "\\\"", "\\'", "\\n", "\\t", "\\r"],
    }


if __name__ == "__main__":
    json.dump(words(), sys.stdout, indent=2)
    print()
