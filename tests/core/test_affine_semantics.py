"""Issue 2 item 5, the affine cases: translation per layout, signed scale, gimbal lock,
zero scale and shear.  Every expectation is built from known parts (builders.py)."""

import math

import pytest

from builders import (affine, angle_difference, column_major, euler_rotation, max_difference,
                      relative_difference, rotation_about, row_major, rows_from_column_major)
from matrix_decompose import AFFINE, DEGENERATE, PROPER_EULER, TAIT_BRYAN, compose, decompose


def assert_close(actual, expected, tolerance=1e-12):
    assert len(actual) == len(expected)
    for a, e in zip(actual, expected):
        assert abs(a - e) <= tolerance * max(1.0, abs(e)), (actual, expected)


def assert_rotation_proper(result):
    rotation = result.rotation_matrix
    for i in range(3):
        for j in range(3):
            dot = sum(rotation[k][i] * rotation[k][j] for k in range(3))
            assert abs(dot - (1.0 if i == j else 0.0)) < 1e-12
    (a, b, c), (d, e, f), (g, h, i) = rotation
    assert abs(a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g) - 1.0) < 1e-12


def recomposed_rows(result):
    return rows_from_column_major(compose(result.translation, result.rotation, result.scale,
                                          result.order, result.shear))


# --- translation from the layout ("Taking matrices apart"'s step one) -------------------------------

def test_translation_column_major_reads_flat_indices_12_13_14():
    flat = column_major(affine((7.0, -8.0, 9.5), rotation_about("y", 40.0), (2.0, 3.0, 4.0)))
    assert flat[12:15] == [7.0, -8.0, 9.5]
    result = decompose(flat)
    assert result.translation == (7.0, -8.0, 9.5)
    assert_close(result.scale, (2.0, 3.0, 4.0))
    assert_close(result.rotation, (0.0, 40.0, 0.0))


def test_translation_row_major_reads_flat_indices_3_7_11():
    flat = row_major(affine((7.0, -8.0, 9.5), rotation_about("y", 40.0), (2.0, 3.0, 4.0)))
    assert (flat[3], flat[7], flat[11]) == (7.0, -8.0, 9.5)
    result = decompose(flat, layout="row-major")
    assert result.translation == (7.0, -8.0, 9.5)
    assert_close(result.rotation, (0.0, 40.0, 0.0))
    # the same numbers read as column-major put the translation in the bottom row: projective
    assert decompose(flat).kind == "projective"


def test_translation_of_direct3d_row_vector_memory_is_the_last_row():
    # Direct3D's row-vector matrix Mt = transpose(M), stored row by row: "the first three
    # values in the last row" -- the same memory image as M column-major.
    rows = affine((1.0, 2.0, 3.0), rotation_about("z", 30.0), (2.0, 3.0, 4.0))
    transposed = [[rows[c][r] for c in range(4)] for r in range(4)]
    memory = row_major(transposed)
    assert memory[12:15] == [1.0, 2.0, 3.0]
    assert decompose(memory).summary() == "T=(1, 2, 3) R[xyz]=(0°, 0°, 30°) S=(2, 3, 4)"


def test_affine_compact_3x4_and_3x3_inputs():
    rows = affine((1.0, 2.0, 3.0), rotation_about("x", 45.0), (2.0, 2.0, 2.0))
    compact_column = [rows[r][c] for c in range(4) for r in range(3)]
    compact_row = [rows[r][c] for r in range(3) for c in range(4)]
    for flat, layout in ((compact_column, "column-major"), (compact_row, "row-major")):
        result = decompose(flat, layout=layout)
        assert result.translation == (1.0, 2.0, 3.0)
        assert_close(result.rotation, (45.0, 0.0, 0.0))
    linear = [rows[r][c] for c in range(3) for r in range(3)]
    result = decompose(linear)
    assert result.shape == (3, 3)
    assert_close(result.rotation, (45.0, 0.0, 0.0))
    assert_close(result.scale, (2.0, 2.0, 2.0))


def test_layout_aliases_and_unknown_layout():
    flat = row_major(affine((1.0, 2.0, 3.0)))
    assert decompose(flat, layout="row").translation == (1.0, 2.0, 3.0)
    with pytest.raises(ValueError):
        decompose(flat, layout="diagonal")


