"""File handling every command shares: atomic writes, bounded reads, names safe as paths.

* :func:`atomic_path` / :func:`atomic_write_text` / :func:`atomic_write_bytes`: a file is
  written beside its final name as a hidden temporary file and renamed over it only once
  complete, so a full disk, a crash or Ctrl-C leaves either the old file or the new one,
  never a truncated one. A failure removes the temporary file and raises ``OSError``
  naming the destination.
* :func:`read_text`: a regular file's text, at most :data:`MAX_TEXT_BYTES` bytes; a FIFO,
  a device (``/dev/zero``), a folder or a file over the limit is refused with a message
  naming it.
* :func:`safe_name`: a scenario's ``name`` made safe as one path component (no ``/``, no
  ``..``, no NUL or other control characters), for default output folders.
"""
from __future__ import annotations

import contextlib
import json
import os
import re
import stat
import tempfile
from pathlib import Path
from typing import Any, Iterator, Union

PathLike = Union[str, "os.PathLike[str]"]
#: the largest text file (scenario, family, profile, map YAML, run.json) read [bytes]
MAX_TEXT_BYTES = 256 * 1024 * 1024

__all__ = ["MAX_TEXT_BYTES", "atomic_path", "atomic_write_text", "atomic_write_bytes", "regular_file_problem",
           "read_text", "read_json", "safe_name", "save_figure"]


@contextlib.contextmanager
def atomic_path(path: PathLike) -> Iterator[Path]:
    """Yields a temporary path beside ``path``; renamed to ``path`` when the block ends without an error.

    The temporary name ends in ``path``'s suffix (``np.savez`` and other writers keep it).
    """
    final = Path(path)
    final.parent.mkdir(parents=True, exist_ok=True)
    fd, name = tempfile.mkstemp(prefix=f".{final.name}.", suffix=f".tmp{final.suffix}", dir=final.parent)
    os.close(fd)
    tmp = Path(name)
    try:
        yield tmp
        with open(tmp, "rb+") as f:
            os.fsync(f.fileno())
        os.replace(tmp, final)
    except OSError as e:
        tmp.unlink(missing_ok=True)
        raise OSError(e.errno, f"{final}: cannot be written ({e.strerror or e})") from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def atomic_write_bytes(path: PathLike, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (temporary file + rename); returns the path."""
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)
    return Path(path)


def atomic_write_text(path: PathLike, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically (temporary file + rename); returns the path."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def save_figure(fig: Any, path: PathLike, **savefig: Any) -> Path:
    """``fig.savefig`` to ``path`` atomically (the format from ``path``'s suffix, which the temporary name keeps)."""
    with atomic_path(path) as tmp:
        fig.savefig(tmp, **savefig)
    return Path(path)


def regular_file_problem(path: PathLike) -> str:
    """Why ``path`` is not a readable regular file ("" when it is one)."""
    try:
        st = os.stat(path)
    except FileNotFoundError:
        return "does not exist"
    except (OSError, ValueError) as e:  # ValueError: an embedded NUL byte
        return f"cannot be read ({getattr(e, 'strerror', None) or e})"
    if stat.S_ISDIR(st.st_mode):
        return "is a folder, not a file"
    if not stat.S_ISREG(st.st_mode):
        kind = "a FIFO" if stat.S_ISFIFO(st.st_mode) else "a device" if stat.S_ISCHR(st.st_mode) or \
            stat.S_ISBLK(st.st_mode) else "a socket" if stat.S_ISSOCK(st.st_mode) else "a special file"
        return f"is not a regular file ({kind})"
    return ""


def read_text(path: PathLike, what: str = "file", max_bytes: int = MAX_TEXT_BYTES) -> str:
    """The UTF-8 text of a regular file of at most ``max_bytes``; ``ValueError`` naming the file otherwise."""
    problem = regular_file_problem(path)
    if problem:
        raise ValueError(f"{os.fspath(path)!r}: {what} {problem}")
    size = os.stat(path).st_size
    if size > max_bytes:
        raise ValueError(f"{os.fspath(path)}: {what} of {size} bytes is over the limit of {max_bytes} bytes")
    with open(path, "rb") as f:
        data = f.read(max_bytes + 1)
    if len(data) > max_bytes:
        raise ValueError(f"{os.fspath(path)}: {what} grew over the limit of {max_bytes} bytes while read")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise ValueError(f"{os.fspath(path)}: {what} is not UTF-8 text (byte {e.start})") from None


def read_json(path: PathLike, what: str = "JSON file") -> Any:
    """A JSON file through :func:`read_text`; ``ValueError`` naming the file when it is truncated or not JSON."""
    text = read_text(path, what)
    try:
        return json.loads(text)
    except ValueError as e:
        raise ValueError(f"{os.fspath(path)}: {what} is truncated or not JSON ({e})") from None


_UNSAFE = re.compile(r"[^A-Za-z0-9._+-]+")


def safe_name(name: str, fallback: str = "scenario") -> str:
    """``name`` as one safe path component: runs of other characters become ``_``; never ``.``/``..``/empty."""
    text = _UNSAFE.sub("_", str(name)).strip("._")[:100]
    return text or fallback
