"""The examples shipped inside the package: ``hyperspring examples`` lists and copies them.

A wheel carries the repository's ``examples/`` folder as package data
(``hyperspring/examples/``): Python scripts that each run on their own, as small demos
(``python doorway.py``), and their C++ twins with the CMakeLists.txt that builds them
against an installed hyperspring. In a source checkout without an installed copy the
repository's own folder is used.
"""
from __future__ import annotations

import argparse
import ast
import sys
from pathlib import Path
from typing import Callable, Dict, List, Sequence, TypeVar

from .shipped import package_folder

_SUFFIXES = (".py", ".cpp", ".txt")
_Parser = TypeVar("_Parser", bound=argparse.ArgumentParser)

__all__ = ["examples_root", "examples", "describe", "copy_examples", "add_commands", "cmd_examples"]


def examples_root() -> Path:
    """The folder of the shipped examples (installed package data, else the checkout's ``examples/``)."""
    return package_folder("examples", "doorway.py", "examples")


def examples() -> List[Path]:
    """Every shipped example file (Python first, then C++ and the CMake file), by name."""
    root = examples_root()
    files = [p for p in sorted(root.rglob("*")) if p.is_file() and p.suffix in _SUFFIXES]
    return sorted(files, key=lambda p: (p.suffix != ".py", p.relative_to(root).as_posix()))


def describe(path: Path) -> str:
    """The first line of an example's docstring (Python) or leading comment (C++, CMake)."""
    text = path.read_text()
    if path.suffix == ".py":
        doc = ast.get_docstring(ast.parse(text)) or ""
        return doc.splitlines()[0] if doc else ""
    for line in text.splitlines():
        if line.startswith(("//", "#")):
            return line.lstrip("/# ").strip()
    return ""


def copy_examples(dest: Path, names: Sequence[str] = (), *, force: bool = False) -> List[Path]:
    """Copy the named examples (file names, e.g. ``doorway.py``; none: all) into ``dest``, layout kept.

    Refuses (ValueError) to overwrite a file that differs unless ``force``; an unknown name is a
    ValueError listing the known ones. Each file is written whole (temporary file, then renamed).
    """
    root = examples_root()
    every = examples()
    by_name = {p.relative_to(root).as_posix(): p for p in every}
    by_name.update({p.name: p for p in every})
    unknown = [n for n in names if n not in by_name]
    if unknown:
        raise ValueError(f"examples: no example {', '.join(map(repr, unknown))} (shipped: "
                         f"{', '.join(p.relative_to(root).as_posix() for p in every)})")
    chosen = [by_name[n] for n in names] if names else every
    plan = [(f, Path(dest) / f.relative_to(root)) for f in chosen]
    clash = [str(t) for f, t in plan if t.exists() and (t.is_dir() or t.read_bytes() != f.read_bytes())]
    if clash and not force:
        raise ValueError(f"examples copy: would overwrite {', '.join(clash)} (use --force)")
    for f, t in plan:
        t.parent.mkdir(parents=True, exist_ok=True)
        tmp = t.with_name(f".{t.name}.tmp")
        tmp.write_bytes(f.read_bytes())
        tmp.replace(t)
    return [t for _, t in plan]


def add_commands(sub: "argparse._SubParsersAction[_Parser]") -> None:
    """Register ``hyperspring examples`` on the CLI's sub-parsers."""
    e = sub.add_parser("examples", help="list or copy the examples shipped in the package",
                       description="The examples shipped with the package: small self-contained demos in Python "
                       "(each runs on its own: `python doorway.py`) and their C++ twins. Without an action: list "
                       "them. `copy [NAME ...] DIR` copies the named ones (default: all) into DIR.")
    e.add_argument("action", nargs="?", choices=("list", "copy"), default="list")
    e.add_argument("args", nargs="*", metavar="NAME|DIR", help="copy: the examples to copy (default all), then DIR")
    e.add_argument("--force", action="store_true", help="copy: overwrite differing files")


def cmd_examples(args: argparse.Namespace) -> int:
    """``hyperspring examples``: list (default) or ``copy [NAME ...] DIR``."""
    if args.action == "list":
        root = examples_root()
        width = max(len(p.relative_to(root).as_posix()) for p in examples())
        for p in examples():
            print(f"  {p.relative_to(root).as_posix():<{width}}  {describe(p)}")
        print(f"folder: {root}\ncopy them: hyperspring examples copy DIR; run one: python DIR/doorway.py")
        return 0
    if not args.args:
        raise ValueError("examples copy: DIR is missing (usage: hyperspring examples copy [NAME ...] DIR)")
    *names, dest = args.args
    written = copy_examples(Path(dest), names, force=args.force)
    for f in written:
        print(f)
    print(f"run one with: python {Path(dest) / 'doorway.py'}", file=sys.stderr)
    return 0


COMMANDS: Dict[str, Callable[[argparse.Namespace], int]] = {"examples": cmd_examples}
