"""Published test vectors (/work/shared/TEST-VECTORS.md items 1-10), each with its source.

Every expectation is re-derived in our conventions: M = T . R . H . S on column vectors,
Euler angles in scipy's notation and canonical ranges, quaternions (w, x, y, z), w >= 0.
Item 10 (glm issue #1422) is test_projective.py::test_glm_issue_1422_...; item 11 is the
rest of test_projective.py."""

import itertools
import math

import numpy
import pytest
from transforms3d import taitbryan

from builders import affine, angle_difference, column_major, euler_rotation, matmul, \
    max_difference, relative_difference, rotation_about, rows_from_column_major
from matrix_decompose import CONVENTIONS, PROPER_EULER, TAIT_BRYAN, compose, decompose


def their_shear_to_ours(zooms, shears):
    """transforms3d composes T.R.Z.H; ours is T.R.H'.S with S = Z, so H' = Z.H.Z^-1."""
    z_x, z_y, z_z = zooms
    xy, xz, yz = shears
    return (z_x * xy / z_y, z_x * xz / z_z, z_y * yz / z_z)


def transforms3d_order(translation, rotation, zooms, shears):
    """T.R.Z.H exactly as transforms3d.affines.compose builds it (rows)."""
    upper = [[1.0, shears[0], shears[1]], [0.0, 1.0, shears[2]], [0.0, 0.0, 1.0]]
    diagonal = [[zooms[0], 0, 0], [0, zooms[1], 0], [0, 0, zooms[2]]]
    linear = matmul(rotation, matmul(diagonal, upper))
    return [linear[r] + [float(translation[r])] for r in range(3)] + [[0.0, 0.0, 0.0, 1.0]]


def assert_parts(result, translation, rotation, scale, shear, tolerance=1e-12):
    assert result.kind == "affine"
    assert max(abs(a - b) for a, b in zip(result.translation, translation)) <= tolerance
    assert max(abs(a - b) for a, b in zip(result.scale, scale)) <= tolerance * max(map(abs, scale))
    assert max(abs(a - b) for a, b in zip(result.shear, shear)) <= 1e-9
    assert max(angle_difference(a, b) for a, b in zip(result.rotation, rotation)) <= 1e-9


def test_transforms3d_affines_docstring_example():
    # transforms3d/affines.py, compose/decompose44 docstrings: T = [20, 30, 40],
    # R = [[0, -1, 0], [1, 0, 0], [0, 0, 1]], Z = [2, 3, 4], S = [0.2, 0.1, 0.3]
    rotation = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    theirs = transforms3d_order((20, 30, 40), rotation, (2.0, 3.0, 4.0), (0.2, 0.1, 0.3))
    ours = their_shear_to_ours((2.0, 3.0, 4.0), (0.2, 0.1, 0.3))
    assert max_difference(theirs, affine((20, 30, 40), rotation, (2, 3, 4), ours)) < 1e-15
    # the docstring's printed A without shear: [[0, -3, 0, 20], [2, 0, 0, 30], [0, 0, 4, 40]]
    assert affine((20, 30, 40), rotation, (2, 3, 4))[:3] == [[0, -3, 0, 20], [2, 0, 0, 30],
                                                             [0, 0, 4, 40]]
    result = decompose(column_major(theirs))
    assert_parts(result, (20, 30, 40), (0.0, 0.0, 90.0), (2.0, 3.0, 4.0), ours)
    assert max_difference([list(r) for r in result.rotation_matrix], rotation) < 1e-15


def test_transforms3d_test_de_compose():
    # transforms3d/tests/test_affines.py::test_de_compose: translations permutations of
    # (10, 20, 30), rotations taitbryan.euler2mat(*perm) of (0.2, 0.3, 0.4) rad, zooms
    # permutations of (1.1, 1.9, 2.3), shears permutations of (0.01, 0.04, 0.09)
    count = 0
    for translation in itertools.permutations((10, 20, 30)):
        for angles in itertools.permutations((0.2, 0.3, 0.4)):
            # taitbryan.euler2mat(z, y, x) is X.Y.Z: our extrinsic "zyx" with (z, y, x)
            degrees = [math.degrees(a) for a in angles]
            rotation = euler_rotation("zyx", degrees)
            assert numpy.abs(taitbryan.euler2mat(*angles) - numpy.array(rotation)).max() < 1e-15
            for zooms in itertools.permutations((1.1, 1.9, 2.3)):
                for shears in itertools.permutations((0.01, 0.04, 0.09)):
                    rows = transforms3d_order(translation, rotation, zooms, shears)
                    result = decompose(column_major(rows), order="zyx")
                    assert_parts(result, translation, degrees, zooms,
                                 their_shear_to_ours(zooms, shears))
                    count += 1
    assert count == 6 ** 4


