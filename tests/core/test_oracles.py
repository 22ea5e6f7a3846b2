"""scipy.spatial.transform.Rotation and transforms3d as oracles, where they are defined
(away from gimbal lock for angles; by matrix at it).

scipy's quaternions are (x, y, z, w) with either sign; ours are (w, x, y, z) with w >= 0.
transforms3d's affines compose T . R . Z . S (shear applied before zoom); ours is
T . R . H . S, so our shear is Z . S . Z^-1 of theirs."""

import itertools
import warnings

import numpy
import pytest
from scipy.spatial.transform import Rotation
from transforms3d import affines, euler as t3d_euler, taitbryan

from builders import angle_difference, euler_rotation, twin_triple, wrapped_angle
from matrix_decompose import CONVENTIONS, compose, decompose

ORDERS = sorted(CONVENTIONS)
RANDOM_ROTATIONS = Rotation.random(200, random_state=20261212)


def column_major_of(matrix4):
    return numpy.asarray(matrix4, dtype=float).T.reshape(16).tolist()


def embed(rotation3):
    matrix = numpy.eye(4)
    matrix[:3, :3] = rotation3
    return matrix


def is_locked(order, middle_degrees, margin=1e-3):
    poles = (0.0, 180.0) if order[0].lower() == order[2].lower() else (-90.0, 90.0)
    return min(abs(middle_degrees - pole) for pole in poles) < margin


def _scipy_triples(order):
    """(rotation, scipy's as_euler in degrees) for the random rotations away from the poles."""
    for rotation in RANDOM_ROTATIONS:
        expected = rotation.as_euler(order, degrees=True)
        if not is_locked(order, expected[1]):
            yield rotation, expected


def _assert_reads(rotation, order, expected, angles):
    result = decompose(column_major_of(embed(rotation.as_matrix())), order=order, angles=angles)
    for got, want in zip(result.rotation, expected):
        assert angle_difference(got, want) < 1e-9, (order, result.rotation, expected)


@pytest.mark.parametrize("order", ORDERS)
def test_angles_agree_with_scipy_as_euler(order):
    compared = 0
    for rotation, expected in _scipy_triples(order):
        _assert_reads(rotation, order, expected, "classic")
        compared += 1
    assert compared > 150


@pytest.mark.parametrize("order", ORDERS)
def test_smallest_angles_are_scipys_triple_or_its_twin_whichever_sums_less(order):
    compared = 0
    for rotation, classic in _scipy_triples(order):
        twin = twin_triple(order, classic)
        # the twin is the same rotation: scipy says so
        assert numpy.abs(Rotation.from_euler(order, twin, degrees=True).as_matrix()
                         - rotation.as_matrix()).max() < 1e-12
        sums = sum(abs(wrapped_angle(angle)) for angle in classic), sum(abs(a) for a in twin)
        if abs(sums[0] - sums[1]) < 1e-6:
            continue  # a tie (not in random rotations)
        _assert_reads(rotation, order, classic if sums[0] < sums[1] else twin, "smallest")
        compared += 1
    assert compared > 150


def test_a_tie_keeps_the_classic_triple():
    # a half turn about (1, 1, 0) swaps x and y and negates z: Rz(90) . Rx(180), which is
    # (180, 0, 90) in xyz; its twin (0, 180, -90) has the same sum of absolute angles
    matrix = Rotation.from_rotvec(numpy.pi * numpy.array([1.0, 1.0, 0.0]) / numpy.sqrt(2.0))
    assert numpy.abs(matrix.as_matrix() - Rotation.from_euler(
        "xyz", (180.0, 0.0, 90.0), degrees=True).as_matrix()).max() < 1e-15
    result = decompose(column_major_of(embed(matrix.as_matrix())))
    assert all(angle_difference(g, w) < 1e-9 for g, w in zip(result.rotation, (180, 0, 90)))
    assert result.summary() == "T=(0, 0, 0) R[xyz]=(180°, 0°, 90°) S=(1, 1, 1)"


@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize("degrees", [-179.0, -120.0, -91.0, -45.0, 30.0, 90.5, 120.0, 150.0,
                                     180.0])
