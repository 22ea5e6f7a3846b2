"""What `frame variable`, `v`, `p` and `expr` show for every catalog type, in one LLDB run per build.

The expected text is the fixture's own ``// expect: NAME => TEXT`` line, so
the same values read the same in GDB and in LLDB.
"""

import functools

import pytest

import lldb_harness
from lldb_harness import USER_TYPE, value_line

EXPECTATIONS = lldb_harness.support.expectations("matrices.cpp")
WORLD = dict(EXPECTATIONS)["world"]
MIRROR = dict(EXPECTATIONS)["mirror"]
IDENTITY = "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)"
EXTRA = ["v world", "p world", "expr world", "frame variable *world_ptr",
         "frame variable world_ptr", "frame variable world_ref", "frame variable several",
         "frame variable many", "frame variable not_a_matrix", "frame variable plain",
         "frame variable --raw world", "frame variable -P 1 world_ptr"]
PARTS = "frame variable world.translation world.rotation world.scale world.translation[2]"


@functools.lru_cache(maxsize=None)
def listing(program, children="auto"):
    """The command line's output; ``children``: the `matrix set children` mode."""
    commands = ["frame variable %s" % name for name, _ in EXPECTATIONS] + EXTRA
    if children == "on":
        commands.append(PARTS)
    run = lldb_harness.run(program, commands, before=["matrix register " + USER_TYPE,
                                                      "matrix set children " + children])
    run.assert_clean()
    return run


PLAIN_ARRAYS = {"array16": 16, "array44": 4, "darray16": 16}


@pytest.mark.parametrize("name,expected", EXPECTATIONS, ids=[name for name, _ in EXPECTATIONS])
def test_every_catalog_type_shows_its_summary_on_one_line(any_build, name, expected):
    lines = listing(any_build).output("frame variable %s" % name)
    if name in PLAIN_ARRAYS:  # the summary, then the array's own children
        assert value_line(lines[0]) == "%s = %s {" % (name, expected)
        assert [line.split(" = ")[0] for line in lines[1:-1]] == [
            "  [%d]" % index for index in range(PLAIN_ARRAYS[name])] and lines[-1] == "}"
    else:
        assert [value_line(line) for line in lines] == ["%s = %s" % (name, expected)]


# LLDB 16's `p` names its result $0, `expr` $1; from LLDB 17 `p` of a variable names none
@pytest.mark.parametrize("command,expected", [
    ("v world", "(glm::mat4) world = " + WORLD),
    ("p world", ("(glm::mat4) $0 = " + WORLD, "(glm::mat4) " + WORLD)),
    ("expr world", ("(glm::mat4) $1 = " + WORLD, "(glm::mat4) $0 = " + WORLD)),
    ("frame variable *world_ptr", "(glm::mat4) *world_ptr = " + WORLD),
])
def test_v_p_expr_and_a_dereferenced_pointer(any_build, command, expected):
    shown = listing(any_build).output(command)
    assert len(shown) == 1 and shown[0] in ((expected,) if isinstance(expected, str) else expected)


def test_a_pointer_shows_its_address_then_the_summary(any_build):
    line = listing(any_build).first("frame variable world_ptr")
    address, summary = value_line(line)[len("world_ptr = "):].split(" ", 1)
    assert line.startswith("(glm::mat4 *) world_ptr = 0x")
    assert int(address, 16) != 0 and summary == WORLD


def test_a_reference_or_pointer_shows_the_summary_alone(any_build):
    """Issue 22: LLDB 16 went on with the referent's raw members (": {" and glm's value =
    {...}) where GDB's `print world_ref` shows the summary alone."""
    run = listing(any_build)
    lines = run.output("frame variable world_ref")
    assert len(lines) == 1 and lines[0].startswith("(glm::mat4 &) world_ref = 0x"), lines
    assert lines[0].endswith(" " + WORLD)
    pointed = run.output("frame variable -P 1 world_ptr")
    assert len(pointed) == 1 and pointed[0].startswith("(glm::mat4 *) world_ptr = 0x"), pointed
    assert pointed[0].endswith(" " + WORLD)


