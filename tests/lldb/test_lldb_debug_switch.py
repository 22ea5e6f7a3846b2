"""`matrix set debug on`: the exception a formatter swallows at LLDB's boundary is shown as
a traceback too; off (the default), only the one-line marker."""

from lldb_harness import NO_TRACEBACK, run, value_line

# a bug planted in the core: every decomposition fails
PLANT_BUG = "script import debugger_common.readout as a; a.decompose_data = lambda *x: 1 / 0"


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
