"""Types no catalog entry names read by their structure (tests/fixtures/structures.cpp)."""

import pytest

from gdb_harness import assert_prints_expectations, printed, support

EXPECTED = support.expectations("structures.cpp")
LOOK_ALIKES = ["plain_ints", "plain_numbers", "plain_axis_angle", "plain_parameters"]


@pytest.fixture(scope="module")
def program():
    return support.build("structures.cpp")


def test_every_structural_type_reads_as_built(gdb, program):
    assert_prints_expectations(gdb, program, EXPECTED)


def test_look_alikes_keep_gdbs_own_output(gdb, program):
    shown, errors, _ = printed(gdb, program, LOOK_ALIKES)
    raw, _, _ = printed(gdb, program, ["/r " + name for name in LOOK_ALIKES])
    assert shown == raw and all(text.startswith("{") for text in shown), shown
    # a struct with no transform word keeps its shape; its float[16] member is a plain array
    assert printed(gdb, program, ["plain_material"])[0][0].startswith("{values = T=(1, 2, 3)")


def test_the_structure_family_switch_turns_the_rule_off(gdb, program):
    shown, _, _ = printed(gdb, program, ["ray", "orientation"],
                          prelude=["disable pretty-printer global matrix;structure"])
    assert shown[0].startswith("{m0 = ") and shown[1].startswith("{w = "), shown
