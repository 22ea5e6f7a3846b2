"""Optimized-out values, unreadable memory, garbage and NaN: a marker, never a traceback."""

from gdb_harness import NO_TRACEBACK, STOP, history, run, support

INFINITE = dict(support.expectations("bad_input.cpp"))["infinite"]
GARBAGE = "projective: bottom row (1.4791e+11, -1.41406e+21, 3.36477e+30, 2.72477e-37), " \
    "not (0, 0, 0, 1)"


def test_optimized_out(gdb, optimized):
    lines, errors = run(gdb, optimized, STOP + ["print gone", "matrix gone",
                                                "print $matrix_finite(gone)", "info locals"])
    assert history(lines) == {1: "<optimized out>", 2: "0"}
    assert "<matrix: optimized out>" in lines
    assert "gone = <optimized out>" in lines
    assert not NO_TRACEBACK.search(errors)


def test_unreadable_memory(gdb, bad_input):
    lines, errors = run(gdb, bad_input, STOP + [
        "matrix *dangling", "matrix *null_matrix", "matrix *(glm::mat4*)0",
        "print *dangling", "print $matrix_finite(*dangling)", "print dangling", "print 1"])
    assert lines.count("<matrix: cannot read 64 bytes at 0x10>") == 1
    assert lines.count("<matrix: cannot read 64 bytes at 0x0>") == 2
    # print reads the value before any printer runs: GDB's own message, then it carries on
    assert "Cannot access memory at address 0x10" in errors
    assert history(lines) == {1: "0", 2: "(glm::mat4 *) 0x10", 3: "1"}
    assert not NO_TRACEBACK.search(errors)


def test_garbage_and_non_finite(gdb, bad_input):
    lines, errors = run(gdb, bad_input, STOP + ["print garbage.matrix", "print infinite",
                                                "info locals"])
    assert history(lines) == {1: GARBAGE, 2: INFINITE}
    assert "infinite = " + INFINITE in lines
    assert not NO_TRACEBACK.search(errors)