# --- signed scale: the minus goes where it leaves the smallest rotation ----------------------

@pytest.mark.parametrize("scale", [(1.0, 1.0, -1.0), (1.0, -1.0, 1.0), (-1.0, 1.0, 1.0),
                                   (2.0, 3.0, -4.0), (2.0, -3.0, 4.0), (-2.0, 3.0, 4.0)])
def test_negative_scale_on_one_axis_reads_back_without_rotation(scale):
    # glm::scale(1, 1, -1) must read S=(1, 1, -1), not a 180 degree turn plus another mirror
    result = decompose(column_major(affine(scale=scale)))
    assert result.kind == AFFINE
    assert result.mirrored is True
    assert_close(result.scale, scale)
    assert_close(result.rotation, (0.0, 0.0, 0.0))
    assert result.determinant < 0


@pytest.mark.parametrize("scale", [(1.0, 1.0, -1.0), (1.0, -1.0, 1.0), (-1.0, 1.0, 1.0)])
def test_negative_scale_under_a_rotation_keeps_the_rotation(scale):
    rotation = euler_rotation("xyz", (10.0, 20.0, 30.0))
    result = decompose(column_major(affine((1.0, 2.0, 3.0), rotation, scale)))
    assert result.mirrored
    assert_close(result.scale, scale)
    assert_close(result.rotation, (10.0, 20.0, 30.0))


def test_negative_scale_ties_go_to_x():
    # scale(-1, -1, -1): every axis leaves the same rotation (180 degrees); the seed picks X.
    # Q = -I, flipping x gives diag(1, -1, -1) = 180 degrees about X.
    result = decompose(column_major(affine(scale=(-1.0, -1.0, -1.0))))
    assert result.mirrored
    assert_close(result.scale, (-1.0, 1.0, 1.0))
    assert abs(angle_difference(result.rotation[0], 180.0)) < 1e-12
    assert_close(result.rotation[1:], (0.0, 0.0))
    # two negative axes are a 180 degree turn, not a mirror
    result = decompose(column_major(affine(scale=(-1.0, -1.0, 1.0))))
    assert not result.mirrored
    assert_close(result.scale, (1.0, 1.0, 1.0))
    assert abs(angle_difference(result.rotation[2], 180.0)) < 1e-12


def test_negative_scale_picks_the_axis_with_the_smallest_rotation_when_not_on_a_diagonal():
    # R = 170 degrees about z, S = (1, 1, -1): flipping z leaves 170 degrees; flipping x or y
    # would leave a rotation of 180 degrees about a horizontal axis -- larger.
    rotation = rotation_about("z", 170.0)
    result = decompose(column_major(affine(rotation=rotation, scale=(1.0, 1.0, -1.0))))
    assert_close(result.scale, (1.0, 1.0, -1.0))
    assert_close(result.rotation, (0.0, 0.0, 170.0))
    _, angle = result.axis_angle
    assert abs(angle - 170.0) < 1e-9


# --- gimbal lock -----------------------------------------------------------------------------

@pytest.mark.parametrize("order", TAIT_BRYAN)
@pytest.mark.parametrize("pole", [90.0, -90.0])
def test_gimbal_lock_tait_bryan_both_poles(order, pole):
    angles = (25.0, pole, 40.0)
    expected = euler_rotation(order, angles)
    result = decompose(column_major(affine(rotation=expected)), order=order)
    assert result.gimbal_lock is True
    assert result.rotation[0] == 0.0  # the first angle is pinned, as the seed pins X
    assert abs(result.rotation[1] - pole) < 1e-9
    rebuilt = euler_rotation(order, result.rotation)
    assert max_difference(rebuilt, expected) < 1e-12
    assert "gimbal-lock" in result.summary()


@pytest.mark.parametrize("order", PROPER_EULER)
@pytest.mark.parametrize("pole", [0.0, 180.0])
def test_gimbal_lock_proper_euler_at_0_and_180(order, pole):
    angles = (25.0, pole, 40.0)
    expected = euler_rotation(order, angles)
    result = decompose(column_major(affine(rotation=expected)), order=order)
    assert result.gimbal_lock is True
    assert result.rotation[0] == 0.0
    assert abs(result.rotation[1] - pole) < 1e-9
    assert max_difference(euler_rotation(order, result.rotation), expected) < 1e-12


