"""Quaternions and 2D transforms meet bad input as matrices do: unreadable memory, NaN
garbage, optimized out -- a marker, never a traceback."""

import pytest

from gdb_harness import NO_TRACEBACK, STOP, history, run, support

REGISTER = "matrix register ^Affine2$ --kind 2d --scalar double"


@pytest.fixture(scope="module")
def programs():
    return (support.build("kinds_bad_input.cpp"),
            support.build("kinds_bad_input.cpp", flags=("-g", "-O2")))


def test_unreadable_and_garbage(gdb, programs):
    lines, errors = run(gdb, programs[0], STOP + [
        "matrix *dangling_quat", "matrix *dangling_affine", "print garbage_quat",
        "print garbage_affine", "print $matrix_finite(*dangling_quat)"], before=[REGISTER])
    assert "<matrix: cannot read 16 bytes at 0x10>" in lines
    assert "<matrix: cannot read 48 bytes at 0x20>" in lines
    assert history(lines) == {1: "non-finite: nan in w", 2: "non-finite: nan at row 0, column 0",
                              3: "0"}
    assert not NO_TRACEBACK.search(errors)


def test_optimized_out_quaternion(gdb, programs):
    lines, errors = run(gdb, programs[1], ["break stop_here", "run", "continue", "up",
                                           "print gone", "matrix gone"])
    assert history(lines) == {1: "<optimized out>"}
    assert "<matrix: optimized out>" in lines
    assert not NO_TRACEBACK.search(errors)