def test_a_turn_about_one_axis_reads_as_that_one_angle(order, degrees):
    for axis in range(3):
        rotvec = numpy.zeros(3)
        rotvec[axis] = numpy.radians(degrees)
        matrix = Rotation.from_rotvec(rotvec).as_matrix()
        result = decompose(column_major_of(embed(matrix)), order=order)
        letters = order.lower()
        axis_name = "xyz"[axis]
        if axis_name not in letters:
            continue  # the proper Euler's third axis: no single angle names it
        if letters[0] == letters[2] and axis_name == letters[0]:
            expected = (0.0, 0.0, degrees)  # gimbal lock: the first angle pinned to 0
        else:
            expected = tuple(degrees if letter == axis_name else 0.0 for letter in letters)
        assert all(angle_difference(g, w) < 1e-9 for g, w in zip(result.rotation, expected)), \
            (order, axis_name, degrees, result.rotation)


@pytest.mark.parametrize("order", ORDERS)
def test_compose_agrees_with_scipy_from_euler(order):
    angles = RANDOM_ROTATIONS[:50].as_euler(order, degrees=True)
    for triple in angles:
        expected = Rotation.from_euler(order, triple, degrees=True).as_matrix()
        rows = numpy.asarray(compose((0, 0, 0), triple, (1, 1, 1), order)).reshape(4, 4).T
        assert numpy.abs(rows[:3, :3] - expected).max() < 1e-14


@pytest.mark.parametrize("order", ORDERS)
def test_gimbal_lock_matrices_agree_with_scipy_by_matrix(order):
    # scipy warns and pins its own angle at the poles; only the matrix can be compared
    proper = order[0].lower() == order[2].lower()
    for middle in ((0.0, 180.0) if proper else (-90.0, 90.0)):
        target = Rotation.from_euler(order, (33.0, middle, -71.0), degrees=True)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            theirs = Rotation.from_euler(order, target.as_euler(order, degrees=True),
                                         degrees=True).as_matrix()
        result = decompose(column_major_of(embed(target.as_matrix())), order=order)
        ours = Rotation.from_euler(order, result.rotation, degrees=True).as_matrix()
        assert result.gimbal_lock
        assert numpy.abs(ours - target.as_matrix()).max() < 1e-12
        assert numpy.abs(ours - theirs).max() < 1e-9


def test_quaternion_agrees_with_scipy_as_quat():
    for rotation in RANDOM_ROTATIONS:
        x, y, z, w = rotation.as_quat()
        if w < 0:
            x, y, z, w = -x, -y, -z, -w
        result = decompose(column_major_of(embed(rotation.as_matrix())))
        assert numpy.abs(numpy.array(result.quaternion) - (w, x, y, z)).max() < 1e-12
        assert result.quaternion[0] >= 0.0
        rotvec = rotation.as_rotvec(degrees=True)
        axis, angle = result.axis_angle
        assert abs(angle - numpy.linalg.norm(rotvec)) < 1e-9
        assert numpy.abs(numpy.array(axis) * angle - rotvec).max() < 1e-9


def test_scaled_rotation_agrees_with_scipy_from_matrix():
    # scipy's from_matrix refuses negative scale; ours reads it; on positive scale both agree
    for rotation in RANDOM_ROTATIONS[:50]:
        matrix = embed(rotation.as_matrix() @ numpy.diag([2.0, 3.0, 4.0]))
        normalised = matrix[:3, :3] / numpy.array([2.0, 3.0, 4.0])
        expected = Rotation.from_matrix(normalised).as_euler("xyz", degrees=True)
        result = decompose(column_major_of(matrix), angles="classic")
        assert all(angle_difference(g, w) < 1e-9 for g, w in zip(result.rotation, expected))


def _t3d_axes(order):
    # transforms3d names the frame first: 's' static (our lowercase), 'r' rotating (uppercase)
    return ("s" if order.islower() else "r") + order.lower()


