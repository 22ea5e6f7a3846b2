"""Issue 22: the tests that mutation survivors named as missing.

Each one fails when the code point it names is mutated (the commit that added it says which
mutations were tried).  Expected values come from constructions written here (cosines and
sines, glm's formulas in numpy float32) or from scipy, never from the code's own output.
"""

import math
import os

import numpy
import pytest
from scipy.spatial.transform import Rotation

import matrix_install as install
from debugger_common import catalog, commands, registrations
from matrix_decompose.decomposition import decompose
from matrix_decompose.planar import decompose_planar
from matrix_decompose.quaternion import ROTATION, read_quaternion


def _float32(value):
    return float(numpy.float32(value))


def _angles_close(found, expected, tolerance):
    return all(abs((a - b + 180.0) % 360.0 - 180.0) <= tolerance
               for a, b in zip(found, expected))


# -- quaternions ---------------------------------------------------------------------------

def test_a_float32_quaternion_of_norm_one_plus_5e_6_is_flagged():
    half = math.radians(15.0)
    stored = [_float32(component * (1.0 + 5e-6))
              for component in (math.cos(half), 0.0, 0.0, math.sin(half))]
    length = float(numpy.linalg.norm(numpy.array(stored, dtype=numpy.float64)))
    assert abs(length - 1.0) > 4e-6  # float32 keeps the excess: 40 units of its rounding
    found = read_quaternion(stored, dtype="float32")
    assert not found.is_unit and "norm=" in found.summary(), found.summary()
    assert _angles_close(found.rotation, (0.0, 0.0, 30.0), 1e-4)  # still read, normalised
    # the same turn stored as a unit float32 quaternion is clean
    unit = read_quaternion([_float32(math.cos(half)), 0.0, 0.0, _float32(math.sin(half))],
                           dtype="float32")
    assert unit.is_unit and "norm" not in unit.summary(), unit.summary()


def test_a_flagged_norm_never_reads_as_1():
    """1 + 2e-6 is 34 units of float32 rounding from 1: flagged, and its digits say so."""
    stored = [_float32(1.0 + 2e-6), 0.0, 0.0, 0.0]
    found = read_quaternion(stored, dtype="float32")
    flag = [word for word in found.summary().split() if word.startswith("norm=")]
    assert len(flag) == 1 and float(flag[0][5:]) == stored[0], found.summary()
    assert "norm:        %r (not unit" % stored[0] in found.report(), found.report()


def test_a_quaternion_of_1e308_components_does_not_overflow():
    found = read_quaternion((1e308, 1e308, 0.0, 0.0))
    # scipy: the same direction, (x, y, z, w) = (1, 0, 0, 1), is 90 degrees about x
    expected = Rotation.from_quat([1.0, 0.0, 0.0, 1.0]).as_euler("xyz", degrees=True)
    assert found.kind == ROTATION
    assert _angles_close(found.rotation, expected, 1e-9), found.rotation
    assert found.norm == pytest.approx(math.hypot(1e308, 1e308), rel=1e-15)
    assert math.isfinite(found.norm)
    assert found.quaternion == pytest.approx((math.sqrt(0.5), math.sqrt(0.5), 0.0, 0.0),
                                             abs=1e-15)


# -- 2D transforms -------------------------------------------------------------------------

def _planar_values(theta_degrees, shear, scale):
    """m00, m10, m01, m11, m02, m12 of R(theta) . [[1, h], [0, 1]] . diag(sx, sy)."""
    theta = math.radians(theta_degrees)
    rotation = numpy.array([[math.cos(theta), -math.sin(theta)],
                            [math.sin(theta), math.cos(theta)]])
    matrix = rotation @ numpy.array([[1.0, shear], [0.0, 1.0]]) @ numpy.diag(scale)
    return [matrix[0, 0], matrix[1, 0], matrix[0, 1], matrix[1, 1], 0.0, 0.0]


def _rebuilt(found):
    (theta,), (sx, sy), (shear,) = found.rotation, found.scale, found.shear
    return _planar_values(theta, shear, (sx, sy))


