"""Rust's euclid (tests/fixtures/rust_euclid, Debian's librust-euclid-dev) in both GDBs, run by
Debian's rust-gdb, Rust's own printers loaded beside ours.

GDB asks an objfile's printers before the global ones: Rust's (the program's
.debug_gdb_scripts loads them into its objfile) come first and answer only for Rust's
standard types (Vec, String, ...), so euclid's reach ours, and a Vec of them is Rust's
Vec around our summaries."""

import os

import pytest

from gdb_harness import NO_TRACEBACK, history, run

import rust_fixtures  # noqa: E402 (gdb_harness puts tests/ on sys.path)

STOP = ["break rust_euclid::stop_here", "run", "up"]
FIRST = "T=(1, 2, 3) R[xyz]=(10°, 20°, 30°) S=(2, 3, 4)"  # composed: inside, through, listed


@pytest.fixture(scope="module")
def program():
    return rust_fixtures.program_or_skip()


@pytest.fixture
def rust_gdb(gdb):
    """Debian's rust-gdb wrapper around each GDB (RUST_GDB names it)."""
    if not os.access(rust_fixtures.RUST_GDB, os.X_OK):
        pytest.skip("Debian's rust-gdb not installed (apt-get install rust-gdb)")
    return gdb


def _printed(gdb, program, expressions, prelude=(), wrapped=True):
    """What `print EXPR` shows for each expression, the output's lines, and stderr."""
    commands = STOP + list(prelude) + ["print " + expression for expression in expressions]
    if wrapped:
        lines, errors = run(rust_fixtures.RUST_GDB, program, commands, env={"RUST_GDB": gdb})
    else:
        lines, errors = run(gdb, program, commands)
    values = history(lines)
    return [values.get(index + 1) for index in range(len(expressions))], lines, errors


def test_every_value_prints_its_summary_beside_rusts_printers(rust_gdb, program):
    expected = rust_fixtures.expectations()
    names = [name for name, _ in expected]
    shown, lines, errors = _printed(rust_gdb, program, names, prelude=["info pretty-printer"])
    assert list(zip(names, shown)) == expected
    # Rust's printers are there: rust-gdb loaded them into the program's objfile
    objfile = [index for index, line in enumerate(lines) if line.startswith("objfile ")]
    assert objfile and lines[objfile[0] + 1].strip() == "lookup", lines
    assert not NO_TRACEBACK.search(errors)


def test_without_rusts_printers_the_summaries_are_the_same(gdb, program):
    expected = rust_fixtures.expectations()
    shown, _, errors = _printed(gdb, program, [name for name, _ in expected], wrapped=False)
    assert shown == [summary for _, summary in expected]
    assert not NO_TRACEBACK.search(errors)


def test_inside_a_struct_through_a_reference_and_in_rusts_vec(rust_gdb, program):
    shown, _, errors = _printed(rust_gdb, program, ["inside", "*through", "listed"])
    assert shown == ["rust_euclid::Holder {value: %s, id: 7}" % FIRST, FIRST,
                     "Vec(size=2) = {%s, %s}" % (FIRST, FIRST)]
    assert not NO_TRACEBACK.search(errors)


def test_a_pure_rotation_reads_by_euclids_row_vectors_not_by_its_numbers(rust_gdb, program):
    """create_rotation's 3x3 fits both layouts, and the two read opposite turns: the catalog
    knows euclid's row vectors, so nothing is assumed; by structure alone it would be."""
    shown, _, _ = _printed(rust_gdb, program, ["turned", "turned"],
                           prelude=["print turned", "matrix disable euclid"])
    assert shown[0] == dict(rust_fixtures.expectations())["turned"]
    assert shown[1].startswith("euclid::transform3d::Transform3D<f32, euclid::UnknownUnit, "
                               "euclid::UnknownUnit> {m11: 0.866025388, m12: -0.5, ")


def test_the_report_of_each_kind(rust_gdb, program):
    lines, errors = run(rust_fixtures.RUST_GDB, program, STOP + [
        "matrix turned", "matrix planar", "matrix rotation", "matrix rigid"],
        env={"RUST_GDB": rust_gdb})
    assert "matrix (4x4, float32, stored column-major)" in lines
    assert "  recognised:  by its structure: type name 'transform', 6 floats, a 2D affine " \
        "(members m11, m12, m21, m22, m31, m32)" in lines
    assert "  recognised:  by its structure: type name 'rotation', 4 floats, a quaternion " \
        "(members i, j, k, r)" in lines
    assert "  recognised:  by its structure: composite, members rotation (quaternion, members " \
        "i, j, k, r) + translation (translation)" in lines
    assert not any(line.startswith("  assumed:") for line in lines), lines
    assert not NO_TRACEBACK.search(errors)


def test_children_are_text_although_rusts_char_is_four_bytes(rust_gdb, program):
    """A child's text travels in a vector of one-byte chars: in a Rust frame GDB's "char" is
    Rust's (four bytes), which made every child raise before."""
    shown, _, errors = _printed(rust_gdb, program, ["turned", "spin"],
                                prelude=["set matrix children on"])
    # create_rotation(30 degrees about z) on row vectors: M's rows are the stored columns
    assert shown == [
        "T=(0, 0, 0) R[xyz]=(0°, 0°, -30°) S=(1, 1, 1) = {translation = (0, 0, 0), rotation = "
        "(0°, 0°, -30°), scale = (1, 1, 1), quaternion = (0.965926, 0, 0, -0.258819), row0 = "
        "(0.866025, 0.5, 0, 0), row1 = (-0.5, 0.866025, 0, 0), row2 = (0, 0, 1, 0), row3 = "
        "(0, 0, 0, 1)}",
        "T=(0, 0) R=-45° S=(1, 1) = {translation = (0, 0), rotation = (-45°), scale = (1, 1), "
        "shear = (0), row0 = (0.707107, 0.707107, 0), row1 = (-0.707107, 0.707107, 0), "
        "row2 = (0, 0, 1)}"]
    assert not NO_TRACEBACK.search(errors)
