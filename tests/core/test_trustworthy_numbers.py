"""Numbers you can trust -- float32 rounding, far planes, angle ranges, the lock band, any
finite magnitude, every projection kind -- on matrices glm builds
itself (tests/core/glm_matrices.cpp, compiled by the glm_matrices fixture) in float32 and
float64, or written from cited formulas.  Nothing here takes an expected value from
matrix_decompose."""

import json
import math
import random
import re

import pytest

from builders import affine, angle_difference, column_major, euler_rotation, float32, \
    rotation_about, row_major, smallest_triples
from glm_oracle import glm_matrices  # noqa: F401  (the fixture)
from matrix_decompose import AFFINE, CONVENTIONS, DEGENERATE, PROJECTIVE, decompose
from matrix_decompose.formatting import report

U32 = 2.0 ** -24
WORLD = "translate 1.5 -2 3 rotate 30 0 0 1 rotate 20 0 1 0 rotate 10 1 0 0 scale 2 3 4"
WORLD_SUMMARY = "T=(1.5, -2, 3) R[xyz]=(10°, 20°, 30°) S=(2, 3, 4)"


def glm_one(glm_matrices, line):
    return glm_matrices([line])[0]


def f32(glm_matrices, line, **keywords):
    return decompose(glm_one(glm_matrices, "f " + line), dtype="float32", **keywords)


def summary_numbers(text, name):
    """The numbers of ``name=(a, b, c)`` in a summary."""
    match = re.search(re.escape(name) + r"=\(([^)]*)\)", text)
    return [float(word.replace("°", "")) for word in match.group(1).split(", ")]


# --- real float32 values stay visible; noise still reads clean -------------------------

@pytest.mark.parametrize("line, expected", [
    ("translate 100000 1 0.5", "T=(100000, 1, 0.5) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)"),
    ("scale 1000 1000 0.01", "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1000, 1000, 0.01)"),
    ("scale 100000 1 1", "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(100000, 1, 1)"),
    ("scale 1 1 1e-5", "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1e-05)"),
])
def test_float32_small_real_values_survive(glm_matrices, line, expected):
    assert f32(glm_matrices, line).summary() == expected


def test_float32_rotated_translation_noise_reads_clean(glm_matrices):
    # rotate(90°, z) then translate(100, 0, 0): cos(pi/2) in float leaves 100 * -4.4e-8 in x
    flat = glm_one(glm_matrices, "f rotate 90 0 0 1 translate 100 0 0")
    assert flat[12] != 0.0  # the noise is really there
    assert decompose(flat, dtype="float32").summary() == \
        "T=(0, 100, 0) R[xyz]=(0°, 0°, 90°) S=(1, 1, 1)"


def test_double_of_a_float_matrix_reads_at_float32(glm_matrices):
    # glm::dmat4(m) of a float chain: every number is exactly a float32
    result = decompose(glm_one(glm_matrices, "fd " + WORLD), dtype="float64")
    assert result.summary() == WORLD_SUMMARY
    assert result.dtype == "float64" and result.read_as == "float32"
    assert "read as:     float32" in report(result)
    assert result.as_dict()["read_as"] == "float32"
    # the same chain computed in double is float64 data and reads at float64
    exact = decompose(glm_one(glm_matrices, "d " + WORLD), dtype="float64")
    assert exact.read_as == "float64" and exact.summary() == WORLD_SUMMARY


def test_random_float32_chains_show_every_real_component(glm_matrices):
    """glm float32 translate . rotate(z) . rotate(y) . rotate(x) . scale, translations up to
    1e5 and scales 1e-4..1e4 per axis: no noise flag, every part that is larger than float32
    rounding shown, each within float32's digits of what glm was given."""
    generator = random.Random(20261214)
    cases = []
    for _ in range(300):
        translation = [generator.choice([0.0, 1.0, -1.0]) * 10 ** generator.uniform(-3, 5)
                       for _ in range(3)]
        angles = [generator.choice([0.0, 1.0]) * generator.uniform(-179.0, 179.0),
                  generator.choice([0.0, 1.0]) * generator.uniform(-85.0, 85.0),
                  generator.choice([0.0, 1.0]) * generator.uniform(-179.0, 179.0)]
        scale = [10 ** generator.uniform(-4, 4) for _ in range(3)]
        cases.append((translation, angles, scale))
    lines = ["f translate %r %r %r rotate %r 0 0 1 rotate %r 0 1 0 rotate %r 1 0 0 scale %r %r %r"
             % (tuple(t) + (a[2], a[1], a[0]) + tuple(s)) for t, a, s in cases]
    for (translation, angles, scale), flat in zip(cases, glm_matrices(lines)):
        text = decompose(flat, dtype="float32").summary()
        assert not re.search("mirrored|shear|gimbal|degenerate", text), text
        length = math.sqrt(sum(float32(v) ** 2 for v in translation))
        shown_angles = summary_numbers(text, "R[xyz]")
        # the angles glm was given, or their twin when its sum of absolute angles is smaller
        written = min(smallest_triples("xyz", [float32(v) for v in angles], 1e-3),
                      key=lambda triple: max(map(angle_difference, triple, shown_angles)))
        for name, given, relative, absolute in (("T", translation, 1e-5, 8 * U32 * length),
                                                ("S", scale, 1e-5, 0.0),
                                                ("R[xyz]", written, 0.0, 1e-3)):
            shown = summary_numbers(text, name)
            for got, want in zip(shown, (float32(v) for v in given)):
                if abs(want) > absolute:  # larger than the data's rounding
                    assert got != 0.0, (text, given)
                assert abs(got - want) <= relative * abs(want) + absolute, (text, given)