@pytest.mark.parametrize("order", sorted(CONVENTIONS))
def test_transforms3d_samples_quarter_turn_triples(order):
    # transforms3d/tests/samples.py + test_euler.py: all triples from {-pi, -pi/2, 0, pi/2}
    # in all 24 conventions, by matrix round trip (this includes gimbal lock)
    values = (-180.0, -90.0, 0.0, 90.0)
    for angles in itertools.product(values, repeat=3):
        expected = euler_rotation(order, angles)
        result = decompose(column_major(affine(rotation=expected)), order=order)
        assert max_difference(euler_rotation(order, result.rotation), expected) < 1e-12
        if result.gimbal_lock:
            assert result.rotation[0] == 0.0


def test_scipy_from_matrix_calculation():
    # scipy/spatial/transform/tests/test_rotation.py::test_from_matrix_calculation:
    # this matrix -> quaternion (x, y, z, w) = (1, 1, 6, 1) / sqrt(39); ours (w, x, y, z)
    matrix = [[-0.8974359, -0.2564103, 0.3589744],
              [0.3589744, -0.8974359, 0.2564103],
              [0.2564103, 0.3589744, 0.8974359]]
    rows = [matrix[r] + [0.0] for r in range(3)] + [[0.0, 0.0, 0.0, 1.0]]
    result = decompose(column_major(rows))
    expected = [v / math.sqrt(39.0) for v in (1.0, 1.0, 1.0, 6.0)]
    assert max(abs(a - b) for a, b in zip(result.quaternion, expected)) < 1e-6
    assert max(abs(s - 1.0) for s in result.scale) < 1e-6  # given to 7 digits


def test_scipy_from_euler_intrinsic_rotation_312():
    # scipy test_rotation.py::test_from_euler_intrinsic_rotation_312: intrinsic ZXY
    # (30, 60, 45) degrees -> this matrix (7 digits)
    expected = [[0.3061862, -0.25, 0.9185587],
                [0.8838835, 0.4330127, -0.1767767],
                [-0.3535534, 0.8660254, 0.3535534]]
    composed = rows_from_column_major(compose((0, 0, 0), (30, 60, 45), (1, 1, 1), "ZXY"))
    assert max_difference([row[:3] for row in composed[:3]], expected) < 1e-7
    rows = [expected[r] + [0.0] for r in range(3)] + [[0.0, 0.0, 0.0, 1.0]]
    result = decompose(column_major(rows), order="ZXY")
    assert max(angle_difference(a, b) for a, b in zip(result.rotation, (30, 60, 45))) < 1e-5


@pytest.mark.parametrize("angles", [(45, 90, 35), (35, -90, 20), (35, 90, 25), (25, -90, 15)])
@pytest.mark.parametrize("order", TAIT_BRYAN)
def test_scipy_as_euler_degenerate_tait_bryan(order, angles):
    # scipy test_rotation.py::test_as_euler_degenerate_*: matrix equality, atol 1e-12
    expected = euler_rotation(order, angles)
    result = decompose(column_major(affine(rotation=expected)), order=order)
    assert result.gimbal_lock and result.rotation[0] == 0.0
    assert abs(result.rotation[1] - angles[1]) < 1e-9
    assert max_difference(euler_rotation(order, result.rotation), expected) < 1e-12


@pytest.mark.parametrize("angles", [(15, 0, 60), (35, 0, 75), (60, 180, 35), (15, -180, 25)])
@pytest.mark.parametrize("order", PROPER_EULER)
def test_scipy_as_euler_degenerate_proper_euler(order, angles):
    # scipy test_rotation.py::test_as_euler_degenerate_*; -180 reads as 180 (canonical [0, 180])
    expected = euler_rotation(order, angles)
    result = decompose(column_major(affine(rotation=expected)), order=order)
    assert result.gimbal_lock and result.rotation[0] == 0.0
    assert abs(result.rotation[1] - abs(angles[1])) < 1e-9
    assert max_difference(euler_rotation(order, result.rotation), expected) < 1e-12


