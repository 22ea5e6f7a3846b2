"""`matrix set debug on`: the exception a formatter swallows at LLDB's boundary is shown as
a traceback too; off (the default), only the one-line marker."""

from lldb_harness import NO_TRACEBACK, USER_TYPE, run, value_line

# a bug planted in the core: every decomposition fails (and the shortcut for plain matrices)
PLANT_BUG = ("script import debugger_common.readout as a; "
             "a.decompose_data = a._plain_summary = lambda *x: 1 / 0")


def test_debug_shows_what_the_marker_hides(matrices):
    result = run(matrices, [PLANT_BUG, "v world", "matrix show debug", "matrix set debug on",
                            "v -f hex world", "matrix set debug off", "v -f decimal world"])
    for command in ("v world", "v -f hex world", "v -f decimal world"):
        assert value_line(result.first(command)) == "world = <matrix: division by zero>"
    assert result.output("matrix show debug") == ["debug = off"]
    everything = result.stdout + result.stderr
    assert everything.count("matrix debug: Traceback") == 1, everything
    assert "ZeroDivisionError: division by zero" in everything
    assert not NO_TRACEBACK.search(everything.replace("matrix debug: Traceback", ""))


# a bug planted where LLDB asks whether a type is a registered one: it must not vanish
PLANT_RECOGNIZER_BUG = ("script import lldb_formatters.providers as p; "
                        "p.matrix_type_of = lambda *x: 1 / 0")


def test_a_recognizer_that_fails_leaves_a_trail_under_debug(matrices):
    result = run(matrices, ["matrix register " + USER_TYPE, PLANT_RECOGNIZER_BUG,
                            "matrix set debug on", "v user"])
    everything = result.stdout + result.stderr
    assert "matrix debug: Traceback" in everything and "in _family_of" in everything, \
        everything  # the recognizers' shared step
    assert "ZeroDivisionError: division by zero" in everything
    assert not NO_TRACEBACK.search(everything.replace("matrix debug: Traceback", ""))