# --- far planes float32 still encodes are finite ------------------------------------

@pytest.mark.parametrize("line, depth, far", [
    ("perspectiveRH_ZO 60 1.5 0.1 20000", "d3d", 20000.0),
    ("perspective 60 1.5 0.1 30000", "gl", 30000.0),
    ("perspective 60 1.5 0.1 100000", "gl", 100000.0),
    ("perspective 60 1.5 0.1 1000", "gl", 1000.0),
])
def test_float32_far_planes_stay_finite_and_plain(glm_matrices, line, depth, far):
    result = f32(glm_matrices, line, depth=depth)
    params = result.projection
    assert params["infinite_far"] is False and abs(params["far"] - far) <= 0.1 * far
    printed = re.search(r"far=(\S+)", result.summary()).group(1)
    assert "e" not in printed and printed != "inf"
    # what is printed is the true far plane to the digits it shows
    digits = len(printed.strip("0").replace(".", "")) or 1
    assert abs(float(printed) - far) <= 0.5 * 10 ** (math.floor(math.log10(far)) - digits + 1)


def test_float32_infinite_far_plane_stays_infinite(glm_matrices):
    result = f32(glm_matrices, "infinitePerspective 45 1.7777 0.5")
    assert result.projection["infinite_far"] is True and "far=inf" in result.summary()


# --- angles stay in their documented ranges -----------------------------------------

@pytest.mark.parametrize("order", sorted(CONVENTIONS))
def test_float32_half_turns_read_in_range(glm_matrices, order):
    lines = ["f rotate 180 %s" % axis for axis in ("1 0 0", "0 1 0", "0 0 1")]
    proper = order[0].lower() == order[2].lower()
    for axis, flat in zip("xyz", glm_matrices(lines)):
        result = decompose(flat, dtype="float32", order=order)
        assert all(-180.0 < angle <= 180.0 for angle in result.rotation), result.rotation
        assert "-180" not in result.summary()
        if axis in order.lower() and not (proper and axis == order[0].lower()):
            # the half turn as it was built: 180 about its axis, 0 about the others
            built = tuple(180.0 if letter == axis else 0.0 for letter in order.lower())
            assert max(map(angle_difference, result.rotation, built)) < 1e-5, \
                (axis, result.rotation)
        classic = decompose(flat, dtype="float32", order=order, angles="classic")
        first, middle, third = classic.rotation
        assert -180.0 < first <= 180.0 and -180.0 < third <= 180.0, classic.rotation
        assert (0.0 <= middle <= 180.0) if proper else (-90.0 <= middle <= 90.0)
        assert "-180" not in classic.summary()


def test_float32_rotate_180_about_z_reads_180(glm_matrices):
    assert f32(glm_matrices, "rotate 180 0 0 1").summary() == \
        "T=(0, 0, 0) R[xyz]=(0°, 0°, 180°) S=(1, 1, 1)"


# --- inside the gimbal-lock band the angles still recompose the matrix --------------

# the lock band is 16 u of cos(middle) (the tolerance of any angle); pinning the first angle
# inside it moves a float32 matrix by at most 24 u (22.5 u measured over all 24 orders)
LOCKED_RESIDUAL = 24 * U32


@pytest.mark.parametrize("distance", [0.0, 1e-7, 3e-7, 1e-6, 3.9e-6, 1e-5])
def test_near_the_pole_float32_angles_recompose_within_rounding(glm_matrices, distance):
    middle = 90.0 - math.degrees(distance)
    result = f32(glm_matrices, "rotate 20 0 0 1 rotate %r 0 1 0 rotate 10 1 0 0" % middle)
    bound = LOCKED_RESIDUAL if result.gimbal_lock else 3 * U32
    assert result.residual <= bound, (result.rotation, result.gimbal_lock)