@pytest.mark.parametrize("values, theta, scale", [
    # x and y swapped: x goes to +y.  Both (90, (1, -1)) and (-90, (-1, 1)) rebuild it: a tie
    ([0.0, 1.0, 1.0, 0.0, 0.0, 0.0], -90.0, (-1.0, 1.0)),
    # x goes to -y, y to -x
    ([0.0, -1.0, -1.0, 0.0, 0.0, 0.0], 90.0, (-1.0, 1.0)),
])
def test_a_2d_mirror_at_the_tie_puts_its_minus_on_x_as_3d_does(values, theta, scale):
    """At +-90 degrees both places for the minus leave the same turn; the tie goes to x, the
    first axis, as the 3D decomposition of the same transform (about z) reads it."""
    found = decompose_planar(values)
    assert found.mirrored and found.rotation == (theta,) and found.scale == scale
    assert numpy.allclose(_rebuilt(found), values, atol=1e-15)
    m00, m10, m01, m11 = values[:4]
    spatial = decompose([m00, m10, 0, 0, m01, m11, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])
    assert spatial.rotation[2] == pytest.approx(theta) and spatial.scale[:2] == scale


@pytest.mark.parametrize("theta", [-179.0, -135.0, -91.0, -45.0, 0.0, 30.0, 89.0, 150.0, 180.0])
def test_a_2d_mirror_reads_the_smaller_turn(theta):
    values = _planar_values(theta, 0.25, (2.0, -3.0))  # the minus on y, as built
    found = decompose_planar(values)
    assert found.mirrored and abs(found.rotation[0]) <= 90.0 + 1e-9, found
    assert numpy.allclose(_rebuilt(found), values, atol=1e-12)
    # the minus stays on y where the built turn is already the smaller one
    if abs(theta) < 90.0:
        assert found.scale == pytest.approx((2.0, -3.0)) and found.rotation[0] == \
            pytest.approx(theta)
    else:
        assert found.scale == pytest.approx((-2.0, 3.0))


@pytest.mark.parametrize("scale", [(3.0, 0.05), (0.05, 3.0)])
@pytest.mark.parametrize("factor", [1.0, 1e-3, 1e-6, 1e-9, 1e-12])
def test_2d_parts_are_scale_invariant_down_to_1e_12(factor, scale):
    """A shrunk transform reads the same turn and shear and a shrunk scale: the tolerances
    are relative (a scale of 5e-14, below float64's 1e-13, is not zero beside 3e-12)."""
    shrunk = (scale[0] * factor, scale[1] * factor)
    found = decompose_planar(_planar_values(40.0, 0.3, shrunk))
    assert found.kind == "affine" and not found.mirrored, found
    assert found.rotation[0] == pytest.approx(40.0, abs=1e-9)
    assert found.shear[0] == pytest.approx(0.3, rel=1e-9)
    assert found.scale == pytest.approx(shrunk, rel=1e-12)


# -- projections and angles -------------------------------------------------------------------

def test_a_float32_projection_with_far_over_near_4e6_reads_a_finite_far():
    """glm::perspective's formulas in float32, near 0.1, far 4e5: A = -(f + n) / (f - n) is
    -1 - 5e-7, eight units of float32 rounding from the infinite limit -1: a finite far."""
    near, far = numpy.float32(0.1), numpy.float32(4e5)
    focal = numpy.float32(1.0 / math.tan(math.radians(30.0)))
    matrix = numpy.zeros((4, 4), numpy.float32)
    matrix[0, 0], matrix[1, 1] = focal / numpy.float32(1.5), focal
    matrix[2, 2] = -(far + near) / (far - near)
    matrix[2, 3] = -(numpy.float32(2.0) * far * near) / (far - near)
    matrix[3, 2] = -1.0
    assert -1.0 - float(matrix[2, 2]) > 4 * 2.0 ** -24
    found = decompose(matrix.T.reshape(16).tolist(), dtype="float32")
    params = found.projection
    assert params["type"] == "perspective" and not params["infinite_far"], params
    # A's float32 rounding (half a unit of 2 ** -23 beside A + 1 = -4.8e-7) moves far by 13%
    assert math.isfinite(params["far"]) and abs(params["far"] - 4e5) <= 0.15 * 4e5, params
    assert "inf" not in found.summary() and "far=" in found.summary(), found.summary()


