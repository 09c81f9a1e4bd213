"""Checks the size rules of docs/architecture.md: no file under src/, bindings/ or
python/hyperspring/ (the generated _core.pyi aside) longer than MAX_FILE lines, and
no function longer than MAX_FUNCTION lines. Python functions are measured with
the ast module; C++ function bodies by brace matching from a line that opens a
function (a parenthesised signature followed by `{`), lambdas and class bodies
counted as part of their enclosing function. Prints every offender; exits 1 if any.

Usage: python scripts/check_sizes.py [--max-file N] [--max-function N]
"""
import argparse
import ast
import pathlib
import re
import sys

root = pathlib.Path(__file__).resolve().parent.parent
FOLDERS = ("src", "bindings", "python/hyperspring")
SKIP = {"python/hyperspring/_core.pyi"}

# A line that starts a C++ function definition: something(...) [const|noexcept|override|-> T] {
CPP_FUNC = re.compile(r"^[A-Za-z_~][\w:<>,\s\*&~\[\]]*\([^;{}]*\)\s*(const|noexcept|override|final|\s|->\s*[\w:<>]+)*\{\s*(//.*)?$")
CPP_NOT = re.compile(r"^\s*(if|for|while|switch|catch|return|else|do)\b")


def cpp_functions(lines):
    """(name line, length) of each function whose body starts at column 0 or 2 (namespaces)."""
    out, i = [], 0
    while i < len(lines):
        line = lines[i]
        indent = len(line) - len(line.lstrip())
        start = i
        # signatures may span lines: join up to 6 lines until one ends with '{'
        sig = line.strip()
        j = i
        while not sig.endswith("{") and j - i < 6 and j + 1 < len(lines) and not sig.endswith(";") and sig:
            j += 1
            sig += " " + lines[j].strip()
        if indent <= 2 and sig and CPP_FUNC.match(sig) and not CPP_NOT.match(sig) and "(" in sig:
            depth, k = 0, i
            while k < len(lines):
                depth += lines[k].count("{") - lines[k].count("}")
                if depth <= 0 and k >= j:
                    break
                k += 1
            out.append((start + 1, k - start + 1, sig[:70]))
            i = k + 1
            continue
        i += 1
    return out


def python_functions(text):
    out = []
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            out.append((node.lineno, node.end_lineno - node.lineno + 1, node.name))
    return out


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--max-file", type=int, default=500)
    ap.add_argument("--max-function", type=int, default=80)
    a = ap.parse_args()
    bad = []
    for folder in FOLDERS:
        for p in sorted((root / folder).rglob("*")):
            rel = p.relative_to(root).as_posix()
            if not p.is_file() or rel in SKIP or p.suffix not in (".cpp", ".hpp", ".py"):
                continue
            text = p.read_text()
            lines = text.splitlines()
            if len(lines) > a.max_file:
                bad.append(f"{rel}: {len(lines)} lines (> {a.max_file})")
            funcs = python_functions(text) if p.suffix == ".py" else cpp_functions(lines)
            for line, length, name in funcs:
                if length > a.max_function:
                    bad.append(f"{rel}:{line}: function {name!r} is {length} lines (> {a.max_function})")
    for b in bad:
        print(b)
    print(f"size check: {len(bad)} offender(s)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