# Poles built every common way: glm::rotate chains, glm::eulerAngle*, glm::quat's
# mat4_cast (float32: cos(middle) up to 6 u at the pole) and lookAt, in float and double, at
# the pole and one step of the builder's angle inside it (the next float or double towards
# 0 of 90 degrees: about 2 u of cos more).  Each is locked, first angle pinned to 0.
_POLE_BUILDS = [
    # (glm line with the middle angle as {middle}, order the builder's angles are in)
    ("rotate 35 0 0 1 rotate {middle} 0 1 0 rotate -144.578 1 0 0", "xyz", (-144.578, 35.0)),
    ("quat -144.578 {middle} 35", "xyz", (-144.578, 35.0)),
    ("quat 35 {middle} -144.578", "xyz", (35.0, -144.578)),
    ("quat 120.5 {middle} -61.25", "xyz", (120.5, -61.25)),
    ("quat -3 {middle} 177", "xyz", (-3.0, 177.0)),
    ("eulerXYZ 35 {middle} -144.578", "XYZ", (35.0, -144.578)),
    ("eulerYXZ 35 {middle} -144.578", "YXZ", (35.0, -144.578)),
    ("eulerZYX 35 {middle} -144.578", "ZYX", (35.0, -144.578)),
]


def _one_step_inside(degrees, kind):
    """The angle, in degrees, whose radians are one float (or double) step nearer 0 than
    those of ``degrees`` -- glm takes radians(degrees) in the matrix's own type."""
    import numpy
    dtype = numpy.float32 if kind == "f" else numpy.float64
    radians = dtype(degrees) * dtype(math.pi) / dtype(180.0)
    inside = numpy.nextafter(radians, dtype(0.0))
    return repr(float(numpy.float64(inside) * 180.0 / math.pi))


@pytest.mark.parametrize("kind", ["f", "d"])
@pytest.mark.parametrize("build, order, outer", _POLE_BUILDS)
def test_poles_built_every_common_way_are_locked(glm_matrices, kind, build, order, outer):
    lines, cases = [], []
    for pole in (90.0, -90.0):
        for middle in (repr(pole), _one_step_inside(pole, kind)):
            lines.append("%s %s" % (kind, build.format(middle=middle)))
            cases.append(middle)
    dtype = "float32" if kind == "f" else "float64"
    for middle, flat in zip(cases, glm_matrices(lines)):
        result = decompose(flat, dtype=dtype, order=order)
        assert result.gimbal_lock, (build, middle, result.rotation)
        assert result.rotation[0] == 0.0 and "gimbal-lock" in result.summary()
        assert abs(abs(result.rotation[1]) - 90.0) < 1e-4, result.rotation
        # the whole turn, carried by the third angle: the same rotation as the builder's
        # angles, by scipy
        from scipy.spatial.transform import Rotation
        first, third = outer
        built = Rotation.from_euler(order, (first, float(middle), third), degrees=True)
        shown = Rotation.from_euler(order, result.rotation, degrees=True)
        assert (built.inv() * shown).magnitude() < 1e-5, (build, middle, result.rotation)


@pytest.mark.parametrize("kind", ["f", "d"])
def test_lookat_straight_along_the_middle_axis_is_locked(glm_matrices, kind):
    # a camera at (1, 2, 3) looking along +x or -x, up +z or tilted: its view matrix has the
    # world x axis as its third row, the pole of extrinsic xyz
    lines = ["%s lookAt 1 2 3 %s 2 3 0 %s" % (kind, centre, up)
             for centre in ("4", "-2.5") for up in ("0 1", "0.6 0.8", "-0.28 0.96")]
    for line, flat in zip(lines, glm_matrices(lines)):
        result = decompose(flat, dtype="float32" if kind == "f" else "float64")
        assert result.gimbal_lock and result.rotation[0] == 0.0, (line, result.rotation)
        assert abs(abs(result.rotation[1]) - 90.0) < 1e-4, (line, result.rotation)


@pytest.mark.parametrize("kind", ["f", "d"])
def test_just_outside_the_lock_band_is_not_locked(glm_matrices, kind):
    # cos(middle) of 40 u (float32) or 64 u (float64): beyond the 16 u band with room for noise
    u = U32 if kind == "f" else 2.0 ** -53
    middle = repr(90.0 - math.degrees((40 if kind == "f" else 64) * u))
    lines = ["%s rotate 35 0 0 1 rotate %s 0 1 0 rotate -144.578 1 0 0" % (kind, middle),
             "%s quat -144.578 %s 35" % (kind, middle)]
    for line, flat in zip(lines, glm_matrices(lines)):
        result = decompose(flat, dtype="float32" if kind == "f" else "float64")
        assert not result.gimbal_lock, (line, result.rotation)


