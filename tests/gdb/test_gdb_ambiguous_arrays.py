"""A plain array that fits both layouts says which it assumed; a layout setting decides."""

import pytest

from gdb_harness import assert_prints_expectations, printed, support

EXPECTED = support.expectations("ambiguous_arrays.cpp")
ROW_MAJOR_ELEMENT = "T=(0, 0, 0) R[xyz]=(0°, 0°, 30°) S=(1, 1, 1)"  # Rz(30°), as built


@pytest.fixture(scope="module")
def program():
    return support.build("ambiguous_arrays.cpp")


def test_an_assumed_layout_is_said(gdb, program):
    assert_prints_expectations(gdb, program, EXPECTED)


def test_a_layout_setting_decides_and_nothing_is_assumed(gdb, program):
    shown, errors, lines = printed(gdb, program, ["element"],
                                   prelude=["set matrix arrays row-major"])
    assert shown == [ROW_MAJOR_ELEMENT]
    report = printed(gdb, program, [], prelude=["matrix element"])[2]
    assert any(line.startswith("  assumed:     column-major") for line in report), report
