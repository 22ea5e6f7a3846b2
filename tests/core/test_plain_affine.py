"""Issue 21.8: the shortcut for plain matrices (matrix_decompose.plain_affine) writes the line
decompose then summary write, character for character, or leaves the matrix to them.

A differential test: the general path is the reference (its numbers are checked against
independent oracles elsewhere); here matrices from builders.affine -- all 24 orders, both
angle choices, float32 and float64, scales and translations far apart, angles at and near
the poles, at and near the thresholds that decide a 0 or a digit, shears at the summary's
floor, mirrors, zero scales, diagonals, bottom rows off by rounding, NaN -- are read both
ways.  Each plain kind of matrix must be answered by the shortcut (else it has stopped
speeding anything up) and every other left to the general path.
"""

import math
import struct

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from builders import affine, column_major, euler_rotation, float32, row_major
from test_roundtrip import EXPLORE_SEED, seeded
from debugger_common import readout
from debugger_common.catalog.model import MatrixType
from debugger_common.settings import Settings
from matrix_decompose import CONVENTIONS, decompose
from matrix_decompose.plain_affine import plain_summary

ORDERS = sorted(CONVENTIONS)
SETTINGS = settings(max_examples=800, deadline=None, derandomize=EXPLORE_SEED is None,
                    print_blob=True)


def both(rows, dtype="float32", order="xyz", angles="smallest", depth="gl", precision=6,
         ascii=False):
    """(the shortcut's line or None, the general path's line) for the 4x4 ``rows``."""
    flat = column_major(rows)
    if dtype == "float32":
        flat = [float32(value) for value in flat]
    shortcut = plain_summary(flat, dtype, order, angles, depth, precision, ascii)
    general = decompose(flat, order=order, dtype=dtype, depth=depth, angles=angles).summary(
        precision, ascii)
    return shortcut, general


def assert_same_or_left(rows, **options):
    shortcut, general = both(rows, **options)
    assert shortcut is None or shortcut == general, (rows, options)
    return shortcut


# angles that land at the thresholds: 0, within the angle tolerance of 0 (~5.5e-5 degrees in
# float32), about where the digits kept start to drop, at and near the poles and -180
SPECIAL_ANGLES = [0.0, 1e-7, 5e-5, 6e-5, 1e-4, 2e-4, 1e-3, 0.01, 0.0137, 1.0, 30.0, 45.0,
                  89.99, 89.9999, 90.0, 90.0001, 120.0, 179.99, 179.9999, 180.0, -179.9999,
                  -179.99, -90.0, -45.0, -1e-4]
angle = st.one_of(st.sampled_from(SPECIAL_ANGLES), st.floats(-180.0, 180.0))
magnitude = st.one_of(st.floats(0.01, 100.0), st.sampled_from([1.0, 2.0, 1e-6, 1e6, 1e-30]))
scale = st.one_of(magnitude, st.builds(lambda m: -m, magnitude), st.just(0.0))
translation_part = st.one_of(st.floats(-1e4, 1e4), st.sampled_from([0.0, 1e-7, 1e7, -3.0]))
# shears about the summary's floor (16 float32 units, ~9.5e-7), and plain ones
shear_part = st.one_of(st.just(0.0), st.sampled_from([5e-7, 9e-7, 1e-6, 2e-6, -1e-6]),
                       st.floats(-0.5, 0.5))
options = st.fixed_dictionaries({
    "dtype": st.sampled_from(["float32", "float64"]), "order": st.sampled_from(ORDERS),
    "angles": st.sampled_from(["smallest", "classic"]),
    "depth": st.sampled_from(["gl", "gl", "d3d"]),
    "precision": st.sampled_from([6, 6, 1, 3, 9, 15, 17]), "ascii": st.booleans()})


@seeded
@SETTINGS
@given(st.tuples(angle, angle, angle), st.tuples(scale, scale, scale),
       st.tuples(translation_part, translation_part, translation_part),
       st.one_of(st.just((0.0, 0.0, 0.0)), st.tuples(shear_part, shear_part, shear_part)),
       options)
def test_the_shortcut_writes_the_general_line_or_none(angles, scales, translation, shear,
                                                     chosen):
    rows = affine(translation, euler_rotation(chosen["order"], angles), scales, shear)
    assert_same_or_left(rows, **chosen)


def test_plain_matrices_of_every_order_take_the_shortcut():
    """Turns, scales and translations of every order, in float32 and float64: answered by
    the shortcut, and as the general path answers."""
    answered = 0
    for order in ORDERS:
        proper = order[0] == order[2]  # its poles: a middle angle of 0 or 180
        turns = [(10.0, 20.0, 30.0), (0.0, 35.0, 0.0), (-120.0, 50.0, 1.0)] + (
            [] if proper else [(0.0, 0.0, 45.0), (0.0, 0.0, 0.0)])
        for angles in turns:
            for dtype in ("float32", "float64"):
                rows = affine((1.0, -2.0, 3.5), euler_rotation(order, angles), (2.0, 3.0, 4.0))
                shortcut, general = both(rows, dtype=dtype, order=order)
                assert shortcut == general, (order, angles, dtype)
                answered += 1
    assert answered == (12 * 3 + 12 * 5) * 2