def _turn_about(axis, degrees):
    """Column-major 4x4 of a turn about x (0) or z (2), from its cosine and sine."""
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if axis == 0:
        return [1, 0, 0, 0, 0, c, s, 0, 0, -s, c, 0, 0, 0, 0, 1]
    return [c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]


@pytest.mark.parametrize("axis, expected", [
    (2, "T=(0, 0, 0) R[xyz]=(0°, 0°, 180°) S=(1, 1, 1)"),
    (0, "T=(0, 0, 0) R[xyz]=(180°, 0°, 0°) S=(1, 1, 1)")])
def test_a_turn_of_minus_179_9999999_prints_180(axis, expected):
    found = decompose(_turn_about(axis, -179.9999999))
    assert found.rotation[axis] < -179.99  # the reading keeps the sign; six digits round it
    assert found.summary() == expected


# -- install, trust, the registrations file ----------------------------------------------------

def test_a_pre_existing_empty_init_file_survives_install_then_uninstall(tmp_path, monkeypatch,
                                                                        capsys):
    monkeypatch.setenv("HOME", str(tmp_path))
    init = tmp_path / ".gdbinit"
    init.write_bytes(b"")
    assert install.main(["install", "--gdb"]) == 0
    assert install.gdb_line() in init.read_text().splitlines()
    assert install.main(["uninstall", "--gdb"]) == 0
    capsys.readouterr()
    assert init.exists() and init.read_bytes() == b""


@pytest.fixture
def no_registrations(monkeypatch):
    monkeypatch.delenv(registrations.REGISTRATIONS_ENV, raising=False)
    catalog.clear_user_types()
    yield
    catalog.clear_user_types()


@pytest.mark.parametrize("error", [OSError("permission denied"), RuntimeError()])
def test_a_trust_check_that_raises_refuses_the_file(tmp_path, monkeypatch, no_registrations,
                                                    error):
    (tmp_path / ".matrix-types").write_text("register ^Refused$\n")
    monkeypatch.chdir(tmp_path)

    def broken(directory):
        raise error

    count, errors = registrations.load_registrations(trusted=broken)
    assert count == 0 and catalog.user_types() == [] and catalog.classify("Refused") is None
    assert len(errors) == 1 and ": not loaded: " in errors[0], errors


def test_a_registrations_file_of_exactly_the_size_limit_is_read(tmp_path, no_registrations):
    limit = registrations.REGISTRATIONS_MAX_BYTES
    assert limit == 1 << 20  # 1 MiB, as the docs say
    line = b"register ^AtTheLimit$\n"
    path = tmp_path / "types"
    path.write_bytes(line + b"#" * (limit - len(line)))
    assert os.path.getsize(str(path)) == limit
    assert registrations.load_registrations(str(path)) == (1, [])
    assert catalog.classify("AtTheLimit").family == "user"
    catalog.clear_user_types()
    path.write_bytes(line + b"#" * (limit - len(line) + 1))  # one byte more: refused
    count, errors = registrations.load_registrations(str(path))
    assert count == 0 and errors == ["%s: larger than %d bytes, not read" % (path, limit)]
    assert catalog.classify("AtTheLimit") is None


def test_a_registration_refused_for_its_size_is_gone(tmp_path, no_registrations):
    def sizes(name):
        return {"Small": 8}.get(name)  # the debugger knows Small: 8 bytes, far below 64

    with pytest.raises(commands.UsageError):
        registrations.check_registered_size(commands.register_command("register ^Small$"),
                                            sizes)
    assert catalog.user_types() == [] and catalog.classify("Small") is None
    # from a file: the refused line is reported, the others stay
    path = tmp_path / "types"
    path.write_text("register ^Small$\nregister ^Kept$\n")
    count, errors = registrations.load_registrations(
        str(path), check=lambda matrix_type: registrations.check_registered_size(matrix_type,
                                                                                 sizes))
    assert count == 1 and len(errors) == 1 and errors[0].startswith("%s:1: Small: " % path)
    assert catalog.classify("Small") is None and catalog.classify("Kept").family == "user"