def test_float32_close_to_but_not_at_the_pole_is_not_locked(glm_matrices):
    # a mutation check: a lock tolerance loosened to 1e-3 would call cos(89.95°) = 8.7e-4 locked
    result = f32(glm_matrices, "rotate 20 0 0 1 rotate 89.95 0 1 0 rotate 10 1 0 0")
    assert result.gimbal_lock is False
    assert result.summary() == "T=(0, 0, 0) R[xyz]=(10°, 89.95°, 20°) S=(1, 1, 1)"


def test_float32_at_the_pole_is_locked(glm_matrices):
    result = f32(glm_matrices, "rotate 20 0 0 1 rotate 90 0 1 0 rotate 10 1 0 0")
    assert result.gimbal_lock and result.rotation[0] == 0.0
    assert result.summary() == "T=(0, 0, 0) R[xyz]=(0°, 90°, 10°) S=(1, 1, 1) gimbal-lock"


# --- any finite input ---------------------------------------------

def _finite_samples(count, seed):
    generator = random.Random(seed)
    for _ in range(count):
        yield [generator.choice([0.0, 1.0, -1.0]) * 10 ** generator.uniform(-300, 308)
               for _ in range(16)]
        # affine ones, which take the Gram--Schmidt path
        flat = [generator.choice([1.0, -1.0]) * 10 ** generator.uniform(-300, 308)
                for _ in range(16)]
        flat[3] = flat[7] = flat[11] = 0.0
        flat[15] = 1.0
        yield flat
        # few distinct magnitudes, many zeros: exact cancellations, zero columns, huge products
        flat = [generator.choice([0.0, 1.0, -1.0, 2.5, 1e-7]) *
                generator.choice([1.0, 1e300, 1e-300, 1e170, 1e-307]) for _ in range(16)]
        if generator.random() < 0.6:
            flat[3] = flat[7] = flat[11] = 0.0
            flat[15] = 1.0
        yield flat


def test_no_exception_for_any_finite_numbers():
    for flat in _finite_samples(1500, 12):
        for layout in ("column-major", "row-major"):
            result = decompose(flat, layout=layout)
            result.summary()
            json.dumps(result.as_dict(), allow_nan=False)
            report(result)
            residual = result.residual
            if result.is_affine and all(math.isfinite(s) for s in result.scale):
                assert residual < 1e-9 or result.warnings, (flat, residual)


def test_the_cli_report_near_1e170():
    from matrix_decompose.cli import main
    numbers = "1e170 1e170 0 0 -1e170 1e170 0 0 0 0 1 0 1 2 3 1".split()
    for option in ("--report", "--json", None):
        assert main(numbers + ([option] if option else [])) == 0


@pytest.mark.parametrize("magnitude", [1e100, 1e200, 1e300, 1e-300])
def test_mirror_and_scale_survive_any_magnitude(magnitude):
    rotation = euler_rotation("xyz", (10.0, 20.0, 30.0))
    scale = (magnitude, 2.0 * magnitude, -3.0 * magnitude)
    result = decompose(column_major(affine((1.0, 2.0, 3.0), rotation, scale)))
    assert result.kind == AFFINE and result.mirrored
    assert math.copysign(1.0, result.determinant) < 0.0  # 1e-300 cubed underflows to -0
    for got, want in zip(result.scale, scale):
        assert abs(got - want) <= 1e-12 * abs(want)
    for got, want in zip(result.rotation, (10.0, 20.0, 30.0)):
        assert abs(got - want) < 1e-9


def test_columns_longer_than_the_largest_double_are_not_degenerate():
    rows = affine((1.0, 2.0, 3.0), rotation_about("z", 45.0), (1.0, 1.0, 1.0))
    for row in rows[:3]:
        row[0] = row[0] * 1.5e308 * math.sqrt(2.0)  # |column x| = 2.1e308, entries 1.5e308
    result = decompose(column_major(rows))
    assert result.kind == AFFINE
    assert result.scale[0] == math.inf and result.scale[1:] == (1.0, 1.0)
    assert abs(result.rotation[2] - 45.0) < 1e-9
    assert "degenerate" not in result.summary() and result.warnings


def test_bottom_row_just_off_one_is_not_called_equal_to_one():
    flat = column_major(affine((1.0, 2.0, 3.0)))
    flat[15] = 1.0 + 1e-12
    text = decompose(flat).summary()
    assert "(0, 0, 0, 1), not (0, 0, 0, 1)" not in text
    assert text.endswith(" w=1.000000000001")


