"""Rust's euclid (tests/fixtures/rust_euclid, Debian's librust-euclid-dev) in LLDB (16, or
MATRIX_LLDB's), Rust's own formatters loaded beside ours as Debian's rust-lldb loads them.

rust-lldb adds its commands after ~/.lldbinit, where ours are imported, and LLDB puts the
category enabled last first: Rust's, whose synthetic children match every type (``.*``).  Our
summaries show either way (Rust's category has none for euclid's types); our children show
once ``matrix set children`` has put our category first again."""

import re

import pytest

import lldb_harness
from lldb_harness import value_line

import rust_fixtures  # noqa: E402 (lldb_harness puts tests/ on sys.path)

FIRST = "T=(1, 2, 3) R[xyz]=(10°, 20°, 30°) S=(2, 3, 4)"  # composed: inside, through, listed
CHILD_NAMES = ("script value = lldb.frame.FindVariable('turned'); print('children', "
               "[value.GetChildAtIndex(i).GetName() for i in range(value.GetNumChildren())])")


@pytest.fixture(scope="module")
def program():
    return rust_fixtures.program_or_skip()


@pytest.fixture(scope="module")
def rust_formatters():
    directory = rust_fixtures.rust_lldb_etc()
    if directory is None:
        pytest.skip("Rust's LLDB formatters not found: Debian's rust-lldb files (scripts/"
                    "install-deps.sh --test unpacks them into /opt/rust-lldb: the package "
                    "itself needs python3-lldb-14, which python3-lldb-16 excludes)")
    return rust_fixtures.rust_lldb_commands(directory)


def _run(program, commands, rust_formatters=None, rust_first=False):
    """LLDB stopped in the fixture: ours imported, and Rust's after them (as rust-lldb with
    ours in ~/.lldbinit) or, ``rust_first``, before them."""
    rust = list(rust_formatters or ())
    if rust_first:
        return lldb_harness.run(program, commands, before=rust + [lldb_harness.IMPORT],
                                load=False)
    return lldb_harness.run(program, commands, before=rust)


def _summary(run, name):
    """The text after "NAME = " (a type read by its structure keeps LLDB's children: " {")."""
    text = value_line(run.first("frame variable " + name)).split(" = ", 1)[1]
    return text[:-2] if text.endswith(" {") else text


@pytest.mark.parametrize("rust_first", [False, True], ids=["rust-lldb-order", "rust-first"])
def test_every_value_shows_its_summary_beside_rusts_formatters(program, rust_formatters,
                                                               rust_first):
    expected = rust_fixtures.expectations()
    run = _run(program, ["type category list"] + ["frame variable " + name
                                                  for name, _ in expected],
               rust_formatters, rust_first)
    run.assert_clean()
    assert "Category: Rust (enabled)" in run.output("type category list")
    assert [(name, _summary(run, name)) for name, _ in expected] == expected


def test_without_rusts_formatters_the_summaries_are_the_same(program):
    expected = rust_fixtures.expectations()
    run = _run(program, ["frame variable " + name for name, _ in expected])
    run.assert_clean()
    assert [(name, _summary(run, name)) for name, _ in expected] == expected


def test_inside_a_struct_through_a_reference_and_in_rusts_vec(program, rust_formatters):
    run = _run(program, ["frame variable inside", "frame variable through",
                         "frame variable listed"], rust_formatters)
    run.assert_clean()
    assert run.output("frame variable inside") == [
        "(rust_euclid::Holder) inside = {", "  value = " + FIRST, "  id = 7", "}"]
    assert re.fullmatch(r"through = 0x[0-9a-f]+ " + re.escape(FIRST),
                        value_line(run.first("frame variable through")))
    assert run.output("frame variable listed")[1:] == ["  [0] = " + FIRST, "  [1] = " + FIRST,
                                                       "}"]
    assert value_line(run.first("frame variable listed")) == "listed = size=2 {"


def test_our_children_show_once_matrix_set_children_puts_ours_first(program, rust_formatters):
    run = _run(program, [CHILD_NAMES, "matrix set children on", CHILD_NAMES, "type category list"],
               rust_formatters)
    run.assert_clean()
    # before: Rust's category first, its synthetic children the members
    assert run.output(CHILD_NAMES)[0].startswith("children ['m11', 'm12', 'm13', 'm14', ")
    assert run.output(CHILD_NAMES, 1) == [
        "children ['translation', 'rotation', 'scale', 'quaternion', 'row0', 'row1', 'row2', "
        "'row3']"]
    categories = run.output("type category list")
    assert categories.index("Category: matrix (enabled)") < \
        categories.index("Category: Rust (enabled)")


def test_type_category_enable_puts_ours_first_too(program, rust_formatters):
    """Children on in ~/.lldbinit, then rust-lldb's formatters: Rust's category first."""
    run = lldb_harness.run(program, [CHILD_NAMES, "type category enable matrix", CHILD_NAMES],
                           before=["matrix set children on"] + rust_formatters)
    run.assert_clean()
    assert run.output(CHILD_NAMES)[0].startswith("children ['m11', 'm12', 'm13', 'm14', ")
    assert run.output(CHILD_NAMES, 1)[0].startswith("children ['translation', 'rotation', ")


def test_a_pure_rotation_reads_by_euclids_row_vectors_not_by_its_numbers(program,
                                                                        rust_formatters):
    """create_rotation's 3x3 fits both layouts, and the two read opposite turns: the catalog
    knows euclid's row vectors, so nothing is assumed, and with the family off the members
    show as LLDB shows them."""
    run = _run(program, ["matrix turned", "matrix disable euclid", "frame variable turned"],
               rust_formatters)
    run.assert_clean()
    assert "  summary:     T=(0, 0, 0) R[xyz]=(0°, 0°, -30°) S=(1, 1, 1)" in \
        run.output("matrix turned")
    assert not any(line.startswith("  assumed:") for line in run.output("matrix turned"))
    assert run.output("frame variable turned")[:3] == [
        "(euclid::transform3d::Transform3D<float, euclid::UnknownUnit, euclid::UnknownUnit>) "
        "turned = {", "  m11 = 0.866025388", "  m12 = -0.5"]


def test_the_report_names_the_structure_that_read_each_kind(program, rust_formatters):
    commands = ["matrix planar", "matrix rotation", "matrix rigid"]
    run = _run(program, commands, rust_formatters)
    run.assert_clean()
    recognised = [line for command in commands for line in run.output(command)
                  if line.startswith("  recognised:")]
    assert recognised == [
        "  recognised:  by its structure: type name 'transform', 6 floats, a 2D affine "
        "(members m11, m12, m21, m22, m31, m32)",
        "  recognised:  by its structure: type name 'rotation', 4 floats, a quaternion "
        "(members i, j, k, r)",
        "  recognised:  by its structure: composite, members rotation (quaternion, members "
        "i, j, k, r) + translation (translation)"]
