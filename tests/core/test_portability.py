"""The core runs under the debuggers' Python: /usr/bin/python3 (Debian 3.11, no numpy), and
every module is valid Python 3.8 (issue 2: "stays valid Python 3.8+")."""

import ast
import glob
import os
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
# everything the debuggers' embedded Pythons run, or the installer runs under any python3
CORE_FILES = sorted(path for package in ("matrix_decompose", "debugger_common", "matrix_install")
                    for path in glob.glob(os.path.join(ROOT, package, "*.py")))
DEBUGGER_PYTHON = "/usr/bin/python3"

# standard-library names newer than 3.8 that ast's feature_version cannot see
NEWER_THAN_38 = {"removeprefix", "removesuffix", "bit_count", "lcm", "nextafter", "ulp",
                 "cache", "pairwise", "zoneinfo", "graphlib", "tomllib"}


def test_core_files_exist():
    names = {os.path.basename(path) for path in CORE_FILES}
    assert {"layout.py", "euler.py", "decomposition.py", "projection.py", "formatting.py",
            "cli.py"} <= names


@pytest.mark.parametrize("path", CORE_FILES, ids=lambda path: os.path.relpath(path, ROOT))
def test_parses_as_python_38(path):
    with open(path, encoding="utf-8") as handle:
        tree = ast.parse(handle.read(), filename=path, feature_version=(3, 8))
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute):
            assert node.attr not in NEWER_THAN_38, (path, node.lineno, node.attr)
        elif isinstance(node, ast.alias):
            assert node.name.split(".")[0] not in NEWER_THAN_38, (path, node.lineno, node.name)
        elif isinstance(node, ast.Call) and getattr(node.func, "id", None) == "zip":
            assert all(k.arg != "strict" for k in node.keywords), (path, node.lineno)


def test_feature_version_check_rejects_newer_syntax():
    # the check above is only worth something if ast really refuses 3.9+ syntax here
    with pytest.raises(SyntaxError):
        ast.parse("match x:\n    case 1:\n        pass\n", feature_version=(3, 8))


# matrix scan's fast path: numpy imported there only, inside a try
BULK_PATH = os.path.join("matrix_decompose", "batch.py")


def test_core_never_imports_numpy():
    for path in CORE_FILES:
        with open(path, encoding="utf-8") as handle:
            tree = ast.parse(handle.read())
        if path.endswith(os.sep + BULK_PATH):
            guarded = [node for node in ast.walk(tree) if isinstance(node, ast.Try)
                       for inner in node.body if isinstance(inner, ast.Import)
                       and inner.names[0].name == "numpy"]
            top_level = [node for node in tree.body
                         if isinstance(node, (ast.Import, ast.ImportFrom))
                         and "numpy" in ast.dump(node)]
            assert guarded and not top_level, path
            continue
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                assert all(a.name.split(".")[0] != "numpy" for a in node.names), path
            elif isinstance(node, ast.ImportFrom):
                assert (node.module or "").split(".")[0] != "numpy", path


@pytest.mark.skipif(not os.path.exists(DEBUGGER_PYTHON), reason="no /usr/bin/python3")
def test_smoke_under_the_debuggers_python_without_site_packages():
    # -I: no PYTHONPATH, user site or script directory; -S: no site-packages at all
    completed = subprocess.run([DEBUGGER_PYTHON, "-I", "-S",
                                os.path.join(HERE, "smoke_no_numpy.py")],
                               capture_output=True, text=True, encoding="utf-8", cwd="/")
    assert completed.returncode == 0, completed.stderr
    assert completed.stdout.startswith("ok ")


@pytest.mark.skipif(not os.path.exists(DEBUGGER_PYTHON), reason="no /usr/bin/python3")
def test_cli_under_the_debuggers_python():
    completed = subprocess.run([DEBUGGER_PYTHON, "-I", "-S", "-c",
                                "import sys; sys.path.insert(0, %r); "
                                "from matrix_decompose.cli import main; sys.exit(main())" % ROOT,
                                "2", "0", "0", "0", "0", "3", "0", "0", "0", "0", "4", "0",
                                "1", "2", "3", "1"],
                               capture_output=True, text=True, encoding="utf-8", cwd="/")
    assert (completed.returncode, completed.stdout) == \
        (0, "T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(2, 3, 4)\n")


# Python 3.8 (the oldest the core promises) and 3.12 (CodeLLDB's), where installed
OTHER_PYTHONS = [path for path in ("/root/.pyenv/versions/3.8.18/bin/python",
                                   "/root/.pyenv/versions/3.12.1/bin/python")
                 if os.path.exists(path)]


@pytest.mark.skipif(not OTHER_PYTHONS, reason="no Python 3.8 or 3.12 installed here")
@pytest.mark.parametrize("python", OTHER_PYTHONS)
def test_smoke_under_other_supported_pythons(python):
    completed = subprocess.run([python, "-I", "-S", os.path.join(HERE, "smoke_no_numpy.py")],
                               capture_output=True, text=True, encoding="utf-8", cwd="/")
    assert completed.returncode == 0, completed.stderr
    assert completed.stdout.startswith("ok ")
