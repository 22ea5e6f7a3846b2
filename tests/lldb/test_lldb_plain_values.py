"""Arrays and structs that are no matrix print exactly as LLDB prints them without the formatters."""

import pytest

import lldb_harness
from lldb_harness import support

COMMANDS = ["frame variable vertices", "frame variable holder", "frame variable lone3 lone16",
            "frame variable -P 1 vertices[0]"]


@pytest.fixture(scope="module")
def program():
    if not support.have("clang++"):
        pytest.skip("clang++ not installed")
    return support.build("lldb_plain_values.cpp", "clang++", ("-g", "-O0"))


def test_non_matrix_values_print_as_without_the_formatters(program):
    loaded = lldb_harness.run(program, COMMANDS)
    bare = lldb_harness.run(program, COMMANDS, load=False)
    loaded.assert_clean()
    for command in COMMANDS:
        assert loaded.output(command) == bare.output(command), command
    assert loaded.output("frame variable holder")[:2] == ["(Holder) holder = {", "  numbers = {"]
