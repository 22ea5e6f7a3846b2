"""`set matrix debug on`: the exception a printer swallows at GDB's boundary is shown as a
traceback on stderr too; off (the default), only the one-line marker."""

from gdb_harness import NO_TRACEBACK, STOP, history, run

# a bug planted in the core: every decomposition fails
PLANT_BUG = "python import debugger_common.readout as a; a.decompose_data = lambda *x: 1 / 0"


def test_debug_shows_what_the_marker_hides(gdb, matrices):
    lines, errors = run(gdb, matrices, STOP + [
        PLANT_BUG, "print world", "show matrix debug", "set matrix debug on", "print world",
        "set matrix debug off", "print world"])
    values = history(lines)
    assert values == {1: "<matrix: division by zero>", 2: "<matrix: division by zero>",
                      3: "<matrix: division by zero>"}
    assert "matrix debug is off." in lines
    assert errors.count("matrix debug: Traceback") == 1
    assert "ZeroDivisionError: division by zero" in errors
    assert not NO_TRACEBACK.search(errors.replace("matrix debug: Traceback", ""))
