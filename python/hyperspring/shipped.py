"""The scenarios, families, maps and format documents shipped inside the package.

A wheel carries the repository's whole ``scenarios/`` tree as package data
(``hyperspring/scenarios/``: scenario files, ``families/``, ``maps/``, ``barn/``
and any other folder added there) and the file-format documents
(``hyperspring/docs/``: ``scenarios.md``, ``evaluation.md``). In a source checkout
without an installed copy the repository's own folders are used.

Every command that reads a scenario or family file also takes a shipped one by
name (:func:`resolve`): ``hyperspring run doorway``, ``hyperspring evaluate doorway``
(families first for ``evaluate``). ``hyperspring scenarios`` lists, shows and copies
them (:func:`add_commands`).
"""
from __future__ import annotations

import argparse
import difflib
import os
import shutil
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Dict, Iterator, List, Optional, Set, TypeVar, Union

from . import yaml_limits
from .safe_io import regular_file_problem

PathLike = Union[str, "os.PathLike[str]"]
_Parser = TypeVar("_Parser", bound=argparse.ArgumentParser)
_HERE = Path(__file__).resolve().parent
_REPO = _HERE.parent.parent  # python/hyperspring -> the checkout's root (source-tree use only)
#: extensions of files a scenario or family may refer to (maps, map images, data)
_DATA_SUFFIXES = (".yaml", ".yml", ".json", ".pgm", ".png", ".bmp", ".jpg", ".jpeg", ".csv", ".npy")
#: the format documents, by topic
FORMATS = {"scenario": "scenarios.md", "family": "evaluation.md"}

__all__ = ["FORMATS", "Shipped", "scenarios_root", "docs_root", "shipped", "resolve", "referenced_files", "copy",
           "format_doc", "add_commands", "cmd_scenarios"]


def package_folder(name: str, marker: str, what: str) -> Path:
    """The shipped folder ``name`` (installed package data, else the checkout's ``name/``): the first
    that holds ``marker``; FileNotFoundError naming both otherwise (``what``: the folder's contents)."""
    for root in (_HERE / name, _REPO / name):
        if (root / marker).is_file():
            return root
    raise FileNotFoundError(f"no {what}: neither {_HERE / name} nor {_REPO / name} holds {marker} "
                            "(a broken installation?)")


def scenarios_root() -> Path:
    """The folder of the shipped scenarios (installed package data, else the checkout's ``scenarios/``)."""
    return package_folder("scenarios", "doorway.yaml", "shipped scenarios")


def docs_root() -> Path:
    """The folder of the shipped format documents (installed package data, else the checkout's ``docs/``)."""
    return package_folder("docs", FORMATS["scenario"], "format documents")


@dataclass(frozen=True)
class Shipped:
    """One shipped file: ``name`` (its path below the scenarios folder, without ``.yaml``), kind, path."""

    name: str
    kind: str  #: "scenario" (hyperspring-scenario/1) or "family" (hyperspring-family/1)
    path: Path
    description: str


def _describe(path: Path) -> Optional[Shipped]:
    try:
        raw = yaml_limits.load_file(path)
    except (OSError, ValueError):
        return None
    if not isinstance(raw, dict) or not str(raw.get("format", "")).startswith(("hyperspring-scenario/",
                                                                               "hyperspring-family/")):
        return None  # a map's YAML or another data file
    kind = "family" if str(raw["format"]).startswith("hyperspring-family/") else "scenario"
    text = " ".join(str(raw.get("description", "")).split())
    name = path.relative_to(scenarios_root()).with_suffix("").as_posix()
    return Shipped(name=name, kind=kind, path=path, description=text)


def shipped() -> List[Shipped]:
    """Every shipped scenario and family file, scenarios first, each sorted by name."""
    found = [s for p in sorted(scenarios_root().rglob("*.yaml")) if (s := _describe(p)) is not None]
    return sorted(found, key=lambda s: (s.kind != "scenario", s.name))


