"""The README's Python snippets run as written (from the repository root)."""
import os
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parent.parent


def test_readme_python_blocks_run(monkeypatch, capsys):
    blocks = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), re.S)
    assert len(blocks) >= 2
    monkeypatch.chdir(ROOT)
    for code in blocks:
        namespace = {}
        exec(compile(code, "README.md", "exec"), namespace)
    out = capsys.readouterr().out
    assert out.splitlines()[0].startswith("True")  # the doorway example is certified collision-free
    assert os.getcwd() == str(ROOT)
