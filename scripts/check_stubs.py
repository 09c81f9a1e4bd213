"""Check that python/hyperspring/_core.pyi matches what pybind11-stubgen
generates from the built module. Run with --write to regenerate it."""
import difflib
import pathlib
import subprocess
import sys
import tempfile

root = pathlib.Path(__file__).resolve().parent.parent
committed = root / "python" / "hyperspring" / "_core.pyi"

with tempfile.TemporaryDirectory() as tmp:
    subprocess.run([sys.executable, "-m", "pybind11_stubgen", "hyperspring._core", "-o", tmp,
                    "--numpy-array-use-type-var"], check=True, capture_output=True)
    generated = (pathlib.Path(tmp) / "hyperspring" / "_core.pyi").read_text()

if "--write" in sys.argv:
    committed.write_text(generated)
    print(f"wrote {committed}")
    sys.exit(0)
current = committed.read_text() if committed.exists() else ""
if current != generated:
    sys.stdout.writelines(difflib.unified_diff(current.splitlines(True), generated.splitlines(True),
                                               "committed _core.pyi", "generated"))
    print("\n_core.pyi is out of date: run .venv/bin/python scripts/check_stubs.py --write", file=sys.stderr)
    sys.exit(1)
print("_core.pyi is in sync")