def resolve(name_or_path: PathLike, kind: str = "scenario") -> Path:
    """A scenario (or family) file: ``name_or_path`` itself when it is an existing file, else a shipped one.

    Shipped names are paths below the scenarios folder without ``.yaml`` (``doorway``,
    ``families/doorway``); with ``kind="family"`` a bare name is looked up in ``families/``
    first. Raises FileNotFoundError naming the argument, the closest shipped names (did you
    mean ...?) and all of them otherwise, and ValueError when the file is the other kind (a
    family where a scenario is expected, or back); ``kind="any"`` takes either.
    """
    given = Path(name_or_path)
    if given.is_file():
        return _of_kind(given, kind, os.fspath(name_or_path))
    text = os.fspath(name_or_path)
    stem = text[:-5] if text.endswith(".yaml") else text
    if not given.is_absolute() and ".." not in Path(stem).parts:
        root = scenarios_root()
        order = [f"families/{stem}", stem] if kind == "family" else [stem, f"families/{stem}"]
        for candidate in order:
            path = root / f"{candidate}.yaml"
            if path.is_file() and _describe(path) is not None:
                return _of_kind(path, kind, text)
    known = [s for s in shipped() if kind in (s.kind, "any")]
    names = [s.name for s in known] + [s.name.split("/")[-1] for s in known if "/" in s.name]
    close = difflib.get_close_matches(stem, names, n=3, cutoff=0.6)
    hint = f"; did you mean {' or '.join(repr(c) for c in close)}?" if close else ""
    raise FileNotFoundError(f"{text}: no such file, and not a shipped {kind if kind != 'any' else 'scenario or family'} "
                            f"(shipped: {', '.join(s.name for s in known)}; `hyperspring scenarios` lists them){hint}")


def _of_kind(path: Path, kind: str, given: str) -> Path:
    """``path``, unless it is the other kind of file (a family given where a scenario is expected, or back)."""
    other = _format_kind(path) if kind != "any" else None
    if other is None or other == kind:
        return path
    if other == "family":
        raise ValueError(f"{given}: is a scene family (hyperspring-family/1), not a scenario; run its scenes "
                         f"with `hyperspring evaluate {given}`, or one scenario with `hyperspring run NAME` "
                         "(`hyperspring scenarios` lists both)")
    raise ValueError(f"{given}: is a scenario (hyperspring-scenario/1), not a scene family; run it with "
                     f"`hyperspring run {given}` (`hyperspring scenarios` lists the families)")


def _format_kind(path: Path) -> Optional[str]:
    """"scenario" or "family" by the file's ``format:`` key; None when it has none (the loader reports that)."""
    try:
        raw = yaml_limits.load_file(path)
    except (OSError, UnicodeDecodeError, ValueError):
        return None  # the loader names the problem
    fmt = str(raw.get("format", "")) if isinstance(raw, dict) else ""
    if fmt.startswith("hyperspring-family/"):
        return "family"
    return "scenario" if fmt.startswith("hyperspring-scenario/") else None


def _strings(node: object) -> Iterator[str]:
    if isinstance(node, str):
        yield node
    elif isinstance(node, dict):
        for v in node.values():
            yield from _strings(v)
    elif isinstance(node, list):
        for v in node:
            yield from _strings(v)


def referenced_files(path: PathLike, limit: int = 1000) -> List[Path]:
    """The data files a shipped scenario, family or map YAML refers to, recursively (map YAML → its image).

    Every string value ending in a data extension that names an existing regular file
    relative to the referring file's folder counts. YAML files are read through the bounded
    loader (a file over its limits, invalid or unreadable is not followed); at most ``limit``
    files. Paths are resolved; the file itself is not included. ``hyperspring scenarios copy``
    uses it; results embed only the files the loader opened (:mod:`hyperspring.result_files`).
    """
    seen: Set[Path] = set()
    todo = [Path(path).resolve()]
    while todo and len(seen) < limit:
        current = todo.pop()
        if current.suffix not in (".yaml", ".yml"):
            continue
        try:
            raw = yaml_limits.load_file(current)
        except (OSError, ValueError):
            continue
        for s in _strings(raw):
            if not s.lower().endswith(_DATA_SUFFIXES) or "\n" in s or "\0" in s:
                continue
            target = (current.parent / s).resolve()
            if not regular_file_problem(target) and target not in seen and target != Path(path).resolve():
                seen.add(target)
                todo.append(target)
    return sorted(seen)


