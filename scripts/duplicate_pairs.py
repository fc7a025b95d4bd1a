"""Count the pairs `duplicates` reports that are code, not docstrings or boilerplate.

    python3 scripts/duplicate_pairs.py [--list]     # run from the checkout to measure

Reads ``duplicates --most 200 --seconds 60`` (the tool library's command). A pair is
"doc" when more than half the lines of both its sides are docstring lines (found with
``ast``); a pair the tool marks ``boilerplate`` is not counted; every other pair is a
code pair. Issue 21 measured with it: 18 code pairs on main before, 9 after.
"""
import ast
import re
import subprocess
import sys


def docstring_lines(path: str) -> set:
    """Line numbers of the docstrings and bare string statements of ``path``."""
    try:
        tree = ast.parse(open(path, encoding="utf-8").read())
    except (OSError, SyntaxError, UnicodeDecodeError):
        return set()
    lines = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant) and isinstance(node.value.value, str):
            lines |= set(range(node.lineno, node.end_lineno + 1))
    return lines


def main() -> None:
    out = subprocess.run(["duplicates", "--most", "200", "--seconds", "60"], capture_output=True, text=True,
                         check=True).stdout.splitlines()
    rows, code = [], 0
    for line in out[1:]:
        m = re.match(r"(D\d+) (\S+):(\d+)-(\d+) ~ (\S+):(\d+)-(\d+)(.*)", line)
        if not m:
            continue
        _, f1, a1, b1, f2, a2, b2, rest = m.groups()
        share = [len(docstring_lines(f) & set(range(int(a), int(b) + 1))) / (int(b) - int(a) + 1)
                 if f.endswith(".py") else 0 for f, a, b in ((f1, a1, b1), (f2, a2, b2))]
        kind = "doc" if min(share) > 0.5 else ("boilerplate" if "boilerplate" in rest else "code")
        code += kind == "code"
        rows.append(f"{kind:11} {line}")
    print(f"code pairs (not docstrings, not boilerplate): {code} of {len(rows)}")
    if "--list" in sys.argv:
        print("\n".join(rows))


if __name__ == "__main__":
    main()
