"""The typing of the compiled module: array parameters are numpy.typing.ArrayLike,
never Any, both in the committed stub python/hyperspring/_core.pyi and in the signatures the
built module reports (from which scripts/check_stubs.py regenerates the stub), and a type
checker reading the stub accepts array-likes and rejects what is not one."""
import ast
import pathlib
import re
import subprocess
import sys

import pytest

from hyperspring import _core

STUB = pathlib.Path(__file__).resolve().parent.parent / "python" / "hyperspring" / "_core.pyi"

# Parameter names that always take coordinates, poses or vectors: each must be an array-like.
ARRAY_PARAMETERS = {"points", "points_local", "points_world", "pose", "poses", "true_pose", "P", "d",
                    "vertices", "center", "polyline", "angles", "start", "goal", "a", "b", "point",
                    "lower", "upper", "origin", "ranges", "intensities", "waypoints",
                    "rest_lengths_p", "rest_lengths_q"}
# Names that are arrays in some functions only (`theta` is a scalar of a box elsewhere, `obstacles`
# an Obstacles, `path` a file name, `cells` a flag).
ARRAY_PARAMETERS_OF = {("SpringPathOptimizer.optimize", "theta"), ("SpringPathOptimizer.optimize", "obstacles"),
                       ("path_headings", "path"), ("OccupancyGrid.__init__", "cells")}


def _is_any(node: ast.expr) -> bool:
    """True for `typing.Any` or a union with `typing.Any` as a member (`Any | None`)."""
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.BitOr):
        return _is_any(node.left) or _is_any(node.right)
    return ast.unparse(node) in ("typing.Any", "Any")


def _stub_parameters():
    """(qualified function name, parameter name, annotation node) of every annotated parameter."""
    tree = ast.parse(STUB.read_text())

    def walk(body, prefix):
        for node in body:
            if isinstance(node, ast.ClassDef):
                yield from walk(node.body, prefix + node.name + ".")
            elif isinstance(node, ast.FunctionDef):
                a = node.args
                for arg in [*a.posonlyargs, *a.args, *a.kwonlyargs]:
                    if arg.annotation is not None:
                        yield prefix + node.name, arg.arg, arg.annotation

    return list(walk(tree.body, ""))


def test_no_stub_parameter_is_typed_any():
    # Only the enums' comparisons take any object (pybind11's __eq__/__ne__(other)).
    offenders = [f"{fn}({name}: {ast.unparse(ann)})" for fn, name, ann in _stub_parameters()
                 if _is_any(ann) and not (fn.rsplit(".", 1)[-1] in ("__eq__", "__ne__") and name == "other")]
    assert offenders == [], "parameters typed Any in _core.pyi (bindings/common.hpp: use ArrayLike etc.)"


def test_stub_array_parameters_are_array_like():
    params = _stub_parameters()
    checked = [(fn, name, ast.unparse(ann)) for fn, name, ann in params
               if name in ARRAY_PARAMETERS or (fn, name) in ARRAY_PARAMETERS_OF]
    assert {(fn, name) for fn, name, _ in checked} >= ARRAY_PARAMETERS_OF
    assert len(checked) >= 50, "the stub lost its array parameters"
    wrong = [f"{fn}({name}: {text})" for fn, name, text in checked if "numpy.typing.ArrayLike" not in text]
    assert wrong == []
    # Property setters take their value as arg1: the array-valued ones too.
    setters = {fn: ast.unparse(ann) for fn, name, ann in params if name == "arg1"}
    for fn in ("ConvexPolygon.vertices", "Obstacles.points", "OccupancyGrid.cells", "Scene.waypoints",
               "Scene.path_poses", "Workspace.lower", "FaultSpec.offset"):
        assert "numpy.typing.ArrayLike" in setters[fn], fn


def test_stub_shapes_and_callbacks_are_typed():
    text = STUB.read_text()
    assert "circles: collections.abc.Sequence[Circle | numpy.typing.ArrayLike] | None = None" in text
    assert "polygons: collections.abc.Sequence[ConvexPolygon | numpy.typing.ArrayLike] | None = None" in text
    assert "polygon: ConvexPolygon | numpy.typing.ArrayLike" in text
    assert "callback: collections.abc.Callable[[SimulationState], typing.Any] | None = None" in text
    # Array results: float64 arrays.
    assert re.search(r"def arc_length\(.*\) -> typing\.Annotated\[numpy\.typing\.NDArray\[numpy\.float64\]", text)


def _signatures():
    """(qualified name, docstring) of every function, method and property setter of the module."""
    for name, obj in vars(_core).items():
        if isinstance(obj, type):
            if hasattr(obj, "__members__"):
                continue  # pybind11 enums: their machinery takes `object` by design
            for attr, member in vars(obj).items():
                if isinstance(member, property):
                    if member.fset is not None:
                        yield f"{name}.{attr} (setter)", member.fset.__doc__ or ""
                elif callable(member):
                    yield f"{name}.{attr}", getattr(member, "__doc__", None) or ""
        elif callable(obj):
            yield name, obj.__doc__ or ""


def test_built_module_signatures_name_no_untyped_parameter():
    # pybind11 names a py::handle / py::object parameter `object` (the stub's Any).
    untyped = re.compile(r"(\w+): object(?=[,)]| =)")
    sigs = list(_signatures())
    assert len(sigs) > 300
    offenders = [(name, p) for name, doc in sigs for p in untyped.findall(doc) if p != "self"]
    assert offenders == []
    assert "polyline: numpy.typing.ArrayLike" in _core.arc_length.__doc__
    assert "obstacles: numpy.typing.ArrayLike | None = None" in _core.SpringPathOptimizer.optimize.__doc__


def test_type_checker_accepts_array_likes_and_rejects_others(tmp_path):
    pytest.importorskip("mypy", reason="mypy (requirements-dev.txt) is needed to type-check a snippet")
    (tmp_path / "core_stub.pyi").write_text(STUB.read_text())
    (tmp_path / "snippet.py").write_text(
        "import numpy as np\n"
        "import core_stub as c\n"
        "grid = c.OccupancyGrid(np.zeros((3, 4), dtype=np.int8), 0.1, (0.0, 0.0))\n"
        "c.Obstacles(points=[[0.0, 1.0]], circles=[c.Circle((0, 0), 1.0), (1.0, 2.0, 0.5)])\n"
        "reveal_type(c.arc_length([[0.0, 0.0], [1.0, 0.0]]))\n"
        "c.arc_length({'x': 1.0})\n"
        "c.certify_path(poses=[[0, 0, 0]], length=1.0, width=0.5, points=None, circles=[object()])\n")
    run = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "--cache-dir", str(tmp_path / "cache"),
                          "--python-version", "3.11", "snippet.py"],
                         cwd=tmp_path, capture_output=True, text=True, check=False)
    lines = run.stdout.splitlines()
    errors = [line for line in lines if ": error:" in line]
    assert any("snippet.py:5: note: Revealed type is" in line and "numpy.float64" in line for line in lines), run.stdout
    assert [line.split(":")[1] for line in errors] == ["6", "7"], run.stdout
    assert "arc_length" in errors[0] and "dict[str, float]" in errors[0]
    assert '"object"' in errors[1] and "Circle" in errors[1]
