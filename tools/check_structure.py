"""Structure checks of the package (issue 9): run as `python tools/check_structure.py [src]`.

1. No function or method longer than 80 lines, its docstring excluded.
2. No function-level import of a package module, except in ``__init__.py`` and in the marked
   delegation block of ``Manipulator`` (kinematics.py, between the "Delegations for readers"
   and "end of the delegations" comments).
3. The import graph of the package's modules, counting imports at any level, is acyclic.
4. The layers (issue 19; the README's Layout table): a module imports only from its own layer or
   the layers below it (:data:`LAYERS`, lowest first; a package's modules share its layer). The
   package's ``__init__`` (the facade) is above all. A module missing from the table is a problem.
   The call-time imports of the delegation block (item 2) are the one exception. (The moved names
   of ``planning``, served by its module-level ``__getattr__`` through importlib, are no import
   statement: they are the compatibility block at the end of planning.py.)
5. No imported private name: ``from .x import _y`` (``_y`` not a module), ``x._y`` with ``x`` an
   imported package module, and ``obj._y`` with ``_y`` defined in another package module and not in
   this one (``self._y``/``cls._y`` and dunders aside). What another module needs is its public
   API. :data:`ALLOWED_PRIVATE` lists the exceptions still pending, each by name.

Prints every violation and exits with status 1 if there is one.
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

MAX_LINES = 80

# The layers, lowest first (the README's Layout table). A module of a package (plotting.draw) is in
# its package's layer; the underscored helper modules sit with the module they serve.
LAYERS = (
    ("_validation",),
    ("coordinates",),
    ("kinematics",),
    ("example",),
    ("singularities",),
    ("cusps",),
    ("surfaces",),
    ("assembly_modes",),
    ("cells", "_arrangement", "_cell_curves"),
    ("continuation",),
    ("segments",),
    ("strokes",),
    ("planning",),
    ("loops",),
    ("example_plan",),
    ("symbolic",),
    ("plotting", "reporting"),
    ("widgets",),
)

# Imported private names not yet turned into public API, as (importing module, "module._name")
# relative to the package: none left (the cells' files use the public names of the private
# modules they import); nothing may be added.
ALLOWED_PRIVATE = frozenset()
BLOCK_START = "Delegations for readers"
BLOCK_END = "end of the delegations"


def _body_lines(node):
    """Lines of a function from its first statement after the docstring to its end."""
    body = node.body
    if (
        body
        and isinstance(body[0], ast.Expr)
        and isinstance(body[0].value, ast.Constant)
        and isinstance(body[0].value.value, str)
    ):
        body = body[1:]
    if not body:
        return 0
    return node.end_lineno - body[0].lineno + 1


def _delegation_lines(text):
    """Line numbers (1-based) inside the delegation block, or an empty range."""
    lines = text.splitlines()
    start = next((i for i, line in enumerate(lines, 1) if BLOCK_START in line), None)
    end = next((i for i, line in enumerate(lines, 1) if BLOCK_END in line), None)
    return range(start, end + 1) if start and end else range(0)


def _module_name(path, root):
    rel = path.relative_to(root).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _from_prefix(node, module, is_package):
    """The module a ``from ... import`` statement imports from, relative imports resolved."""
    base = module.split(".") if is_package else module.split(".")[:-1]
    if node.level:
        base = base[: len(base) - (node.level - 1)] if node.level > 1 else base
        return ".".join(base + ([node.module] if node.module else []))
    return node.module or ""


def _imported(node, module, is_package, modules=()):
    """Package modules named by an import node, as dotted names (relative imports resolved).

    ``from p import x`` names the module ``p.x`` if there is one, else ``p`` (x is a name in p).
    """
    if isinstance(node, ast.Import):
        return [alias.name for alias in node.names]
    prefix = _from_prefix(node, module, is_package)
    names = set()
    for alias in node.names:
        sub = f"{prefix}.{alias.name}"
        names.add(sub if sub in modules else prefix)
    return sorted(names)


def _layer(module):
    """The layer index of a package module (None for the package itself), or -1 if not in LAYERS."""
    parts = module.split(".")
    if len(parts) < 2:
        return None
    return next((i for i, names in enumerate(LAYERS) if parts[1] in names), -1)


def _private(name):
    return name.startswith("_") and not name.startswith("__")


def _defined(tree):
    """Names a module defines: functions, classes, assigned names and attributes (self._x = ...)."""
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            names.add(node.id)
        elif isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Store):
            names.add(node.attr)
        elif isinstance(node, ast.alias):
            names.add((node.asname or node.name).split(".")[0])
    return names


def _private_uses(name, tree, is_package, modules, defined):
    """(line, "module._name") of every private name ``name`` takes from another package module."""
    found, bound = [], {}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            prefix = _from_prefix(node, name, is_package)
            for alias in node.names:
                sub = f"{prefix}.{alias.name}"
                if sub in modules:
                    bound[alias.asname or alias.name] = sub
                elif _private(alias.name) and prefix in modules:
                    found.append((node.lineno, sub))
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name in modules and alias.asname:
                    bound[alias.asname] = alias.name
    owners = {}
    for other, names in defined.items():
        if other != name:
            for n in names:
                owners.setdefault(n, other)
    for node in ast.walk(tree):
        if not (isinstance(node, ast.Attribute) and _private(node.attr)):
            continue
        value = node.value
        if isinstance(value, ast.Name) and value.id in ("self", "cls"):
            continue
        if isinstance(value, ast.Name) and value.id in bound:
            target = f"{bound[value.id]}.{node.attr}"
            if target not in modules:
                found.append((node.lineno, target))
        elif node.attr not in defined[name] and node.attr in owners:
            found.append((node.lineno, f"{owners[node.attr]}.{node.attr}"))
    return found


def _short(module):
    return module.split(".", 1)[1] if "." in module else module


def check(src):
    root = Path(src)
    files = sorted(root.rglob("*.py"))
    modules = {_module_name(p, root): p for p in files}
    trees = {name: ast.parse(path.read_text()) for name, path in modules.items()}
    defined = {name: _defined(tree) for name, tree in trees.items()}
    problems, graph = [], {name: set() for name in modules}
    for name, path in modules.items():
        text = path.read_text()
        tree = trees[name]
        block = _delegation_lines(text)
        is_package = path.name == "__init__.py"
        layer = _layer(name)
        if layer == -1:
            problems.append(f"{path}: {name} is not in the layer table (LAYERS of tools/check_structure.py)")
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                n = _body_lines(node)
                if n > MAX_LINES:
                    problems.append(f"{path}:{node.lineno}: {node.name} has {n} lines (> {MAX_LINES})")
                for inner in ast.walk(node):
                    if isinstance(inner, (ast.Import, ast.ImportFrom)):
                        targets = [t for t in _imported(inner, name, is_package, modules) if t in modules]
                        if targets and not is_package and inner.lineno not in block:
                            problems.append(
                                f"{path}:{inner.lineno}: function-level import of "
                                f"{', '.join(sorted(set(targets)))} in {node.name}"
                            )
            if isinstance(node, (ast.Import, ast.ImportFrom)) and node.lineno not in block:
                for target in _imported(node, name, is_package, modules):
                    if target in modules and target != name:
                        graph[name].add(target)
                        up = _layer(target)
                        if layer not in (None, -1) and up not in (None, -1) and up > layer:
                            problems.append(
                                f"{path}:{node.lineno}: {name} imports {target}, a higher layer "
                                f"({LAYERS[up][0]} above {LAYERS[layer][0]})"
                            )
                        elif layer not in (None, -1) and up is None:
                            problems.append(
                                f"{path}:{node.lineno}: {name} imports the package {target}, the top layer"
                            )
        for line, target in _private_uses(name, tree, is_package, modules, defined):
            if (_short(name), _short(target)) not in ALLOWED_PRIVATE:
                problems.append(f"{path}:{line}: {name} uses {target}, a private name of another module")
    problems += [f"import cycle: {' -> '.join(cycle)}" for cycle in _cycles(graph)]
    return problems


def _cycles(graph):
    """One cycle per strongly connected part of the import graph (a package importing its own
    modules, as ``__init__`` does, is not a cycle unless a module imports the package back)."""
    state, stack, found = {}, [], []

    def visit(node):
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph[node]):
            if state.get(nxt) == 1:
                found.append(stack[stack.index(nxt) :] + [nxt])
            elif nxt not in state:
                visit(nxt)
        stack.pop()
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node)
    return found


def main(argv):
    src = argv[1] if len(argv) > 1 else str(Path(__file__).resolve().parent.parent / "src")
    problems = check(src)
    for line in problems:
        print(line)
    print(f"{len(problems)} problem(s) in {src}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