@pytest.mark.parametrize("rows, why", [
    (affine(scale=(-1.0, 1.0, 1.0)), "mirrored"),
    (affine(scale=(1.0, 0.0, 1.0)), "degenerate"),
    (affine(shear=(0.25, 0.0, 0.0)), "sheared"),
    (affine(rotation=euler_rotation("xyz", (10.0, 90.0, 30.0))), "gimbal lock"),
    (affine((1.0, 2.0, 3.0), scale=(2.0, 3.0, -4.0)), "diagonal with a negative z"),
    ([[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0],
      [0.0, 0.0, 0.0, 2.0]], "homogeneous"),
    ([[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0],
      [0.0, 0.0, 1e-9, 1.0]], "a bottom row off by rounding"),
    ([[1.0, 0.0, 0.0, math.nan], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0],
      [0.0, 0.0, 0.0, 1.0]], "non-finite translation"),
    ([[math.inf, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0],
      [0.0, 0.0, 0.0, 1.0]], "non-finite"),
    ([[1e300, 0.0, 0.0, 0.0], [0.0, 1e300, 0.0, 0.0], [0.0, 0.0, 1e300, 0.0],
      [0.0, 0.0, 0.0, 1.0]], "columns that overflow a product"),
])
def test_matrices_with_a_flag_or_a_rare_reading_are_left_to_the_general_path(rows, why):
    assert both(rows, dtype="float64")[0] is None, why


def test_a_diagonal_is_left_to_the_general_path_under_d3d_depth():
    rows = affine((1.0, 2.0, 3.0), scale=(2.0, 3.0, 4.0))
    assert both(rows, depth="d3d")[0] is None
    assert both(rows)[0] == "T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(2, 3, 4)"


def test_a_bad_order_is_left_to_the_general_path_that_names_it():
    flat = column_major(affine((1.0, 2.0, 3.0)))
    assert plain_summary(flat, "float32", order="xyw") is None
    assert plain_summary(flat, "float32", angles="largest") is None


def test_float64_data_that_are_all_float32_read_as_float32_both_ways():
    rows = affine((0.1, 0.2, 0.3), euler_rotation("xyz", (10.0, 20.0, 30.0)), (1.5, 1.5, 1.5))
    rows = [[float32(value) for value in row] for row in rows]
    shortcut, general = both(rows, dtype="float64")
    assert shortcut == general == "T=(0.1, 0.2, 0.3) R[xyz]=(10°, 20°, 30°) S=(1.5, 1.5, 1.5)"


# readout: the same line from the bytes of a type, with or without the shortcut


@pytest.mark.parametrize("layout, store", [("column-major", column_major),
                                           ("row-major", row_major)])
@pytest.mark.parametrize("scalar, code", [("float", "f"), ("double", "d")])
def test_readout_writes_the_same_line_in_either_layout(layout, store, scalar, code):
    matrix_type = MatrixType("test", scalar, (4, 4), layout, 8)
    chosen = Settings()
    rows = affine((1.0, 2.0, 3.0), euler_rotation("xyz", (10.0, 20.0, 30.0)), (1.0, 2.0, 3.0))
    data = b"\0" * 8 + struct.pack("=16" + code, *store(rows))
    shortcut = readout.summary_and_children(matrix_type, data, chosen, with_children=False)
    general = readout.summary_and_children(matrix_type, data, chosen, with_children=True)
    assert shortcut[0] == general[0] == "T=(1, 2, 3) R[xyz]=(10°, 20°, 30°) S=(1, 2, 3)"
    assert readout._plain_summary(matrix_type, data, chosen) == shortcut[0]  # it answered


def test_readout_follows_the_settings_on_the_shortcut():
    matrix_type = MatrixType("test", "float", (4, 4), "column-major", 0)
    chosen = Settings()
    rows = affine((1.0, 2.0, 3.0), euler_rotation("ZYX", (10.0, 20.0, 30.0)))
    data = struct.pack("=16f", *column_major(rows))
    for name, value in (("order", "ZYX"), ("precision", "2"), ("ascii", "on"),
                        ("angles", "classic")):
        chosen.set(name, value)
        assert readout._plain_summary(matrix_type, data, chosen) is not None
        assert readout.summary_and_children(matrix_type, data, chosen, False)[0] == \
            readout.summary_and_children(matrix_type, data, chosen, True)[0]
    assert readout.summary_or_marker(matrix_type, data, chosen) == \
        "T=(1, 2, 3) R[ZYX]=(10deg, 20deg, 30deg) S=(1, 1, 1)"


def test_readout_leaves_short_data_and_other_types_to_the_general_path():
    matrix_type = MatrixType("test", "float", (4, 4), "column-major", 0)
    assert readout._plain_summary(matrix_type, b"\0" * 60, Settings()) is None
    assert readout.summary_or_marker(matrix_type, b"\0" * 60) == \
        readout.marker("60 bytes where 64 are needed")
    for other in (MatrixType("test", "float", (3, 3), "column-major", 0),
                  MatrixType("test", "float", (4, 4), None, 0),
                  MatrixType("test", "float", (4, 4), "column-major", 0, rule="4x4 floats")):
        assert readout._plain_summary(other, b"\0" * 64, Settings()) is None