@pytest.mark.parametrize("dtype", ["float32", "float64"])
def test_bottom_row_one_part_in_ten_thousand_off_is_flagged(dtype):
    # a mutation check: a bottom-row tolerance loosened to 1e-3 would pass this as affine
    flat = column_major(affine((1.0, 2.0, 3.0)))
    flat[15] = float32(1.0 + 1e-4)
    result = decompose(flat, dtype=dtype)
    assert result.projection == {"type": "homogeneous", "w": flat[15]}
    assert "w=1.0001" in result.summary()


def test_minus_tiny_angle_prints_as_zero():
    # a mutation check: without the angle zero threshold -1e-20° would print as -1e-20°
    flat = column_major(affine(rotation=rotation_about("x", -1e-20)))
    assert decompose(flat).rotation[0] != 0.0
    assert decompose(flat).summary() == "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)"


# --- projection kinds -------------------------------------------------------------------

def assert_window(params, left, right, bottom, top, near, far, tolerance=1e-9):
    for key, want in (("left", left), ("right", right), ("bottom", bottom), ("top", top),
                      ("near", near), ("far", far)):
        assert abs(params[key] - want) <= tolerance * max(1.0, abs(want)), (key, params)


@pytest.mark.parametrize("line, depth", [("frustum", "gl"), ("frustumRH_ZO", "d3d")])
def test_off_centre_frustums(glm_matrices, line, depth):
    # a VR eye: asymmetric left/right, symmetric bottom/top
    flat = glm_one(glm_matrices, "d %s -0.12 0.05 -0.08 0.08 0.1 100" % line)
    result = decompose(flat, depth=depth)
    assert result.kind == PROJECTIVE
    params = result.projection
    assert params["type"] == "perspective" and params["depth"] == depth
    assert_window(params, -0.12, 0.05, -0.08, 0.08, 0.1, 100.0)
    assert abs(params["fovy"] - math.degrees(2 * math.atan(0.08 / 0.1))) < 1e-9
    assert params["handedness"] == ("left" if "LH" in line else "right")
    text = result.summary()
    assert "left=-0.12 right=0.05 bottom=-0.08 top=0.08 near=0.1 far=100" in text
    assert "fovy=77.3196°" in text
    assert result.residual < 1e-12
    back = json.loads(json.dumps(result.as_dict(), allow_nan=False))["projection"]
    assert back["left"] == params["left"]


def test_glm_frustum_lh_reads_its_geometric_window(glm_matrices):
    # glm 0.9.9's frustumLH_* keep RH's +(r+l)/(r-l) in m02 although w = +z: at z = n the
    # matrix maps x = -l to +1 and x = -r to -1, so its window is [-r, -l] (mirrored)
    result = decompose(glm_one(glm_matrices, "d frustumLH_ZO -0.12 0.05 -0.08 0.08 0.1 100"),
                       depth="d3d")
    assert_window(result.projection, -0.05, 0.12, -0.08, 0.08, 0.1, 100.0)
    assert result.projection["handedness"] == "left" and result.residual < 1e-12


def test_d3dx_perspective_off_center_lh():
    # D3DXMatrixPerspectiveOffCenterLH (Microsoft's documented formula, row vectors):
    #   2zn/(r-l) 0 0 0 / 0 2zn/(t-b) 0 0 / (l+r)/(l-r) (t+b)/(b-t) zf/(zf-zn) 1 /
    #   0 0 zn*zf/(zn-zf) 0 ; stored row by row, i.e. column-major memory of our M
    left, right, bottom, top, near, far = -0.3, 0.5, -0.2, 0.4, 0.5, 50.0
    d3dx = [[2 * near / (right - left), 0, 0, 0], [0, 2 * near / (top - bottom), 0, 0],
            [(left + right) / (left - right), (top + bottom) / (bottom - top),
             far / (far - near), 1], [0, 0, near * far / (near - far), 0]]
    result = decompose(row_major(d3dx), depth="d3d")
    params = result.projection
    assert_window(params, left, right, bottom, top, near, far)
    assert params["handedness"] == "left" and params["fovy"] is None


def test_vulkan_y_flip_is_decoded_and_flagged(glm_matrices):
    result = decompose(glm_one(glm_matrices, "d perspectiveRH_ZO 60 1.5 0.1 100 flipy"),
                       depth="d3d")
    params = result.projection
    assert params["y_flipped"] is True and abs(params["fovy"] - 60.0) < 1e-9
    assert abs(params["aspect"] - 1.5) < 1e-12 and abs(params["far"] - 100.0) < 1e-9
    assert "y-flipped" in result.summary() and result.residual < 1e-12


