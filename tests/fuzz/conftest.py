"""The fuzz suite: random inputs from fixed seeds, so a run is repeatable and CI deterministic.

The seed and case counts are fuzzing.py's.

$MATRIX_FUZZ_SEED picks another seed (a failing case names the seed it came from);
$MATRIX_FUZZ_SCALE multiplies the number of cases (default 1: about a minute in all).
"""

import os
import sys


TESTS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
for directory in (TESTS, os.path.join(TESTS, "gdb"), os.path.join(TESTS, "lldb")):
    if directory not in sys.path:
        sys.path.insert(0, directory)


def _gdb_fixtures():
    """tests/gdb's ``gdb`` (each GDB) and ``gdb18`` fixtures, shared rather than copied."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("gdb_conftest",
                                                  os.path.join(TESTS, "gdb", "conftest.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.gdb, module.gdb18


gdb, gdb18 = _gdb_fixtures()