@pytest.mark.parametrize("order", ORDERS)
def test_angles_agree_with_transforms3d_mat2euler(order):
    axes = _t3d_axes(order)
    # check the notation mapping itself against our independent builder
    assert numpy.abs(t3d_euler.euler2mat(0.1, 0.2, 0.3, axes)
                     - numpy.array(euler_rotation(order, numpy.degrees([0.1, 0.2, 0.3])))).max() \
        < 1e-14
    compared = 0
    for rotation in RANDOM_ROTATIONS[:100]:
        expected = numpy.degrees(t3d_euler.mat2euler(rotation.as_matrix(), axes))
        if is_locked(order, expected[1]):
            continue
        result = decompose(column_major_of(embed(rotation.as_matrix())), order=order,
                           angles="classic")
        ours = numpy.array(euler_rotation(order, result.rotation))
        assert numpy.abs(ours - rotation.as_matrix()).max() < 1e-12
        if order[0].lower() == order[2].lower() and expected[1] < 0:
            # transforms3d leaves odd proper-Euler middles negative; R_i(c) R_j(-b) R_i(a) is
            # R_i(c + 180) R_j(b) R_i(a + 180), our canonical [0, 180] form
            expected = (expected[0] + 180.0, -expected[1], expected[2] + 180.0)
        assert all(angle_difference(g, w) < 1e-8 for g, w in zip(result.rotation, expected))
        compared += 1
    assert compared > 80


def test_taitbryan_is_our_extrinsic_zyx():
    # transforms3d.taitbryan.euler2mat(z, y, x) returns X . Y . Z (its reduce over the reversed
    # list): about z first, then y, then x, fixed axes -- our "zyx" with angles (z, y, x)
    assert numpy.abs(taitbryan.euler2mat(0.3, 0.2, 0.1)
                     - numpy.array(euler_rotation("zyx", numpy.degrees([0.3, 0.2, 0.1])))).max() \
        < 1e-15
    for rotation in RANDOM_ROTATIONS[:100]:
        expected = numpy.degrees(taitbryan.mat2euler(rotation.as_matrix()))
        result = decompose(column_major_of(embed(rotation.as_matrix())), order="zyx",
                           angles="classic")
        assert all(angle_difference(g, w) < 1e-9 for g, w in zip(result.rotation, expected))


@pytest.mark.parametrize("zooms", [(2.0, 3.0, 4.0), (0.5, 7.0, 1.25), (1e-3, 1.0, 1e3)])
def test_parts_agree_with_transforms3d_decompose44(zooms):
    generator = numpy.random.default_rng(5)
    for rotation in RANDOM_ROTATIONS[:40]:
        translation = generator.uniform(-50, 50, 3)
        their_shears = generator.uniform(-0.5, 0.5, 3)
        matrix = affines.compose(translation, rotation.as_matrix(), zooms, their_shears)
        t, r, z, s = affines.decompose44(matrix)
        result = decompose(column_major_of(matrix))
        assert numpy.abs(numpy.array(result.translation) - t).max() == 0.0
        assert numpy.abs(numpy.array(result.scale) - z).max() < 1e-12 * max(zooms)
        assert numpy.abs(numpy.array(result.rotation_matrix) - r).max() < 1e-9
        z_x, z_y, z_z = z
        converted = (s[0] * z_x / z_y, s[1] * z_x / z_z, s[2] * z_y / z_z)
        assert numpy.abs(numpy.array(result.shear) - converted).max() < 1e-9


def test_transforms3d_decompose44_ignores_the_bottom_row_we_do_not():
    matrix = numpy.eye(4)
    matrix[3] = (0.0, 0.0, -1.0, 5.0)
    affines.decompose44(matrix)  # transforms3d returns parts regardless
    assert decompose(column_major_of(matrix)).kind == "projective"


@pytest.mark.parametrize("signs", list(itertools.product((1.0, -1.0), repeat=3)))
def test_mirror_agrees_with_transforms3d_up_to_the_axis_chosen(signs):
    rotation = RANDOM_ROTATIONS[7].as_matrix()
    matrix = affines.compose((1, 2, 3), rotation, numpy.array(signs) * (2.0, 3.0, 4.0))
    _, _, zooms, _ = affines.decompose44(matrix)
    result = decompose(column_major_of(matrix))
    assert numpy.abs(numpy.abs(result.scale) - numpy.abs(zooms)).max() < 1e-12
    assert (numpy.prod(result.scale) < 0) == (numpy.prod(zooms) < 0) == result.mirrored