@pytest.mark.parametrize("depth", ["gl", "d3d"])
def test_reversed_z_d3d_is_decoded_whatever_the_depth_setting(glm_matrices, depth):
    # perspectiveRH_ZO(60°, 1.5, far, near): the d3d reversed-Z idiom; its gl reading has
    # near < 0, so it is the only valid reading and nothing is "assumed"
    result = decompose(glm_one(glm_matrices, "d perspectiveRH_ZO 60 1.5 100 0.1"), depth=depth)
    params = result.projection
    assert params["depth"] == "d3d" and params["reversed_z"] and not params["depth_assumed"]
    assert abs(params["near"] - 0.1) < 1e-12 and abs(params["far"] - 100.0) < 1e-9
    assert "assumed" not in result.summary() and "reversed-z" in result.summary()


def test_both_valid_readings_say_assumed(glm_matrices):
    result = decompose(glm_one(glm_matrices, "d perspective 60 1.5 0.1 100"), depth="d3d")
    assert result.projection["depth_assumed"] is True
    assert "Direct3D/Vulkan depth [0, 1] assumed" in result.summary()


def test_homogeneous_scale_is_divided_out():
    rows = affine((1.0, 2.0, 3.0), rotation_about("z", 30.0), (2.0, 3.0, 4.0))
    flat = [2.0 * value for value in column_major(rows)]  # the same point, w = 2
    result = decompose(flat)
    assert result.is_affine and result.projection == {"type": "homogeneous", "w": 2.0}
    assert result.summary() == "T=(1, 2, 3) R[xyz]=(0°, 0°, 30°) S=(2, 3, 4) w=2"
    assert result.residual < 1e-15


def test_zero_matrix():
    result = decompose([0.0] * 16)
    assert result.summary() == "zero matrix"
    assert "projective" not in result.summary()
    json.dumps(result.as_dict(), allow_nan=False)
    assert result.kind != AFFINE and result.kind != DEGENERATE


@pytest.mark.parametrize("kind, line, depth, window", [
    ("f", "ortho -10 10 -5 5 0.1 100", "gl", (-10, 10, -5, 5, 0.1, 100)),
    ("d", "ortho 0 1920 1080 0 -1 1", "gl", (0, 1920, 1080, 0, -1, 1)),  # y-down UI
    ("d", "ortho -2 3 -1 4 -50 50", "gl", (-2, 3, -1, 4, -50, 50)),
])
def test_orthographic_projections(glm_matrices, kind, line, depth, window):
    flat = glm_one(glm_matrices, "%s %s" % (kind, line))
    result = decompose(flat, dtype="float32" if kind == "f" else "float64", depth=depth)
    params = result.projection
    assert params["type"] == "orthographic" and params["handedness"] == "right"
    for key, want in zip(("left", "right", "bottom", "top", "near", "far"), window):
        assert abs(params[key] - want) <= 1e-5 * max(1.0, abs(want)), (key, params)
    text = result.summary()
    assert text.startswith("orthographic left=%s right=%s bottom=%s top=%s near=%s far=%s "
                           % tuple("%g" % v for v in window)), text
    head, _, other = text.partition(" (or ")
    assert "mirrored" not in head and "R[" not in text
    left, right, bottom, top, near, far = window
    if top > bottom:
        # equally a mirrored translate . scale (glm::ortho's formulas), named after the box
        assert other.endswith(" mirrored)"), text
        translation = (-(right + left) / (right - left), -(top + bottom) / (top - bottom),
                       -(far + near) / (far - near))
        scale = (2.0 / (right - left), 2.0 / (top - bottom), -2.0 / (far - near))
        for name, want in (("T", translation), ("S", scale)):
            for got, value in zip(summary_numbers(other, name), want):
                assert abs(got - value) <= 1e-5 * abs(value), (name, text)
        assert "\n  readings:    both true:" in report(result)
    else:  # y down: a T . S only with a half turn, no second reading
        assert other == "", text
    assert result.as_dict()["translation"] is not None  # the T/R/S parts stay in as_dict
    # the report names the same box, under its own heading
    box = "left=%s right=%s bottom=%s top=%s near=%s far=%s (right-handed, " \
        % tuple("%g" % v for v in window)
    assert "\n  orthographic: " + box in report(result), report(result)


@pytest.mark.parametrize("kind", ["f", "d"])
def test_a_mirrored_translate_scale_is_also_named_where_it_reads_orthographic(glm_matrices,
                                                                             kind):
    # issue 18: translate . scale with one negative scale fits glm::ortho as well
    flat = glm_one(glm_matrices, "%s translate -0.01356 0.005524 0.00112828 "
                                 "scale 50.1 58.8 -0.0267" % kind)
    result = decompose(flat, dtype="float32" if kind == "f" else "float64")
    text = result.summary()
    assert text.startswith("orthographic left="), text
    assert text.endswith(" (or T=(-0.01356, 0.005524, 0.00112828) S=(50.1, 58.8, -0.0267) "
                         "mirrored)"), text
    assert "  readings:    both true: the orthographic projection above and translate . scale " \
        "T=(-0.01356, 0.005524, 0.00112828) S=(50.1, 58.8, -0.0267) mirrored" in report(result)