def test_arrays_of_matrices_and_std_vector(any_build):
    run = listing(any_build)
    # no synthetic children on the command line: LLDB writes a short array of values
    # whose summaries hide their children on one line (as GDB's print does)
    assert run.output("frame variable several") == [
        "(glm::mat4[3]) several = ([0] = %s, [1] = %s, [2] = %s)" % (WORLD, MIRROR, IDENTITY)]
    assert listing(any_build, "on").output("frame variable several") == [
        "(glm::mat4[3]) several = {", "  [0] = " + WORLD, "  [1] = " + MIRROR,
        "  [2] = " + IDENTITY, "}"]
    lines = run.output("frame variable many")
    # LLDB 16 spells glm's default qualifier (glm::packed_highp), later LLDBs omit it
    assert lines[0].startswith("(std::vector<glm::mat<4, 4, float")
    assert lines[0].endswith(" many = size=2 {")
    assert lines[1:] == ["  [0] = " + WORLD, "  [1] = " + MIRROR, "}"]


def test_a_plain_array_that_is_no_transform_keeps_its_children(any_build):
    lines = listing(any_build).output("frame variable not_a_matrix")
    assert lines == (["(float[16]) not_a_matrix = {"] +
                     ["  [%d] = %d" % (index, index + 1) for index in range(16)] + ["}"])


def test_other_values_are_untouched(any_build):
    assert listing(any_build).output("frame variable plain") == ["(Plain) plain = (a = 7, b = 2.5)"]


def test_raw_still_shows_the_members(any_build):
    lines = listing(any_build).output("frame variable --raw world")
    assert lines[:3] == ["(glm::mat4) world = {", "  value = {", "    [0] = {"]


def test_expanding_shows_translation_rotation_scale_quaternion_and_rows(any_build):
    lines = listing(any_build, "on").output("frame variable -P 1 world_ptr")
    assert lines[0].endswith(" " + WORLD + " {")
    assert lines[1:] == [
        # a part's text, then LLDB's own one-line form of its numbers
        "  translation = (1, 2, 3) ([0] = 1, [1] = 2, [2] = 3)",
        "  rotation = (0°, 0°, 30°) ([0] = 0, [1] = 0, [2] = 30)",
        "  scale = (2, 3, 4) ([0] = 2, [1] = 3, [2] = 4)",
        # LLDB's own "vector types" summary writes a float[4] as a tuple
        "  quaternion = (0.965925812, 0, 0, 0.258819044)", "  row0 = (1.73205078, -1.5, 0, 1)",
        "  row1 = (1, 2.59807611, 0, 2)", "  row2 = (0, 0, 4, 3)", "  row3 = (0, 0, 0, 1)", "}"]


def test_the_parts_are_arrays_of_numbers(any_build):
    assert listing(any_build, "on").output(PARTS) == [
        "(float[3]) translation = (1, 2, 3) ([0] = 1, [1] = 2, [2] = 3)",
        "(float[3]) rotation = (0°, 0°, 30°) ([0] = 0, [1] = 0, [2] = 30)",
        "(float[3]) scale = (2, 3, 4) ([0] = 2, [1] = 3, [2] = 4)",
        "(float) world.translation[2] = 3"]


def test_without_the_formatters_lldb_shows_its_raw_form(matrices):
    run = lldb_harness.run(matrices, ["frame variable world"], load=False)
    assert run.first("frame variable world") == "(glm::mat4) world = {"


def test_type_category_disable_matrix_turns_everything_off(matrices):
    run = lldb_harness.run(matrices, [
        "frame variable world", "type category disable matrix", "frame variable world",
        "frame variable array16", "type category enable matrix", "frame variable world"])
    run.assert_clean()
    assert run.output("frame variable world", 0) == ["(glm::mat4) world = " + WORLD]
    assert run.first("frame variable world", 1) == "(glm::mat4) world = {"
    assert run.first("frame variable array16") == "(float[16]) array16 = {"
    assert run.output("frame variable world", 2) == ["(glm::mat4) world = " + WORLD]


def test_the_category_is_listed_and_enabled(matrices):
    run = lldb_harness.run(matrices, ["type category list matrix"], stop=None, up=False)
    run.assert_clean()
    assert run.output("type category list matrix") == ["Category: matrix (enabled)"]


def test_importing_twice_is_harmless(matrices):
    run = lldb_harness.run(matrices, ["frame variable world"], before=[lldb_harness.IMPORT])
    run.assert_clean()
    assert run.output(lldb_harness.IMPORT, 0) == [] and run.output(lldb_harness.IMPORT, 1) == []
    assert run.output("frame variable world") == ["(glm::mat4) world = " + WORLD]
