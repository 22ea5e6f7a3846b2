"""Quaternions and 2D transforms meet bad input as matrices do in LLDB: a marker line."""

import pytest

import lldb_harness
from lldb_harness import support

REGISTER = "matrix register ^Affine2$ --kind 2d --scalar double"


def _build(flags):
    if not support.have("clang++"):
        pytest.skip("clang++ not installed")
    return support.build("kinds_bad_input.cpp", "clang++", flags)


def test_unreadable_and_garbage():
    variables = "frame variable dangling_quat dangling_affine garbage_quat garbage_affine"
    run = lldb_harness.run(_build(("-g", "-O0")), [variables, "matrix *dangling_quat"],
                           before=[REGISTER])
    run.assert_clean()
    assert run.output(variables) == [
        "(glm::quat *) dangling_quat = 0x0000000000000010 <matrix: cannot read 16 bytes at 0x10>",
        "(Affine2 *) dangling_affine = 0x0000000000000020 <matrix: cannot read 48 bytes at 0x20>",
        "(glm::quat) garbage_quat = non-finite: nan in w",
        "(Affine2) garbage_affine = non-finite: nan at row 0, column 0"]
    assert run.output("matrix *dangling_quat") == ["<matrix: cannot read 16 bytes at 0x10>"]


def test_optimized_out_quaternion():
    run = lldb_harness.run(_build(("-g", "-O2")), ["continue", "up", "matrix gone"], up=False)
    assert run.output("matrix gone") == ["<matrix: no location, value may have been optimized out>"]


def test_values_near_the_new_patterns_keep_lldbs_output():
    program = _build(("-g", "-O0"))
    command = "frame variable names triple counting"
    loaded, bare = lldb_harness.run(program, [command]), lldb_harness.run(program, [command],
                                                                          load=False)
    loaded.assert_clean()
    assert loaded.output(command) == bare.output(command)
    assert loaded.output(command)[0] == '(char[4][4]) names = ([0] = "ab", [1] = "cd", ' \
        '[2] = "ef", [3] = "gh")'