@pytest.mark.parametrize("order", TAIT_BRYAN + PROPER_EULER)
def test_near_but_not_at_the_pole_is_not_locked_and_still_exact(order):
    # the seed's "|sin y| > 0.999" would pin here and miss by degrees
    pole = 90.0 if order[0].lower() != order[2].lower() else 0.0
    for offset in (1e-3, 1e-6, 1e-9):
        angles = (25.0, pole - offset if pole else offset, 40.0)
        expected = euler_rotation(order, angles)
        result = decompose(column_major(affine(rotation=expected)), order=order)
        assert max_difference(euler_rotation(order, result.rotation), expected) < 1e-12
    near_pole = euler_rotation(order, (25.0, 80.0 if pole else 10.0, 40.0))
    assert not decompose(column_major(affine(rotation=near_pole)), order=order).gimbal_lock


def test_seed_article_lock_example_reads_as_the_fixture_expects():
    # tests/fixtures/matrices.cpp "locked": R[xyz]=(0, 90, 30) gimbal-lock
    rotation = euler_rotation("xyz", (0.0, 90.0, 30.0))
    summary = decompose(column_major(affine(rotation=rotation))).summary()
    assert summary == "T=(0, 0, 0) R[xyz]=(0°, 90°, 30°) S=(1, 1, 1) gimbal-lock"


def test_middle_angle_near_pole_is_accurate_where_asin_is_not():
    # asin(1 - tiny) loses half the digits; atan2 with hypot keeps them
    angle = 90.0 - 1e-7
    rotation = euler_rotation("xyz", (0.0, angle, 0.0))
    result = decompose(column_major(affine(rotation=rotation)))
    assert abs(result.rotation[1] - angle) < 1e-12


# --- zero scale ------------------------------------------------------------------------------

@pytest.mark.parametrize("scale", [(0.0, 2.0, 3.0), (2.0, 0.0, 3.0), (2.0, 3.0, 0.0)])
def test_zero_scale_on_one_axis(scale):
    rotation = euler_rotation("xyz", (10.0, 20.0, 30.0))
    rows = affine((1.0, 2.0, 3.0), rotation, scale)
    result = decompose(column_major(rows))
    assert result.kind == DEGENERATE
    values = result.rotation + result.scale + result.translation + result.quaternion
    assert not any(math.isnan(v) for v in values)
    assert_rotation_proper(result)
    assert_close(result.scale, scale)
    # the surviving axes fix the whole rotation: it is the one we built
    assert_close(result.rotation, (10.0, 20.0, 30.0), 1e-9)
    assert relative_difference(rows, recomposed_rows(result)) < 1e-12
    assert "degenerate" in result.summary()


@pytest.mark.parametrize("scale", [(0.0, 0.0, 3.0), (0.0, 2.0, 0.0), (2.0, 0.0, 0.0),
                                   (0.0, 0.0, 0.0)])
def test_zero_scale_on_two_or_three_axes(scale):
    rotation = euler_rotation("xyz", (10.0, 20.0, 30.0))
    rows = affine((1.0, 2.0, 3.0), rotation, scale)
    result = decompose(column_major(rows))
    assert result.kind == DEGENERATE
    assert not any(math.isnan(v) for v in result.rotation + result.scale + result.quaternion)
    assert_rotation_proper(result)
    assert_close([abs(s) for s in result.scale], scale)
    # the surviving axis' direction is kept; the turn about it is arbitrary
    assert relative_difference(rows, recomposed_rows(result)) < 1e-12


@pytest.mark.parametrize("magnitude", [1e-3, 1e-12, 1e-30, 1e12])
def test_zero_scale_threshold_is_relative(magnitude):
    # glm refuses a uniform scale of 1e-3; a relative threshold keeps all of these affine
    rotation = euler_rotation("xyz", (10.0, 20.0, 30.0))
    scale = (magnitude, 2.0 * magnitude, 3.0 * magnitude)
    result = decompose(column_major(affine((0.0, 0.0, 0.0), rotation, scale)))
    assert result.kind == AFFINE
    assert_close(result.scale, scale)
    assert_close(result.rotation, (10.0, 20.0, 30.0), 1e-9)
    # a short column is its own numbers, not noise (issue 8 item 1): it keeps its scale
    short = decompose(column_major(affine(rotation=rotation,
                                          scale=(magnitude, magnitude * 1e-15, magnitude))))
    assert short.kind == AFFINE
    assert_close(short.scale, (magnitude, magnitude * 1e-15, magnitude), 1e-9)
    # but a column that is the others' sum up to 1e-15 of its own length is zero
    rows = affine(rotation=rotation, scale=scale)
    for row in rows[:3]:
        row[2] = (row[0] + row[1]) * (1.0 + 1e-15)
    dependent = decompose(column_major(rows))
    assert dependent.kind == DEGENERATE and dependent.scale[2] == 0.0


