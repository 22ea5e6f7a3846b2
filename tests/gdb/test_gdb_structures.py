"""Types no catalog entry names read by their structure (tests/fixtures/structures.cpp) or by
their members, as a transform's parts (tests/fixtures/composites.cpp)."""

import pytest

from gdb_harness import assert_prints_expectations, printed, support
from structures_fixture import LOOK_ALIKES


@pytest.fixture(scope="module")
def program():
    return support.build("structures.cpp")


@pytest.fixture(scope="module")
def composites():
    return support.build("composites.cpp")


@pytest.mark.parametrize("source", sorted(LOOK_ALIKES))
def test_every_structural_type_reads_as_built(gdb, source):
    assert_prints_expectations(gdb, support.build(source), support.expectations(source))


@pytest.mark.parametrize("source", sorted(LOOK_ALIKES))
def test_look_alikes_keep_gdbs_own_output(gdb, source):
    program, names = support.build(source), LOOK_ALIKES[source]
    shown, errors, _ = printed(gdb, program, names)
    raw, _, _ = printed(gdb, program, ["/r " + name for name in names])
    assert shown == raw and all(text.startswith("{") for text in shown), shown


def test_a_plain_array_member_of_a_plain_struct_still_reads(gdb, program):
    # a struct with no transform word keeps its shape; its float[16] member is a plain array
    assert printed(gdb, program, ["plain_material"])[0][0].startswith("{values = T=(1, 2, 3)")


def test_the_structure_family_switch_turns_the_rule_off(gdb, program, composites):
    prelude = ["disable pretty-printer global matrix;structure"]
    shown = printed(gdb, program, ["ray", "orientation"], prelude=prelude)[0] + \
        printed(gdb, composites, ["godot", "pose"], prelude=prelude)[0]
    assert [text.split(" = ", 1)[0] for text in shown] == ["{m0", "{w", "{basis", "{position"], \
        shown


def test_the_report_names_the_rule_that_matched(gdb, composites, program):
    _, errors, lines = printed(gdb, composites, [], prelude=["matrix pose", "matrix rigid"])
    _, _, named = printed(gdb, program, [], prelude=["matrix layer"])
    rules = [line.strip() for line in lines + named if "recognised:" in line]
    assert rules == [
        "recognised:  by its structure: composite, members orientation (quaternion, members "
        "x, y, z, w) + position (translation)",
        "recognised:  by its structure: composite, members s, c (sine, cosine) + t "
        "(translation)",
        "recognised:  by its structure: type name 'transform', 16 doubles, grid from member "
        "names, layout from the numbers"], rules