@pytest.mark.parametrize("kind", ["f", "d"])
def test_a_left_handed_orthographic_is_named_beside_its_translate_scale(glm_matrices, kind):
    # glm::orthoLH_ZO, Direct3D's D3DXMatrixOrthoOffCenterLH: a positive diagonal and a
    # translation, an unmirrored T . S; in a Direct3D-family reading (depth d3d) it is named
    window = (-4.0, 6.0, -3.0, 2.0, 1.0, 21.0)
    flat = glm_one(glm_matrices, "%s orthoLH_ZO %r %r %r %r %r %r" % ((kind,) + window))
    dtype = "float32" if kind == "f" else "float64"
    result = decompose(flat, dtype=dtype, depth="d3d")
    left, right, bottom, top, near, far = window
    scale = (2.0 / (right - left), 2.0 / (top - bottom), 1.0 / (far - near))
    text = result.summary()
    assert text.startswith("T=(") and text.endswith(" (or orthographic)"), text
    assert "mirrored" not in text
    for got, want in zip(summary_numbers(text, "S"), scale):
        assert abs(got - want) <= 1e-5 * want, text
    box = "  orthographic: left=-4 right=6 bottom=-3 top=2 near=1 far=21 (left-handed, "
    assert box in report(result) and "  readings:    both true:" in report(result)
    # read with OpenGL's depth (not a Direct3D type) it is only the T . S
    assert "(or" not in decompose(flat, dtype=dtype).summary()
    # a uniform scale is no projection anyone builds
    assert "(or" not in decompose([2.0, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1],
                                  depth="d3d").summary()


def test_d3dx_ortho_off_center_rh_reads_orthographic():
    # D3DXMatrixOrthoOffCenterRH (Microsoft's documented formula, row vectors):
    #   2/(r-l) 0 0 0 / 0 2/(t-b) 0 0 / 0 0 1/(zn-zf) 0 / (l+r)/(l-r) (t+b)/(b-t) zn/(zn-zf) 1
    left, right, bottom, top, near, far = -4.0, 6.0, -3.0, 2.0, 1.0, 21.0
    d3dx = [[2 / (right - left), 0, 0, 0], [0, 2 / (top - bottom), 0, 0],
            [0, 0, 1 / (near - far), 0],
            [(left + right) / (left - right), (top + bottom) / (bottom - top),
             near / (near - far), 1]]
    result = decompose(row_major(d3dx), depth="d3d")
    for key, want in zip(("left", "right", "bottom", "top", "near", "far"),
                         (left, right, bottom, top, near, far)):
        assert abs(result.projection[key] - want) < 1e-12, key


def test_unit_mirrors_and_half_turns_stay_transforms():
    # glm::scale(1, 1, -1) and diag(1, -1, -1) are model matrices, not projections
    assert decompose([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]).summary() == \
        "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, -1) mirrored"
    assert decompose([1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]).summary() == \
        "T=(0, 0, 0) R[xyz]=(180°, 0°, 0°) S=(1, 1, 1)"


@pytest.mark.parametrize("kind, line, depth, handedness", [
    ("d", "perspective 60 1.5 0.1 100", "gl", "right"),
    ("f", "perspective 60 1.5 0.1 100", "gl", "right"),
    ("d", "perspectiveLH_ZO 60 1.5 0.1 100", "d3d", "left"),
])
def test_view_projection_products_decode_the_camera(glm_matrices, kind, line, depth,
                                                     handedness):
    # P . V, V = rotate(20°, x) . rotate(30°, y) . translate(-1, -2, -5): the eye is (1, 2, 5);
    # the camera looks along V's inverse applied to -z (right-handed) or +z (left-handed)
    view = "rotate 20 1 0 0 rotate 30 0 1 0 translate -1 -2 -5"
    flat = glm_one(glm_matrices, "%s %s %s" % (kind, line, view))
    result = decompose(flat, dtype="float32" if kind == "f" else None, depth=depth)
    params = result.projection
    assert params["type"] == "view-projection" and params["handedness"] == handedness
    rotation = [list(row) for row in euler_rotation("XYZ", (20.0, 30.0, 0.0))]  # Rx . Ry
    sign = -1.0 if handedness == "right" else 1.0
    forward = [sign * rotation[2][i] for i in range(3)]  # R^T e_z = R's third row
    tolerance = 1e-5 if kind == "f" else 1e-12
    assert max(abs(a - b) for a, b in zip(params["eye"], (1.0, 2.0, 5.0))) < tolerance * 10
    assert max(abs(a - b) for a, b in zip(params["forward"], forward)) < tolerance
    assert max(abs(a - b) for a, b in zip(params["up"], rotation[1])) < tolerance
    assert abs(params["fovy"] - 60.0) < tolerance and abs(params["near"] - 0.1) < tolerance
    text = result.summary()
    assert text.startswith("view-projection eye=(1, 2, 5) ") and "fovy=60° " in text
    assert "near=0.1 far=100 " in text
    assert "camera:      eye=(1, 2, 5)" in report(result)
    assert result.residual < (1e-6 if kind == "f" else 1e-14)


