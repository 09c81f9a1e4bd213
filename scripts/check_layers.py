"""Checks the layering that docs/architecture.md declares: reads the C++ include graph (src/,
include/, bindings/) and the Python import graph (python/hyperspring), and fails on

- an upward edge: a file that includes or imports a file of a higher layer;
- a cycle: C++ files that include each other, Python modules that import each other (imports
  inside functions count: a cycle they hide is still a cycle; `if TYPE_CHECKING:` blocks do not),
  or Python subpackages that import each other;
- a private name (`_x`) imported from a module of another Python subpackage;
- a file that no layer claims.

The layers, lowest first, and the paths each one owns are the ```layers block of
docs/architecture.md: the one place the order is written. Prints every finding; exits 1 if any.

Usage: python scripts/check_layers.py [--root DIR]
"""
from __future__ import annotations

import argparse
import ast
import re
import sys
from pathlib import Path

CPP_DIRS = ("src", "include", "bindings")
CPP_SUFFIXES = {".cpp", ".hpp", ".h", ".cc"}
PY_PACKAGE = "python/hyperspring"
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]', re.M)


def read_layers(root: Path) -> list[tuple[str, list[str]]]:
    """[(layer, [path prefixes])] in order, lowest first, from docs/architecture.md."""
    text = (root / "docs" / "architecture.md").read_text(encoding="utf-8")
    block = re.search(r"^```layers\n(.*?)^```", text, re.S | re.M)
    if block is None:
        raise SystemExit("docs/architecture.md has no ```layers block")
    layers = []
    for line in block.group(1).splitlines():
        words = line.split()
        if words:
            layers.append((words[0], [w.rstrip("/") for w in words[1:]]))
    return layers


class Layers:
    def __init__(self, layers: list[tuple[str, list[str]]]):
        self.rank = {name: i for i, (name, _) in enumerate(layers)}
        self.prefixes = sorted(((p, name) for name, ps in layers for p in ps), key=lambda x: -len(x[0]))

    def of(self, rel: str) -> str | None:
        for prefix, name in self.prefixes:
            if rel == prefix or rel.startswith(prefix + "/"):
                return name
        return None


def cpp_files(root: Path) -> list[str]:
    out = []
    for d in CPP_DIRS:
        if (root / d).is_dir():
            out += [p.relative_to(root).as_posix() for p in sorted((root / d).rglob("*")) if p.suffix in CPP_SUFFIXES]
    return out


def cpp_edges(root: Path, files: list[str]) -> dict[str, set[str]]:
    """File -> the project files it includes (an include that is not found in the tree is external)."""
    known = set(files)
    edges: dict[str, set[str]] = {}
    for rel in files:
        targets = set()
        for name in INCLUDE.findall((root / rel).read_text(encoding="utf-8", errors="replace")):
            for base in (str(Path(rel).parent), "src", "include", "bindings"):
                cand = Path(base, name).as_posix()
                if cand in known:
                    targets.add(cand)
                    break
        edges[rel] = targets
    return edges


def py_modules(root: Path) -> dict[str, str]:
    """Dotted module name -> file, for every module of the package (stub-only modules included)."""
    base = root / PY_PACKAGE
    out: dict[str, str] = {}
    for p in sorted(base.rglob("*.py*")):
        if p.suffix not in (".py", ".pyi"):
            continue
        parts = list(p.relative_to(base.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out.setdefault(".".join(parts), p.relative_to(root).as_posix())
    return out


def _runtime_nodes(tree: ast.AST):
    """Every import node that runs (those under `if TYPE_CHECKING:` excluded)."""
    stack = [tree]
    while stack:
        node = stack.pop()
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            stack.extend(node.orelse)
            continue
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            yield node
        stack.extend(ast.iter_child_nodes(node))


def py_imports(root: Path, mods: dict[str, str]) -> tuple[dict[str, set[str]], list[str]]:
    """Module -> the package's modules it imports; and the private names imported across subpackages."""
    edges: dict[str, set[str]] = {}
    private: list[str] = []
    for mod, rel in mods.items():
        if rel.endswith(".pyi"):
            edges[mod] = set()
            continue
        is_pkg = rel.endswith("__init__.py")
        here = mod if is_pkg else mod.rpartition(".")[0]
        targets: set[str] = set()
        for node in _runtime_nodes(ast.parse((root / rel).read_text(encoding="utf-8"), rel)):
            if isinstance(node, ast.Import):
                targets |= {a.name for a in node.names if a.name in mods}
                continue
            src = node.module or ""
            if node.level:
                parts = here.split(".")
                parts = parts[: len(parts) - node.level + 1]
                src = ".".join(parts + ([src] if src else []))
            for alias in node.names:
                sub = f"{src}.{alias.name}"
                if sub in mods:
                    targets.add(sub)
                elif src in mods:
                    targets.add(src)
                    if alias.name.startswith("_") and subpackage(src) != subpackage(mod):
                        private.append(f"{rel}: imports the private name {alias.name} from {src}")
        targets.discard(mod)
        edges[mod] = targets
    return edges, private


def subpackage(mod: str) -> str:
    """hyperspring.evaluation.harness -> hyperspring.evaluation; top-level modules -> hyperspring."""
    parts = mod.split(".")
    return ".".join(parts[:2]) if len(parts) > 2 else parts[0]


def cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one node (Tarjan), each sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []
    counter = [0]

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(max(10000, sys.getrecursionlimit()))
    for v in sorted(edges):
        if v not in index:
            visit(v)
    return out


def upward(edges: dict[str, set[str]], layer_of, layers: Layers, name_of=lambda x: x) -> list[str]:
    out = []
    for a in sorted(edges):
        for b in sorted(edges[a]):
            la, lb = layer_of(a), layer_of(b)
            if la and lb and layers.rank[lb] > layers.rank[la]:
                out.append(f"upward edge: {name_of(a)} ({la}) -> {name_of(b)} ({lb})")
    return out


def check(root: Path) -> list[str]:
    layers = Layers(read_layers(root))
    problems: list[str] = []
    files = cpp_files(root)
    mods = py_modules(root)
    for rel in files + list(mods.values()):
        if layers.of(rel) is None:
            problems.append(f"no layer claims {rel} (docs/architecture.md, ```layers)")
    cpp = cpp_edges(root, files)
    problems += upward(cpp, layers.of, layers)
    problems += [f"include cycle: {' <-> '.join(c)}" for c in cycles(cpp)]
    py, private = py_imports(root, mods)
    problems += upward(py, lambda m: layers.of(mods[m]), layers)
    problems += [f"import cycle: {' <-> '.join(c)}" for c in cycles(py)]
    packages: dict[str, set[str]] = {}
    for a, targets in py.items():
        packages.setdefault(subpackage(a), set()).update(
            subpackage(b) for b in targets if subpackage(b) != subpackage(a) and subpackage(a) != "hyperspring")
    problems += [f"subpackage cycle: {' <-> '.join(c)}" for c in cycles(packages)]
    return problems + private


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", type=Path, default=Path(__file__).resolve().parent.parent)
    args = ap.parse_args(argv)
    problems = check(args.root)
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} layering problem(s)", file=sys.stderr)
        return 1
    print("layers: no upward edge, no cycle")
    return 0


if __name__ == "__main__":
    sys.exit(main())
