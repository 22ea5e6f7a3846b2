"""`set matrix debug on`: the exception a printer swallows at GDB's boundary is shown as a
traceback on stderr too; off (the default), only the one-line marker."""

from gdb_harness import NO_TRACEBACK, STOP, history, run

# a bug planted in the core: every decomposition fails (and the shortcut for plain matrices)
PLANT_BUG = ("python import debugger_common.readout as a; "
             "a.decompose_data = a._plain_summary = lambda *x: 1 / 0")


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


# a bug planted in the lookup itself: the catalog raises for every name
PLANT_LOOKUP_BUG = "python import debugger_common.catalog as c; c.classify = lambda *x: 1 / 0"


def test_a_lookup_that_fails_leaves_gdb_its_own_output_and_a_trail_under_debug(gdb, matrices):
    quiet_lines, quiet = run(gdb, matrices, STOP + [PLANT_LOOKUP_BUG, "print eigen_world"])
    lines, errors = run(gdb, matrices, STOP + [PLANT_LOOKUP_BUG, "set matrix debug on",
                                               "print eigen_world"])
    assert history(quiet_lines) == history(lines)
    assert history(lines)[1].startswith("{"), history(lines)  # GDB's own struct
    assert "matrix debug" not in quiet and not NO_TRACEBACK.search(quiet)
    assert "matrix debug: Traceback" in errors and "in lookup" in errors, errors
    assert "ZeroDivisionError: division by zero" in errors
    assert not NO_TRACEBACK.search(errors.replace("matrix debug: Traceback", ""))