def test_view_times_projection_is_flagged(glm_matrices):
    # the frequent mistake: V . P instead of P . V
    view = "rotate 20 1 0 0 rotate 30 0 1 0 translate -1 -2 -5"
    lines = ["d " + view + " perspective 60 1.5 0.1 100"]
    result = decompose(glm_matrices(lines)[0])
    assert result.projection["type"] == "view-times-projection"
    assert abs(result.projection["fovy"] - 60.0) < 1e-9
    assert result.summary().startswith("view x projection (swapped?")
    assert any("projection . view" in warning for warning in result.warnings)


@pytest.mark.parametrize("kind, dtype", [("d", None), ("f", "float32")])
def test_inverse_of_a_perspective_is_recognised(kind, dtype):
    # glm::inverse(glm::perspective(60°, 1.5, 0.1, 100)); the inverse written out from the
    # perspective's formulas (builders.glm_perspective): rows (1/sx, 0, 0, 0), (0, 1/sy, 0, 0),
    # (0, 0, 0, 1/h), (0, 0, 1/B, -A/(B h))
    from builders import glm_perspective
    (sx, _, _, _), (_, sy, _, _), (_, _, a, b), (_, _, h, _) = glm_perspective(60, 1.5, 0.1, 100)
    inverse = [[1 / sx, 0, 0, 0], [0, 1 / sy, 0, 0], [0, 0, 0, 1 / h], [0, 0, 1 / b, -a / (b * h)]]
    flat = column_major(inverse)
    if dtype:
        flat = [float32(v) for v in flat]
    result = decompose(flat, dtype=dtype)
    params = result.projection
    assert params["type"] == "inverse-perspective"
    assert abs(params["fovy"] - 60.0) < 1e-4 and abs(params["near"] - 0.1) < 1e-6
    assert result.summary().startswith("inverse of perspective fovy=60° aspect=1.5 near=0.1 ")
    assert result.residual < (1e-6 if dtype else 1e-14)


@pytest.mark.parametrize("line, expected", [
    # a half turn: sin(pi) in float is -8.7e-8, 1.5 u of the translation's length
    ("rotate 180 0 0 1 translate 100000 0 0", "T=(-100000, 0, 0) R[xyz]=(0°, 0°, 180°) S=(1, 1, 1)"),
    # two float32 steps of 1e5 (2 x 0.0078125) beside it are a real component
    ("translate 100000 0.015625 0", "T=(100000, 0.015625, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)"),
])
def test_float32_translation_noise_and_one_step(glm_matrices, line, expected):
    assert f32(glm_matrices, line).summary() == expected


@pytest.mark.parametrize("order", sorted(CONVENTIONS))
def test_near_the_pole_every_order_recomposes_within_rounding(order):
    # rotations written from their definition (builders.euler_rotation), rounded to float32,
    # at 1e-8 .. 1e-4 rad from either pole
    generator = random.Random(order)
    proper = order[0].lower() == order[2].lower()
    for _ in range(20):
        distance = math.degrees(10 ** generator.uniform(-8, -4))
        pole = generator.choice((0.0, 180.0) if proper else (-90.0, 90.0))
        middle = pole + (distance if pole in (0.0, -90.0) else -distance)
        angles = (generator.uniform(-170, 170), middle, generator.uniform(-170, 170))
        flat = [float32(v) for v in column_major(affine(rotation=euler_rotation(order, angles)))]
        result = decompose(flat, dtype="float32", order=order)
        # off the lock band within the data's rounding; inside it (cos of the middle angle
        # within 16 u of 0) pinning the first angle moves the matrix by up to about the band
        bound = LOCKED_RESIDUAL if result.gimbal_lock else 3 * U32
        assert result.residual <= bound, (order, angles, result.rotation)


def test_diagonal_with_zero_y_scale_is_degenerate_not_orthographic():
    result = decompose([2.0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1.5, 0, 0, 1, 2, 1])
    assert result.kind == DEGENERATE and result.projection is None