def test_zero_scale_in_the_fixture_reads_degenerate():
    # tests/fixtures/matrices.cpp "flat": translate(0, 7, 0) * scale(3, 0, 3)
    result = decompose(column_major(affine((0.0, 7.0, 0.0), scale=(3.0, 0.0, 3.0))))
    assert result.summary() == "T=(0, 7, 0) R[xyz]=(0°, 0°, 0°) S=(3, 0, 3) degenerate"


# --- shear -----------------------------------------------------------------------------------

def test_shear_gram_schmidt_x_then_y_then_z():
    shear = (0.5, -0.25, 0.125)
    rotation = euler_rotation("xyz", (10.0, -20.0, 30.0))
    rows = affine((1.0, 2.0, 3.0), rotation, (2.0, 3.0, 4.0), shear)
    result = decompose(column_major(rows))
    assert result.kind == AFFINE
    assert_close(result.shear, shear)
    assert_close(result.scale, (2.0, 3.0, 4.0))
    assert_close(result.rotation, (10.0, -20.0, 30.0), 1e-9)
    # x is the one basis column Gram-Schmidt keeps: R's first column is M's normalised
    x_column = [rows[r][0] / 2.0 for r in range(3)]
    assert_close([result.rotation_matrix[r][0] for r in range(3)], x_column)
    assert result.summary().endswith("shear=(0.5, -0.25, 0.125)")


def test_shear_below_tolerance_is_exactly_zero():
    rotation = euler_rotation("xyz", (10.0, 20.0, 30.0))
    result = decompose(column_major(affine(rotation=rotation, scale=(2.0, 3.0, 4.0),
                                           shear=(1e-13, -1e-14, 3e-15))))
    assert result.shear == (0.0, 0.0, 0.0)
    assert "shear" not in result.summary()
    # well above it, it is kept
    result = decompose(column_major(affine(scale=(2.0, 3.0, 4.0), shear=(1e-6, 0.0, 0.0))))
    assert abs(result.shear[0] - 1e-6) < 1e-15


def test_a_double_shear_below_float32s_tolerance_is_left_out_of_the_summary_only():
    # a double transform built through float32 steps (OpenCV's Affine3d::rotate(Vec3)) keeps
    # shear factors of a few float32 units: the report says so, the summary does not
    result = decompose(column_major(affine(scale=(2.0, 3.0, 4.0), shear=(3e-8, -1.5e-9, 0.0))))
    assert result.shear[0] != 0.0 and "shear" not in result.summary()
    assert "shear=(3e-08, -1.5e-09, 0)" in result.report()
    result = decompose(column_major(affine(scale=(2.0, 3.0, 4.0), shear=(2e-6, 0.0, 0.0))))
    assert result.summary().endswith("shear=(2e-06, 0, 0)")


def test_shear_with_a_mirror_recomposes():
    rows = affine((0.0, 0.0, 0.0), rotation_about("z", 30.0), (1.0, -2.0, 3.0), (0.5, 0.25, -0.5))
    result = decompose(column_major(rows))
    assert result.mirrored
    assert_close(result.scale, (1.0, -2.0, 3.0))
    assert_close(result.rotation, (0.0, 0.0, 30.0), 1e-9)
    assert relative_difference(rows, recomposed_rows(result)) < 1e-12


def test_residual_is_rounding_error_for_an_exact_decomposition():
    rows = affine((1.0, 2.0, 3.0), euler_rotation("xyz", (10.0, 20.0, 30.0)), (2.0, 3.0, 4.0),
                  (0.1, 0.2, 0.3))
    assert decompose(column_major(rows)).residual < 1e-15
