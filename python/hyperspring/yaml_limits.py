"""Bounded YAML for the Python-side readers (family files, scenarios embedded in results).

PyYAML builds an alias as a shared object, so a 1.8 KB "billion laughs" file loads in
microseconds, but anything that walks the result (a validator, ``repr()`` in an error
message, ``yaml.safe_dump``) visits every expanded node: 9^9 of them. :func:`safe_load`
composes the document, refuses it when it uses more than :data:`MAX_ALIASES` aliases,
expands to more than :data:`MAX_EXPANDED_NODES` nodes or contains itself, and only then
constructs Python objects. The limits are the C++ loader's (src/io/yaml_limits.hpp): only
nodes that aliases add count, so a large document without aliases (a million
waypoints) is not mistaken for a bomb. A key given twice in one mapping is an error
(:class:`DuplicateKeyError`), as in the C++ loader: neither the first nor the last
value silently wins. Line endings may be LF, CRLF or CR alone. :func:`load_file` reads
a file through :func:`hyperspring.safe_io.read_text` (regular files only, size-bounded)
and names it in every error. :func:`short_repr` is ``repr()`` that stops building
after a given length.
"""
from __future__ import annotations

import os
from typing import Any, Dict, Union

import yaml

from .safe_io import read_text

MAX_ALIASES = 10000
MAX_EXPANDED_NODES = 1000000

__all__ = ["MAX_ALIASES", "MAX_EXPANDED_NODES", "YamlLimitError", "DuplicateKeyError", "safe_load", "load_file",
           "short_repr"]


class YamlLimitError(yaml.YAMLError):
    """The document is over the alias or expanded-size limit (a ``yaml.YAMLError``)."""


class DuplicateKeyError(yaml.YAMLError):
    """A mapping gives the same key twice (a ``yaml.YAMLError``)."""


def _refuse(node, what: str) -> YamlLimitError:
    line = node.start_mark.line + 1 if node is not None and node.start_mark else "?"
    return YamlLimitError(f"YAML document refused at line {line}: {what} (limits: {MAX_ALIASES} aliases, "
                          f"{MAX_EXPANDED_NODES} nodes added by aliases)")


class _BoundedLoader(yaml.SafeLoader):
    def __init__(self, stream):
        super().__init__(stream)
        self._aliases = 0

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            self._aliases += 1
            if self._aliases > MAX_ALIASES:
                raise _refuse(None, f"more than {MAX_ALIASES} aliases (*name) in one file")
        return super().compose_node(parent, index)


def _children(node):
    if isinstance(node, yaml.SequenceNode):
        return node.value
    if isinstance(node, yaml.MappingNode):
        return [x for kv in node.value for x in kv]
    return []


def _check_keys(node) -> None:
    """Raises DuplicateKeyError for a mapping node whose own keys (merge keys aside) repeat."""
    seen: Dict[Any, int] = {}
    for key, _ in node.value:
        if not isinstance(key, yaml.ScalarNode) or key.tag == "tag:yaml.org,2002:merge":
            continue
        ident = (key.tag, key.value)
        line = key.start_mark.line + 1 if key.start_mark else 0
        if ident in seen:
            raise DuplicateKeyError(f"duplicate key {key.value!r} at line {line} (first given at line "
                                    f"{seen[ident]}); give each key once")
        seen[ident] = line


def _expanded_size(root) -> int:
    """Nodes of the tree with aliases expanded (memoised per node; a cycle is refused).

    The limit applies to the nodes aliases add: the expanded size minus the distinct nodes.
    Duplicate keys are checked on the way (each distinct mapping once).
    """
    size: Dict[int, int] = {}
    on_path = set()
    stack = [(root, False)]
    while stack:
        node, done = stack.pop()
        key = id(node)
        if done:
            on_path.discard(key)
            size[key] = 1 + sum(size[id(c)] for c in _children(node))
            if size[key] - len(size) > MAX_EXPANDED_NODES:
                raise _refuse(root, f"the document expands to more than {MAX_EXPANDED_NODES} nodes beyond its "
                                    "own (aliases of aliases, a \"billion laughs\")")
            continue
        if key in size:
            continue
        if key in on_path:
            raise _refuse(node, "an alias refers to a node that contains it (recursive document)")
        on_path.add(key)
        if isinstance(node, yaml.MappingNode):
            _check_keys(node)
        stack.append((node, True))
        for c in _children(node):
            if id(c) in on_path:
                raise _refuse(c, "an alias refers to a node that contains it (recursive document)")
            if id(c) not in size:
                stack.append((c, False))
    return size.get(id(root), 0)


def safe_load(text: str) -> Any:
    """``yaml.safe_load`` with the limits above (raises :class:`YamlLimitError`, a ``yaml.YAMLError``).

    Very deep nesting, which PyYAML's recursive composer cannot handle, is a ``yaml.YAMLError`` too.
    """
    loader = _BoundedLoader(text.replace("\r\n", "\n").replace("\r", "\n"))
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        _expanded_size(node)
        return loader.construct_document(node)
    except RecursionError:
        raise YamlLimitError("YAML document refused: nested too deeply") from None
    finally:
        loader.dispose()


def load_file(path: Union[str, "os.PathLike[str]"], what: str = "YAML file") -> Any:
    """A YAML file through :func:`safe_load`; ``ValueError`` naming the file for any problem (a YAMLError too)."""
    text = read_text(path, what)
    try:
        return safe_load(text)
    except yaml.YAMLError as e:
        raise ValueError(f"{os.fspath(path)}: not valid YAML: {e}") from None


def short_repr(value: Any, limit: int = 80) -> str:
    """``repr(value)``, cut to ``limit`` characters with ``...``, without building more than that."""
    parts: list = []
    used = [0]

    def emit(s: str) -> bool:
        parts.append(s)
        used[0] += len(s)
        return used[0] <= limit

    def walk(v, depth: int) -> bool:
        if depth > 50:
            return emit("...")
        if isinstance(v, (list, tuple)) and type(v) in (list, tuple):
            open_, close = ("[", "]") if isinstance(v, list) else ("(", ")")
            if not emit(open_):
                return False
            for i, x in enumerate(v):
                if (i and not emit(", ")) or not walk(x, depth + 1):
                    return False
            if isinstance(v, tuple) and len(v) == 1 and not emit(","):
                return False
            return emit(close)
        if type(v) is dict:
            if not emit("{"):
                return False
            for i, (k, x) in enumerate(v.items()):
                if (i and not emit(", ")) or not walk(k, depth + 1) or not emit(": ") or not walk(x, depth + 1):
                    return False
            return emit("}")
        if isinstance(v, str) and len(v) > limit:
            v = v[: limit + 1]
        return emit(repr(v))

    walk(value, 0)
    text = "".join(parts)
    return text if len(text) <= limit else text[: limit - 3] + "..."
