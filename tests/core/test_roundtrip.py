"""Issue 2 item 7: hypothesis round trips over T, R (all 24 orders, exact poles and angles
within 1e-9 of them), S (negative, zero, 1e-6, 1e6) and shear.

Matrices are built by builders.affine from the drawn parts, not by our compose, so
compose(decompose(M)) == M checks decompose against an independent construction."""

import math
import os

from hypothesis import given, seed, settings
from hypothesis import strategies as st

from builders import affine, angle_difference, column_major, euler_rotation, relative_difference, \
    rows_from_column_major, smallest_triples
from matrix_decompose import CONVENTIONS, compose, decompose

ORDERS = sorted(CONVENTIONS)
# Every run draws the same examples (derandomized: the seed is fixed by each test's own
# code), so a failure repeats; MATRIX_TEST_SEED=N draws others from seed N, and a failure
# then names N in the run's header (tests/core/conftest.py) beside hypothesis's falsifying
# example.
EXPLORE_SEED = os.environ.get("MATRIX_TEST_SEED")
SETTINGS = settings(max_examples=600, deadline=None, derandomize=EXPLORE_SEED is None,
                    print_blob=True)


def seeded(test):
    """``test`` drawn from MATRIX_TEST_SEED when it is set (the run's header names it)."""
    return test if EXPLORE_SEED is None else seed(int(EXPLORE_SEED))(test)


outer_angle = st.floats(-180.0, 180.0)
translation = st.tuples(*[st.one_of(st.floats(-1e3, 1e3), st.sampled_from([0.0, 1e6, -1e6]))] * 3)
magnitude = st.one_of(st.floats(0.1, 10.0), st.sampled_from([1.0, 1e-6, 1e6]))
nonzero_scale = st.builds(lambda m, negative: -m if negative else m, magnitude, st.booleans())
any_scale = st.one_of(nonzero_scale, st.just(0.0))
shear = st.one_of(st.just((0.0, 0.0, 0.0)), st.tuples(*[st.floats(-1.0, 1.0)] * 3))


@st.composite
def order_and_angles(draw, near_pole=None):
    order = draw(st.sampled_from(ORDERS))
    proper = order[0].lower() == order[2].lower()
    poles = (0.0, 180.0) if proper else (-90.0, 90.0)
    choice = draw(st.sampled_from(["free", "pole", "near"])) if near_pole is None else near_pole
    if choice == "free":
        middle = draw(st.floats(0.0, 180.0) if proper else st.floats(-90.0, 90.0))
    else:
        pole = draw(st.sampled_from(poles))
        offset = 0.0 if choice == "pole" else draw(
            st.one_of(st.sampled_from([1e-9, 1e-12, 1e-15]), st.floats(1e-15, 1e-9)))
        middle = pole - offset if pole > 0 else pole + offset
    return order, (draw(outer_angle), middle, draw(outer_angle))


def linear_part(rows):
    return [row[:3] for row in rows[:3]]


def recomposed(result):
    return rows_from_column_major(compose(result.translation, result.rotation, result.scale,
                                          result.order, result.shear))


@seeded
@SETTINGS
@given(translation, order_and_angles(), st.tuples(any_scale, any_scale, any_scale), shear)
def test_compose_of_decompose_is_the_matrix(translation, order_angles, scale, shear):
    order, angles = order_angles
    rows = affine(translation, euler_rotation(order, angles), scale, shear)
    result = decompose(column_major(rows), order=order)
    rebuilt = recomposed(result)
    assert [row[3] for row in rebuilt[:3]] == list(translation)
    if any(scale):
        # the linear part on its own, so a large translation cannot hide an error
        assert relative_difference(linear_part(rows), linear_part(rebuilt)) <= 1e-12
    else:
        assert max(abs(v) for row in linear_part(rebuilt) for v in row) == 0.0
    assert result.residual <= 1e-12
    assert all(not math.isnan(v) for v in result.rotation + result.scale + result.shear)


@seeded
@SETTINGS
@given(order_and_angles())
def test_rotation_is_exact_at_and_near_the_poles_for_every_order(order_angles):
    order, angles = order_angles
    expected = euler_rotation(order, angles)
    result = decompose(column_major(affine(rotation=expected)), order=order)
    rebuilt = euler_rotation(order, result.rotation)
    assert max(abs(a - b) for ra, rb in zip(rebuilt, expected) for a, b in zip(ra, rb)) < 1e-12
    assert all(-180.0 < angle <= 180.0 for angle in result.rotation), result.rotation
    if result.gimbal_lock:
        assert result.rotation[0] == 0.0
    classic = decompose(column_major(affine(rotation=expected)), order=order, angles="classic")
    rebuilt = euler_rotation(order, classic.rotation)
    assert max(abs(a - b) for ra, rb in zip(rebuilt, expected) for a, b in zip(ra, rb)) < 1e-12
    proper = order[0].lower() == order[2].lower()
    low, high = (0.0, 180.0) if proper else (-90.0, 90.0)
    assert low <= classic.rotation[1] <= high
    assert -180.0 < classic.rotation[0] <= 180.0 and -180.0 < classic.rotation[2] <= 180.0
    if classic.gimbal_lock:
        assert classic.rotation == result.rotation


@seeded
@SETTINGS
@given(translation, order_and_angles(near_pole="free"),
       st.tuples(*[st.floats(1e-3, 1e3)] * 3), shear)
def test_decompose_of_compose_gives_the_parts_back(translation, order_angles, scale, shear):
    # unique where the scale is positive and the middle angle is off its poles
    order, angles = order_angles
    proper = order[0].lower() == order[2].lower()
    poles = (0.0, 180.0) if proper else (-90.0, 90.0)
    if min(abs(angles[1] - pole) for pole in poles) < 1e-3:
        return
    flat = compose(translation, angles, scale, order, shear)
    built = affine(translation, euler_rotation(order, angles), scale, shear)
    assert relative_difference(built, rows_from_column_major(flat)) <= 1e-14
    result = decompose(flat, order=order)
    assert result.kind == "affine" and not result.mirrored and not result.gimbal_lock
    assert result.translation == tuple(float(t) for t in translation)
    for got, want in zip(result.scale, scale):
        assert abs(got - want) <= 1e-12 * want
    for got, want in zip(result.shear, shear):
        assert abs(got - want) <= 1e-9
    # the given angles, or their twin where its sum of absolute angles is smaller
    assert any(all(angle_difference(got, want) <= 1e-6 for got, want in zip(result.rotation,
                                                                           triple))
               for triple in smallest_triples(order, angles)), (result.rotation, angles)


@seeded
@SETTINGS
@given(order_and_angles(near_pole="free"), st.tuples(*[nonzero_scale] * 3))
def test_signed_scale_magnitudes_and_the_mirror_come_back(order_angles, scale):
    order, angles = order_angles
    result = decompose(column_major(affine(rotation=euler_rotation(order, angles), scale=scale)),
                       order=order)
    # 1e-6 beside 1e6 is a ratio of 1e-12: still a real scale in float64
    assert result.kind == "affine"
    for got, want in zip(result.scale, scale):
        assert abs(abs(got) - abs(want)) <= 1e-12 * abs(want)
    negatives = sum(s < 0 for s in scale)
    assert result.mirrored == (negatives % 2 == 1)
    assert sum(s < 0 for s in result.scale) == (negatives % 2)