def copy(name: str, dest: PathLike, *, force: bool = False, kind: str = "scenario") -> List[Path]:
    """Copy a shipped scenario or family and every file it refers to into ``dest``.

    The layout below the scenarios folder is kept (``depot`` → ``DEST/depot.yaml`` and
    ``DEST/maps/depot/map.{yaml,pgm}``), so the copy's relative references still hold.
    Returns the written files, the scenario first. Refuses (ValueError) to overwrite a
    file that differs unless ``force``.
    """
    source = resolve(name, kind)
    root = scenarios_root().resolve()
    source = source.resolve()
    if root not in source.parents:
        raise ValueError(f"{name}: not a shipped scenario (a file outside {root})")
    files = [source] + referenced_files(source)
    outside = [f for f in files if root not in f.parents]
    if outside:
        raise ValueError(f"{name}: refers to files outside the shipped folder: {', '.join(map(str, outside))}")
    dest = Path(dest)
    plan = [(f, dest / f.relative_to(root)) for f in files]
    clash = [str(t) for f, t in plan if t.exists() and t.read_bytes() != f.read_bytes()]
    if clash and not force:
        raise ValueError(f"would overwrite {', '.join(clash)} (use --force)")
    for f, t in plan:
        t.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(f, t)
    return [t for _, t in plan]


def format_doc(topic: str = "scenario") -> str:
    """The text of a shipped format document: ``scenario`` (docs/scenarios.md) or ``family`` (docs/evaluation.md)."""
    if topic not in FORMATS:
        raise ValueError(f"format: unknown topic {topic!r} (known: {', '.join(FORMATS)})")
    return (docs_root() / FORMATS[topic]).read_text()


# --------------------------------------------------------------------------- the command
def add_commands(sub: "argparse._SubParsersAction[_Parser]") -> None:
    """Register ``hyperspring scenarios`` on the CLI's sub-parsers."""
    s = sub.add_parser("scenarios", help="list, show or copy the shipped scenarios, families and maps",
                       description="The scenario and family files shipped with the package (every command takes "
                       "one by name, e.g. `hyperspring run doorway`). Without an action: list them. "
                       "`show NAME` prints a file, `copy NAME DIR` copies it and the maps and data it refers to "
                       "into DIR (layout kept), `--format` prints the scenario file format "
                       "(`--format family`: the family format).")
    s.add_argument("action", nargs="?", choices=("list", "show", "copy"), default="list")
    s.add_argument("name", nargs="?", metavar="NAME", help="a shipped name (see the list), e.g. doorway, families/map")
    s.add_argument("dir", nargs="?", metavar="DIR", help="copy: destination folder")
    s.add_argument("--force", action="store_true", help="copy: overwrite differing files")
    s.add_argument("--format", nargs="?", const="scenario", choices=tuple(FORMATS), default=None,
                   help="print the format document (scenario, the default, or family) and exit")
    s.add_argument("--paths", action="store_true", help="list: print each file's installed path too")


def _list(show_paths: bool) -> None:
    entries = shipped()
    width = max(len(e.name) for e in entries)
    for kind, title in (("scenario", "scenarios"), ("family", "scene families (hyperspring evaluate NAME)")):
        print(f"{title}:")
        for e in (e for e in entries if e.kind == kind):
            desc = e.description if len(e.description) <= 90 else e.description[:87] + "..."
            print(f"  {e.name:<{width}}  {desc}" + (f"\n  {'':<{width}}  {e.path}" if show_paths else ""))
    maps = sorted(p.parent.relative_to(scenarios_root()).as_posix()
                  for p in scenarios_root().glob("maps/*/map.yaml"))
    print(f"maps: {', '.join(maps)}")
    print(f"folder: {scenarios_root()}")


def cmd_scenarios(args: argparse.Namespace) -> int:
    """``hyperspring scenarios``: list (default), ``show NAME``, ``copy NAME DIR``, ``--format``."""
    if args.format is not None:
        sys.stdout.write(format_doc(args.format))
        return 0
    if args.action == "list":
        _list(args.paths)
        return 0
    if not args.name:
        raise ValueError(f"scenarios {args.action}: NAME is missing (`hyperspring scenarios` lists the names)")
    if args.action == "show":
        sys.stdout.write(resolve(args.name, "any").read_text())
        return 0
    if not args.dir:
        raise ValueError("scenarios copy: DIR is missing (usage: hyperspring scenarios copy NAME DIR)")
    written = copy(args.name, args.dir, force=args.force, kind="any")
    for f in written:
        print(f)
    print(f"run it with: hyperspring run {written[0]}", file=sys.stderr)
    return 0


COMMANDS: Dict[str, Callable[[argparse.Namespace], int]] = {"scenarios": cmd_scenarios}