def _dotnet_yaw_pitch_roll(yaw, pitch, roll):
    # System.Numerics CreateFromYawPitchRoll: roll about Z, then pitch about X, then yaw about
    # Y, in the rotating frame; on column vectors R = Ry(yaw) . Rx(pitch) . Rz(roll), which is
    # our intrinsic "YXZ" (yaw, pitch, roll).  Its row-vector Matrix4x4 stored row by row is
    # the memory image of our column-major M.
    return matmul(rotation_about("y", yaw), matmul(rotation_about("x", pitch),
                                                   rotation_about("z", roll)))


def test_dotnet_decompose_test01_yaw_pitch_roll_sweep():
    # .NET src/libraries/System.Numerics.Vectors/tests/Matrix4x4Tests.cs, DecomposeTest01:
    # yaw/pitch/roll from -720 to 720 degrees in 35 degree steps, T = (10, 20, 30),
    # S = (2, 3, 4); they compare quaternions, we compare the rotation by matrix
    steps = range(-720, 721, 35)
    for yaw, pitch, roll in itertools.product(steps, repeat=3):
        rotation = _dotnet_yaw_pitch_roll(yaw, pitch, roll)
        result = decompose(column_major(affine((10, 20, 30), rotation, (2, 3, 4))), order="YXZ")
        assert result.translation == (10.0, 20.0, 30.0)
        assert max(abs(a - b) for a, b in zip(result.scale, (2, 3, 4))) < 1e-12
        assert max_difference(euler_rotation("YXZ", result.rotation), rotation) < 1e-12


@pytest.mark.parametrize("scale", list(itertools.permutations((1.0, 2.0, 3.0)))
                         + [(-2.0, 1.0, 1.0), (1e-4, 2e-4, 3e-4), (3e-4, 2e-4, 1e-4),
                            (1.0, 2e-4, 3e-4)])
def test_dotnet_decompose_test02_scales(scale):
    # Matrix4x4Tests.cs DecomposeTest02 (scale permutations of (1, 2, 3), (-2, 1, 1), small
    # scales 1e-4...3e-4) and DecomposeTest03's (1, 2e-4, 3e-4) -> identity rotation.
    # They compare |scale|; we also want the sign where it is and no rotation.
    result = decompose(column_major(affine((10, 20, 30), None, scale)))
    assert result.kind == "affine"
    assert max(abs(a - b) for a, b in zip(result.scale, scale)) <= 1e-12 * max(scale)
    assert max(abs(a) for a in result.rotation) < 1e-9
    assert result.mirrored == (scale[0] < 0)


@pytest.mark.parametrize("scale", [s for s in itertools.product((0.0, 1.0), repeat=3)
                                   if 0.0 in s])
def test_dotnet_decompose_zero_scale_combinations(scale):
    # Matrix4x4Tests.cs: zero-scale combinations (they compare |scale| only)
    rotation = _dotnet_yaw_pitch_roll(10, 20, 30)
    result = decompose(column_major(affine((10, 20, 30), rotation, scale)))
    assert result.kind == "degenerate"
    assert [abs(s) for s in result.scale] == list(scale)
    rebuilt = rows_from_column_major(compose(result.translation, result.rotation, result.scale))
    assert max_difference(rebuilt, affine((10, 20, 30), rotation, scale)) < 1e-12
    if sum(scale) == 2.0:  # two axes fix the whole rotation
        assert max_difference([list(r) for r in result.rotation_matrix], rotation) < 1e-12


# every sign combination of +-1 (Matrix4x4Tests.cs): (expected S, expected R as an axis turn)
SIGN_CASES = {
    (1, 1, 1): ((1, 1, 1), None), (-1, -1, 1): ((1, 1, 1), "z"),
    (-1, 1, -1): ((1, 1, 1), "y"), (1, -1, -1): ((1, 1, 1), "x"),
    (-1, 1, 1): ((-1, 1, 1), None), (1, -1, 1): ((1, -1, 1), None),
    (1, 1, -1): ((1, 1, -1), None),
    (-1, -1, -1): ((-1, 1, 1), "x"),  # every axis leaves 180 degrees: ties go to X
}


