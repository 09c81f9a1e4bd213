"""The README: its Python snippets run as written (from the repository root), it opens with the
two developer commands, stays short, and speaks only of what is (no issue numbers, session words
or commit ids). scripts/check_wheel.sh runs its quick start from a folder outside the checkout."""
import os
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parent.parent
TEXT = (ROOT / "README.md").read_text()


def test_readme_python_blocks_run(monkeypatch, capsys):
    blocks = re.findall(r"```python\n(.*?)```", TEXT, re.S)
    assert len(blocks) >= 2
    monkeypatch.chdir(ROOT)
    for code in blocks:
        namespace = {}
        exec(compile(code, "README.md", "exec"), namespace)
    out = capsys.readouterr().out
    assert out.splitlines()[0].startswith("True")  # the doorway example is certified collision-free
    assert os.getcwd() == str(ROOT)


def test_readme_opens_with_the_developer_commands():
    first = re.search(r"```bash\n(.*?)```", TEXT, re.S)
    assert first is not None and first.start() < 300, "the first code block must come first on the page"
    commands = [line.split("#")[0].strip() for line in first.group(1).splitlines()]
    assert commands == ["bash scripts/demo.sh", "bash scripts/test.sh"]
    assert "for developers" in TEXT[:first.start()].lower()
    assert (ROOT / ".ci" / "run").read_text().count("scripts/test.sh") == 1  # CI runs the second one


def test_readme_is_short_and_speaks_of_what_is():
    assert len(TEXT.splitlines()) <= 150
    assert not re.search(r"\bissues?\s*#?\d+", TEXT, re.I), "an issue number"
    assert not re.search(r"\bsessions?\b", TEXT, re.I), "a session word"
    assert not re.search(r"\b[0-9a-f]{7,40}\b", TEXT), "a commit id"


def test_quick_start_is_three_commands_that_need_no_checkout():
    section = TEXT.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    block = re.search(r"```bash\n(.*?)```", section, re.S)
    assert block is not None
    commands = [line.split("  #")[0].strip() for line in block.group(1).splitlines() if line.strip()]
    assert len(commands) == 3
    for c in commands:
        assert c.startswith("hyperspring ") and "scripts/" not in c and ".venv" not in c, c


def test_readme_links_resolve():
    for target in re.findall(r"\]\(([^)#:]+)\)", TEXT):
        assert (ROOT / target).exists(), target
