"""Structure figures of the code base, for before/after comparisons of refactorings.

    .venv/bin/python scripts/code_metrics.py [ROOT]

Prints: lines of Python per package, the longest functions, import circles between the
project's modules (every import counts, also those inside functions: an import that a
function hides is still a circle), and how many public functions and methods have a
numpydoc ``Parameters`` section (of those that take parameters), in all and per package:
the first count (every function not named ``_x``, nested ones and methods of private
classes too) is the one earlier notes compare with; the per-package counts take the
public API only (module-level functions and methods of public classes) and count a
function as documented when its ``Parameters`` section names every parameter, the shared
texts of ``motion_core.infrastructure.docs`` (``%(key)s``) filled in. ``ROOT`` defaults to
this checkout; give another (e.g. a ``git worktree`` of an older commit) to compare.
"""
from __future__ import annotations

import ast
import re
import runpy
import sys
from pathlib import Path

PACKAGES = ("motion_core", "stimuli", "studies", "consent", "analysis")


def modules(root: Path) -> dict:
    out = {}
    for pkg in PACKAGES:
        for path in sorted((root / pkg).rglob("*.py")):
            rel = path.relative_to(root).with_suffix("")
            name = ".".join(rel.parts[:-1] if rel.name == "__init__" else rel.parts)
            out[name] = path
    return out


def _imports(name: str, tree, known: set) -> set:
    found = set()
    package = name if name in known and (name + ".__init__") else name
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parts = name.split(".")
                anchor = parts[: len(parts) - node.level + (1 if _is_package(package, known) else 0)]
                base = ".".join(anchor + ([base] if base else []))
            found.add(base)
            found |= {f"{base}.{a.name}" for a in node.names}
    return {m for m in found if m in known}


def _is_package(name, known) -> bool:
    return any(k.startswith(name + ".") for k in known)


def import_circles(mods: dict) -> list:
    """Strongly connected groups of two or more modules (Tarjan)."""
    known = set(mods)
    graph = {m: _imports(m, ast.parse(p.read_text(encoding="utf-8")), known) - {m} for m, p in mods.items()}
    # a package's __init__ re-exporting its modules is not a circle with them
    graph = {m: {d for d in deps if not d.startswith(m + ".")} for m, deps in graph.items()}
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                on.discard(w)
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                out.append(sorted(group))

    sys.setrecursionlimit(10000)
    for v in graph:
        if v not in index:
            visit(v)
    return out


def functions(mods: dict):
    for name, path in mods.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                yield name, node


def code_lines(node) -> int:
    """Lines of a function from its ``def`` to its end, its docstring left out (a function
    does not grow long by being documented)."""
    lines = node.end_lineno - node.lineno + 1
    first = node.body[0]
    if isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant) and isinstance(first.value.value, str):
        lines -= first.end_lineno - first.lineno + 1
    return lines


def public_api(mods: dict):
    """``(module, function node, parameter names)`` of every public function and method that
    takes parameters: module-level functions and methods of public classes (nested at any
    depth in public classes), not named ``_x``; a method's ``self`` or ``cls`` and internal
    ``_x`` parameters left out, ``*args``
    and ``**kwargs`` named without their stars."""
    def visit(module, body, in_class):
        for node in body:
            if isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
                yield from visit(module, node.body, True)
            elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and not node.name.startswith("_"):
                a = node.args
                positional = [x.arg for x in a.posonlyargs + a.args]
                static = any(isinstance(d, ast.Name) and d.id == "staticmethod" for d in node.decorator_list)
                if in_class and not static and positional and positional[0] in ("self", "cls"):
                    positional = positional[1:]
                names = positional + [x.arg for x in a.kwonlyargs] + \
                    [x.arg for x in (a.vararg, a.kwarg) if x is not None]
                names = [n for n in names if not n.startswith("_")]
                if names:
                    yield module, node, names

    for name, path in mods.items():
        yield from visit(name, ast.parse(path.read_text(encoding="utf-8")).body, False)


def shared_texts(root: Path) -> dict:
    """The ``docdict`` of ``root``'s ``motion_core/infrastructure/docs.py`` (empty where there is none)."""
    path = root / "motion_core" / "infrastructure" / "docs.py"
    return runpy.run_path(str(path))["docdict"] if path.is_file() else {}


