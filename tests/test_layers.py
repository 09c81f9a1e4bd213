"""scripts/check_layers.py: the real tree passes; a tiny tree with an upward include, an include
cycle, a Python import cycle hidden in a function, a private cross-package import and an
unclaimed file fails, naming each."""
from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "scripts" / "check_layers.py"
spec = importlib.util.spec_from_file_location("check_layers", SCRIPT)
assert spec is not None and spec.loader is not None
check_layers = importlib.util.module_from_spec(spec)
spec.loader.exec_module(check_layers)

DOC = """# Architecture

```layers
low       src/low
high      src/high include/hyperspring
bindings  bindings
python    python/hyperspring
```
"""


def write(root: Path, rel: str, text: str) -> None:
    p = root / rel
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(text)


def clean_tree(root: Path) -> None:
    write(root, "docs/architecture.md", DOC)
    write(root, "src/low/a.hpp", "#pragma once\n#include <vector>\n")
    write(root, "src/high/b.cpp", '#include "low/a.hpp"\n#include "hyperspring/api.hpp"\n')
    write(root, "include/hyperspring/api.hpp", "#pragma once\n")
    write(root, "bindings/bind.cpp", '#include "hyperspring/api.hpp"\n#include "low/a.hpp"\n')
    write(root, "python/hyperspring/__init__.py", "from . import one\n")
    write(root, "python/hyperspring/one.py", "import json\n")
    write(root, "python/hyperspring/sub/__init__.py", "")
    write(root, "python/hyperspring/sub/two.py", "from ..one import json\n")


def test_the_tree_keeps_its_layers():
    proc = subprocess.run([sys.executable, str(SCRIPT)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "no upward edge, no cycle" in proc.stdout


def test_the_order_is_read_from_the_architecture_page():
    names = [name for name, _ in check_layers.read_layers(ROOT)]
    assert names == ["common", "geometry", "method", "planning", "sim", "io", "bindings", "python"]


def test_a_clean_tree_passes(tmp_path):
    clean_tree(tmp_path)
    assert check_layers.check(tmp_path) == []


def test_an_upward_include_fails(tmp_path):
    clean_tree(tmp_path)
    write(tmp_path, "src/low/c.cpp", '#include "high/b.cpp"\n')
    assert check_layers.check(tmp_path) == ["upward edge: src/low/c.cpp (low) -> src/high/b.cpp (high)"]


def test_an_include_cycle_fails(tmp_path):
    clean_tree(tmp_path)
    write(tmp_path, "src/low/x.hpp", '#pragma once\n#include "y.hpp"\n')
    write(tmp_path, "src/low/y.hpp", '#pragma once\n#include "low/x.hpp"\n')
    assert check_layers.check(tmp_path) == ["include cycle: src/low/x.hpp <-> src/low/y.hpp"]


def test_an_import_cycle_hidden_in_a_function_fails(tmp_path):
    clean_tree(tmp_path)
    write(tmp_path, "python/hyperspring/sub/three.py", "from .four import f\n")
    write(tmp_path, "python/hyperspring/sub/four.py", "def f():\n    from .three import g\n    return g\n")
    assert check_layers.check(tmp_path) == [
        "import cycle: hyperspring.sub.four <-> hyperspring.sub.three"]


def test_imports_for_type_checking_only_are_not_edges(tmp_path):
    clean_tree(tmp_path)
    write(tmp_path, "python/hyperspring/sub/three.py", "from .four import f\n")
    write(tmp_path, "python/hyperspring/sub/four.py",
          "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from .three import f as g\ndef f():\n    return 1\n")
    assert check_layers.check(tmp_path) == []


def test_subpackages_importing_each_other_and_private_names_fail(tmp_path):
    clean_tree(tmp_path)
    write(tmp_path, "python/hyperspring/other/__init__.py", "")
    write(tmp_path, "python/hyperspring/other/five.py", "from ..sub.two import _hidden\n")
    write(tmp_path, "python/hyperspring/sub/six.py", "from ..other import five\n")
    problems = check_layers.check(tmp_path)
    assert "subpackage cycle: hyperspring.other <-> hyperspring.sub" in problems
    assert ("python/hyperspring/other/five.py: imports the private name _hidden from hyperspring.sub.two"
            in problems)


def test_a_file_no_layer_claims_fails(tmp_path):
    clean_tree(tmp_path)
    write(tmp_path, "src/elsewhere/z.cpp", "int z;\n")
    assert check_layers.check(tmp_path) == [
        "no layer claims src/elsewhere/z.cpp (docs/architecture.md, ```layers)"]


def test_the_script_exits_1_on_a_problem(tmp_path):
    clean_tree(tmp_path)
    write(tmp_path, "src/low/c.cpp", '#include "high/b.cpp"\n')
    proc = subprocess.run([sys.executable, str(SCRIPT), "--root", str(tmp_path)], capture_output=True, text=True)
    assert proc.returncode == 1 and "upward edge: src/low/c.cpp" in proc.stdout
