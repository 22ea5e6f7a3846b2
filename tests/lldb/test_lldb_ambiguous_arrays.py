"""A plain array that fits both layouts says which it assumed; a layout setting decides."""

import pytest

import lldb_harness
from lldb_harness import support, value_line

EXPECTED = support.expectations("ambiguous_arrays.cpp")
ROW_MAJOR_ELEMENT = "T=(0, 0, 0) R[xyz]=(0°, 0°, 30°) S=(1, 1, 1)"  # Rz(30°), as built


@pytest.fixture(scope="module")
def program():
    if not support.have("clang++"):
        pytest.skip("clang++ not installed")
    return support.build("ambiguous_arrays.cpp", "clang++")


def _summary(result, name):
    """The summary of plain array ``name`` (LLDB lists its elements after it: " {")."""
    text = value_line(result.first("frame variable %s" % name)).split(" = ", 1)[1]
    return text[:-2] if text.endswith(" {") else text


def test_an_assumed_layout_is_said(program):
    result = lldb_harness.run(program, ["frame variable %s" % name for name, _ in EXPECTED] +
                              ["matrix element"])
    result.assert_clean()
    for name, expected in EXPECTED:
        assert _summary(result, name) == expected, name
    assert any(line.startswith("  assumed:     column-major")
               for line in result.output("matrix element")), result.output("matrix element")


def test_a_layout_setting_decides_and_nothing_is_assumed(program):
    result = lldb_harness.run(program, ["matrix set arrays row-major", "frame variable element"])
    result.assert_clean()
    assert _summary(result, "element") == ROW_MAJOR_ELEMENT
