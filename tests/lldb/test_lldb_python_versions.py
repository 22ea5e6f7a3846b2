"""The formatters run in every Python an LLDB embeds: 3.8 (the oldest LLDB supports) to 3.12+.

Debian's LLDB 16 embeds 3.11; CodeLLDB bundles 3.12.  The grammar check
runs everywhere; the import-and-format check runs in each other interpreter
found here (pyenv's), with a stand-in ``lldb`` module since only the
debugger's own Python has the real one.
"""

import ast
import glob
import os
import subprocess
import sys

import pytest

import lldb_harness

ROOT = lldb_harness.ROOT
PACKAGES = ("lldb_formatters", "matrix_decompose", "debugger_common")
SOURCES = sorted(path for package in PACKAGES
                 for path in glob.glob(os.path.join(ROOT, package, "*.py")))
OTHER_PYTHONS = sorted(set(glob.glob(os.path.expanduser("~/.pyenv/versions/3.8*/bin/python3")) +
                           glob.glob(os.path.expanduser("~/.pyenv/versions/3.1[2-9]*/bin/python3")) +
                           glob.glob("/usr/bin/python3.1[2-9]")))

_IMPORT_CHECK = r"""
import struct, sys, types
sys.path.insert(0, sys.argv[1])
class _Constants(types.ModuleType):
    def __getattr__(self, name):
        return 0
sys.modules["lldb"] = _Constants("lldb")
import lldb_formatters
from lldb_formatters import commands, providers, registration
from debugger_common import catalog, readout
matrix_type = catalog.classify("glm::mat<4, 4, float, glm::packed_highp>", 64)
data = struct.pack("=16f", 2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1)
print(readout.summary_or_marker(matrix_type, data))
"""


@pytest.mark.parametrize("path", SOURCES, ids=[os.path.relpath(p, ROOT) for p in SOURCES])
def test_the_source_is_python_3_8(path):
    with open(path, encoding="utf-8") as handle:
        ast.parse(handle.read(), filename=path, feature_version=(3, 8))


@pytest.mark.parametrize("python", OTHER_PYTHONS or [None])
def test_the_formatters_import_and_format_in_other_pythons(python):
    if python is None:
        pytest.skip("no Python 3.8 or 3.12+ interpreter here besides %s" % sys.version.split()[0])
    completed = subprocess.run([python, "-X", "dev", "-W", "error", "-c", _IMPORT_CHECK, ROOT],
                               capture_output=True, text=True, timeout=60)
    assert completed.returncode == 0, completed.stderr
    assert completed.stdout.strip() == "T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(2, 3, 4)"
    assert completed.stderr == ""