@pytest.mark.parametrize("signs", sorted(SIGN_CASES))
def test_dotnet_every_sign_combination(signs):
    expected_scale, turn = SIGN_CASES[signs]
    result = decompose(column_major(affine(scale=signs)))
    assert list(result.scale) == [float(s) for s in expected_scale]
    expected_rotation = rotation_about(turn, 180.0) if turn else affine()[:3]
    expected_rotation = [row[:3] for row in expected_rotation]
    assert max_difference([list(r) for r in result.rotation_matrix], expected_rotation) < 1e-15
    assert result.mirrored == (signs[0] * signs[1] * signs[2] < 0)


def _three_quaternion_from_euler_xyz(x, y, z):
    # three.js Euler default order 'XYZ' is intrinsic: R = Rx . Ry . Rz (our "XYZ")
    return euler_rotation("XYZ", [math.degrees(v) for v in (x, y, z)])


def _matrix_from_quaternion(x, y, z, w):
    # three.js's fourth quaternion has norm 0.99999999 (printed digits); normalise it, else
    # the matrix is not a rotation and its scale is not the one the test names
    norm = math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / norm, y / norm, z / norm, w / norm
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


def test_threejs_compose_decompose():
    # three.js test/unit/src/math/Matrix4.tests.js, "compose/decompose": 9 translations x
    # 9 scales x 4 quaternions, checked by recomposition
    translations = [(0, 0, 0), (3, 0, 0), (0, 4, 0), (0, 0, 5), (-6, 0, 0), (0, -7, 0),
                    (0, 0, -8), (-2, 5, -9), (-2, -5, -9)]
    scales = [(1, 1, 1), (2, 2, 2), (1, -1, 1), (-1, 1, 1), (1, 1, -1), (2, -2, 1), (-1, 2, -2),
              (-1, -1, -1), (-2, -2, -2)]
    rotations = [affine()[:3], _three_quaternion_from_euler_xyz(1, 1, 0),
                 _three_quaternion_from_euler_xyz(1, -1, 1),
                 _matrix_from_quaternion(0, 0.9238795292366128, 0, 0.38268342717215614)]
    rotations = [[row[:3] for row in rotation] for rotation in rotations]
    for translation, scale, rotation in itertools.product(translations, scales, rotations):
        rows = affine(translation, rotation, scale)
        result = decompose(column_major(rows))
        rebuilt = rows_from_column_major(compose(result.translation, result.rotation,
                                                 result.scale))
        assert relative_difference(rows, rebuilt) < 1e-15
        assert [abs(s) for s in result.scale] == pytest.approx([abs(s) for s in scale], 1e-15)
        assert result.mirrored == (scale[0] * scale[1] * scale[2] < 0)


def test_threejs_quaternion_reads_back():
    # the fourth three.js quaternion (x, y, z, w) = (0, 0.92388, 0, 0.38268): 135 deg about y
    rotation = _matrix_from_quaternion(0, 0.9238795292366128, 0, 0.38268342717215614)
    result = decompose(column_major(affine(rotation=rotation)))
    norm = math.hypot(0.9238795292366128, 0.38268342717215614)
    assert result.quaternion == pytest.approx((0.38268342717215614 / norm, 0,
                                               0.9238795292366128 / norm, 0), abs=1e-15)
    axis, angle = result.axis_angle
    assert angle == pytest.approx(135.0, abs=1e-6) and axis == pytest.approx((0, 1, 0))


def test_glm_gtx_matrix_decompose():
    # glm test/gtx/gtx_matrix_decompose.cpp: translate(scale(I, 2), 2) -> T = (4, 4, 4),
    # S = (2, 2, 2); glm::translate(m, v) is m . T(v)
    rows = matmul(affine(scale=(2.0, 2.0, 2.0)), affine((2.0, 2.0, 2.0)))
    result = decompose(column_major(rows))
    assert result.summary() == "T=(4, 4, 4) R[xyz]=(0°, 0°, 0°) S=(2, 2, 2)"
