"""Which tests are slow: `python3 -m pytest -m "not slow"` keeps the core and one debugger of
each kind on the command line (GDB 13's print tests, LLDB 16's summaries) -- the quick run
for contributors; `scripts/test.sh` runs everything."""

import os

import pytest

_TESTS = os.path.dirname(os.path.abspath(__file__))
_QUICK_FILES = {os.path.join("gdb", "test_gdb_print.py"),
                os.path.join("lldb", "test_lldb_summaries.py")}
_OTHER_DEBUGGERS = ("gdb18",)  # parametrisations beyond the first of each kind


def pytest_collection_modifyitems(config, items):
    for item in items:
        path = os.path.relpath(str(item.fspath), _TESTS)
        if path.startswith("core" + os.sep):
            continue
        if path in _QUICK_FILES and not any(name in item.nodeid for name in _OTHER_DEBUGGERS):
            continue
        item.add_marker(pytest.mark.slow)