_SECTION = re.compile(r"^Parameters\n-+\n(.*?)(?=^\S[^\n]*\n-{3,}\n|\Z)", re.S | re.M)


def documented_parameters(docstring: str, docdict: dict) -> set:
    """The names the numpydoc ``Parameters`` section of a (dedented) docstring describes, its
    ``%(key)s`` filled from ``docdict``: each item line at the section's left edge, ``name``
    or ``a, b : type`` (``*args`` counts as ``args``)."""
    filled = re.sub(r"%\((\w+)\)s", lambda m: docdict.get(m.group(1), m.group(0)).strip("\n"), docstring)
    section = _SECTION.search(filled)
    if section is None:
        return set()
    names = set()
    for line in section.group(1).splitlines():
        if line and not line[0].isspace():
            names |= {n.strip().lstrip("*") for n in line.split(" : ")[0].split(",")}
    return names


def undocumented(root: Path, mods: dict):
    """``(module, function, missing names)`` of the public API whose Parameters section
    leaves a parameter out (all of them when it has none)."""
    docdict = shared_texts(root)
    for module, node, names in public_api(mods):
        missing = [n for n in names if n not in documented_parameters(ast.get_docstring(node) or "", docdict)]
        if missing:
            yield module, node.name, missing


def undescribed(root: Path, mods: dict):
    """``(module, function, item line)`` of every Parameters item of the public API that
    has a name and type but no text under it (``%(key)s`` filled first)."""
    docdict = shared_texts(root)
    for module, node, _ in public_api(mods):
        doc = ast.get_docstring(node) or ""
        filled = re.sub(r"%\((\w+)\)s", lambda m: docdict.get(m.group(1), m.group(0)).strip("\n"), doc)
        section = _SECTION.search(filled)
        lines = section.group(1).splitlines() if section else []
        for i, line in enumerate(lines):
            following = lines[i + 1] if i + 1 < len(lines) else ""
            if line and not line[0].isspace() and not (following[:1].isspace() and following.strip()):
                yield module, node.name, line


def main(argv=None) -> int:
    root = Path(argv[0] if argv else Path(__file__).resolve().parents[1])
    mods = modules(root)
    print(f"code metrics of {root}")
    for pkg in PACKAGES:
        lines = sum(len(p.read_text(encoding="utf-8").splitlines()) for m, p in mods.items()
                    if m == pkg or m.startswith(pkg + "."))
        print(f"  {pkg:12s} {lines:6d} lines")
    funcs = list(functions(mods))
    longest = sorted(((code_lines(n), f"{m}.{n.name}") for m, n in funcs), reverse=True)[:8]
    print("longest functions: " + ", ".join(f"{name} {length}" for length, name in longest))
    print(f"functions over 80 lines (docstrings left out): {sum(1 for m, n in funcs if code_lines(n) > 80)}")
    circles = import_circles(mods)
    print(f"import circles: {len(circles)}" + "".join(f"\n  {' -> '.join(c)}" for c in circles))
    public = [(m, n) for m, n in funcs if not n.name.startswith("_") and
              [a for a in n.args.args if a.arg not in ("self", "cls")] + n.args.kwonlyargs]
    documented = [1 for m, n in public if "Parameters\n" in (ast.get_docstring(n) or "")]
    print(f"public functions with parameters: {len(public)}; with a numpydoc Parameters section: "
          f"{len(documented)} ({100 * len(documented) / max(len(public), 1):.0f}%)")
    api = [m for m, _, _ in public_api(mods)]
    left = [m for m, _, _ in undocumented(root, mods)]
    print("public API with parameters, Parameters section naming every one (per package):")
    for pkg in PACKAGES:
        mine = [m for m in api if m == pkg or m.startswith(pkg + ".")]
        done = len(mine) - sum(1 for m in left if m == pkg or m.startswith(pkg + "."))
        print(f"  {pkg:12s} {done:4d} of {len(mine):4d} ({100 * done / max(len(mine), 1):.0f}%)")
    print(f"  {'all':12s} {len(api) - len(left):4d} of {len(api):4d}")
    print(f"public API parameters typed but not described: {len(list(undescribed(root, mods)))}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
