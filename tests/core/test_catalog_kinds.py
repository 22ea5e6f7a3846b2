"""The catalog's model beyond 16 contiguous scalars, and the readings of the new kinds.

Strided and scattered elements, implicit bottom rows, member lookup, quaternions
(scipy as the oracle), TRS structs, 2D transforms (against their own
construction), and the depth range each family's projections use.
"""

import math
import struct

import numpy
import pytest
from scipy.spatial.transform import Rotation

from builders import glm_perspective
from matrix_decompose import decompose
from debugger_common import catalog, commands, readout
from matrix_decompose.planar import decompose_planar
from matrix_decompose.quaternion import read_quaternion, read_trs
from debugger_common.settings import Settings

NAN = float("nan")
GLM_ALIGNED_MAT3 = "glm::mat<3, 3, float, (glm::qualifier)3>"


def _padded_columns(columns, pad, scalar="f"):
    """Columns of three scalars, each followed by ``pad`` (what aligned glm stores)."""
    return b"".join(struct.pack("=3" + scalar, *column) + struct.pack("=" + scalar, pad)
                    for column in columns)


def test_a_padded_mat3_reads_its_columns_not_the_padding():
    matrix_type = catalog.classify(GLM_ALIGNED_MAT3, 48)
    assert matrix_type.elements == (0, 4, 8, 16, 20, 24, 32, 36, 40)
    # R = rotate(90 deg about z) * scale(2, 3, 4); padding holds NaN, which must not leak in
    data = _padded_columns([(0, 2, 0), (-3, 0, 0), (0, 0, 4)], NAN)
    assert readout.summary_or_marker(matrix_type, data) == "R[xyz]=(0°, 0°, 90°) S=(2, 3, 4)"
    assert readout.unpack(matrix_type, data) == (0, 2, 0, -3, 0, 0, 0, 0, 4)


def test_a_packed_mat3_stays_contiguous():
    assert catalog.classify("glm::mat<3, 3, float, (glm::qualifier)0>", 36).elements is None


def test_grid_places_element_r_c_at_offset_plus_strides():
    assert catalog.grid(2, 2, "row-major", 16, 4, start=8) == (8, 12, 24, 28)
    assert catalog.grid(2, 2, "column-major", 16, 4, start=8) == (8, 24, 12, 28)


def test_bullet_transform_reads_basis_rows_and_the_origin_apart():
    matrix_type = catalog.classify("btTransform", 64)
    # rows of four floats (the fourth unused), then the origin
    rows = [(0, -1, 0, NAN), (1, 0, 0, NAN), (0, 0, 1, NAN)]
    data = b"".join(struct.pack("=4f", *row) for row in rows) + struct.pack("=4f", 5, 6, 7, NAN)
    assert readout.summary_or_marker(matrix_type, data) == \
        "T=(5, 6, 7) R[xyz]=(0°, 0°, 90°) S=(1, 1, 1)"
    assert catalog.classify("btTransform", 128).scalar == "double"


def test_a_row_major_3x3_given_as_a_tuple():
    assert decompose((2, 0, 0, 0, 3, 0, 0, 0, 4), layout="row-major").summary() == \
        "R[xyz]=(0°, 0°, 0°) S=(2, 3, 4)"


def test_members_resolve_to_offsets_and_a_missing_one_means_no_type():
    glm_quat = catalog.classify("glm::qua<float, (glm::qualifier)0>", 16)
    xyzw = {"x": 0, "y": 4, "z": 8, "w": 12}
    resolved = catalog.resolve(glm_quat, xyzw.get)
    assert resolved.elements == (12, 0, 4, 8)  # w, x, y, z
    wxyz = {"w": 0, "x": 4, "y": 8, "z": 12}
    assert catalog.resolve(glm_quat, wxyz.get).elements == (0, 4, 8, 12)
    assert catalog.resolve(glm_quat, {"x": 0}.get) is None


@pytest.mark.parametrize("index", range(40))
def test_quaternion_rotation_agrees_with_scipy(index):
    rotation = Rotation.random(random_state=index)
    x, y, z, w = rotation.as_quat()
    for order in ("xyz", "ZYX", "zxy"):
        reading = read_quaternion((w, x, y, z), order)
        rebuilt = Rotation.from_euler(order, reading.rotation, degrees=True)
        assert numpy.allclose(rebuilt.as_matrix(), rotation.as_matrix(), atol=1e-9)
        assert reading.is_unit
        assert "norm" not in reading.summary()


def test_a_non_unit_quaternion_is_flagged_and_still_read_normalised():
    w, x, y, z = math.cos(math.radians(15)), 0.0, 0.0, math.sin(math.radians(15))
    reading = read_quaternion((3 * w, 3 * x, 3 * y, 3 * z), "xyz", "float32")
    assert reading.summary() == "R[xyz]=(0°, 0°, 30°) norm=3"
    assert reading.quaternion == pytest.approx((w, x, y, z))


def test_the_zero_and_non_finite_quaternions_say_so():
    assert read_quaternion((0, 0, 0, 0)).summary() == "zero quaternion: no rotation"
    assert read_quaternion((1, NAN, 0, 0)).summary() == "non-finite: nan in x"
    assert read_quaternion((1e300, 1e300, 0, 0)).summary() == "R[xyz]=(90°, 0°, 0°) norm=1.41421e+300"


def test_quaternion_children_and_report():
    matrix_type = catalog.classify("Ogre::Quaternion", 16)
    half = math.sqrt(0.5)
    data = struct.pack("=4f", half, 0, half, 0)  # w, x, y, z: 90 degrees about y
    summary, parts = readout.summary_and_children(matrix_type, data)
    assert summary == "R[xyz]=(0°, 90°, 0°) gimbal-lock"
    assert [name for name, _ in parts] == ["rotation", "quaternion", "axis", "angle", "norm"]
    assert dict(parts)["angle"] == pytest.approx((90.0,))
    report = readout.report_or_marker(matrix_type, data)
    assert "axis-angle:  90° about (0, 1, 0)" in report


def test_trs_reads_straight_from_its_parts():
    q = Rotation.from_euler("xyz", (10, 20, 30), degrees=True).as_quat()
    reading = read_trs((1, 2, 3, q[3], q[0], q[1], q[2], 2, 3, -4))
    assert reading.summary() == "T=(1, 2, 3) R[xyz]=(10°, 20°, 30°) S=(2, 3, -4) mirrored"


def test_unreal_transform_members():
    matrix_type = catalog.classify("FTransform", 96)
    assert matrix_type.scalar == "double" and matrix_type.kind == catalog.TRS
    offsets = {"Rotation": 0, "Translation": 32, "Scale3D": 64}
    resolved = catalog.resolve(matrix_type, offsets.get)
    assert resolved.elements == (32, 40, 48, 24, 0, 8, 16, 64, 72, 80)


def planar_values(tx, ty, degrees, sx, sy, shear=0.0):
    """m00, m10, m01, m11, m02, m12 of T . R . H . S with H = [[1, shear], [0, 1]]."""
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    col0 = (c * sx, s * sx)
    col1 = (c * shear * sy - s * sy, s * shear * sy + c * sy)
    return col0 + col1 + (tx, ty)


@pytest.mark.parametrize("parts", [(5, 6, 30, 2, 3, 0), (-1, 0, -120, 0.5, 4, 0.25),
                                   (0, 0, 179, 1, 1, 0), (0, 0, 10, 1, -2, 0)])
def test_planar_decomposition_recovers_its_construction(parts):
    tx, ty, degrees, sx, sy, shear = parts
    result = decompose_planar(planar_values(*parts))
    assert result.translation == pytest.approx((tx, ty))
    assert result.rotation[0] == pytest.approx(degrees)
    assert result.scale == pytest.approx((sx, sy))
    assert result.shear[0] == pytest.approx(shear, abs=1e-12)
    assert result.mirrored == (sx * sy < 0)


def test_planar_mirror_goes_where_the_turn_is_smallest():
    assert decompose_planar((-1, 0, 0, 1, 0, 0)).summary() == "T=(0, 0) R=0° S=(-1, 1) mirrored"
    assert decompose_planar((1, 0, 0, -1, 0, 0)).summary() == "T=(0, 0) R=0° S=(1, -1) mirrored"


def test_planar_box2d_projective_and_bad_forms():
    s, c = math.sin(math.radians(30)), math.cos(math.radians(30))
    assert decompose_planar((5, 6, s, c)).summary() == "T=(5, 6) R=30° S=(1, 1)"
    assert decompose_planar((1, 0, 0, 1, 0, 0, 0.5, 0, 1)).summary() == \
        "projective 2D: bottom row (0.5, 0, 1), not (0, 0, 1)"
    assert decompose_planar((1, 0, NAN, 1, 0, 0)).summary() == "non-finite: nan at row 0, column 1"
    assert decompose_planar((1, 0, 2, 0, 0, 0)).summary() == "T=(0, 0) R=0° S=(1, 0) degenerate"


def test_sfml_transform_reads_the_3x3_inside_its_4x4():
    matrix_type = catalog.classify("sf::Transform", 64)
    values = [0.0] * 16
    m00, m10, m01, m11, m02, m12 = planar_values(5, 6, 30, 2, 3)
    for index, value in zip((0, 1, 4, 5, 12, 13, 15, 10), (m00, m10, m01, m11, m02, m12, 1, 1)):
        values[index] = value
    data = struct.pack("=16f", *values)
    assert readout.summary_or_marker(matrix_type, data) == "T=(5, 6) R=30° S=(2, 3)"


def _projection_bytes(depth):
    rows = glm_perspective(60, 1.5, 0.1, 100, handedness="left", depth=depth)
    return struct.pack("=16f", *[rows[r][c] for c in range(4) for r in range(4)])


@pytest.mark.parametrize("name, depth", [("D3DMATRIX", "d3d"), ("FMatrix", "d3d"),
                                         ("irr::core::CMatrix4<float>", "d3d"),
                                         ("QMatrix4x4", "gl"), ("osg::Matrixf", "gl")])
def test_each_family_reads_projections_with_its_own_depth(name, depth):
    matrix_type = catalog.classify(name, 64)
    assert matrix_type.depth == depth
    summary = readout.summary_or_marker(matrix_type, _projection_bytes(depth))
    assert "near=0.1 far=100" in summary
    assert ("Direct3D/Vulkan" if depth == "d3d" else "OpenGL") in summary


def test_the_depth_setting_and_option_override_the_family():
    matrix_type = catalog.classify("D3DMATRIX", 64)
    data = _projection_bytes("gl")
    settings = Settings()
    assert settings.depth == "auto"
    settings.set("depth", "gl")
    assert "near=0.1 far=100 (left-handed, OpenGL" in readout.summary_or_marker(
        matrix_type, data, settings)
    assert "OpenGL depth" in readout.report_or_marker(matrix_type, data, Settings(), depth="gl")
    settings.set("depth", "auto")
    assert settings.show("depth") == "auto"


def test_elements_off_the_scalar_grid_give_a_marker():
    matrix_type = catalog.MatrixType("user", "float", None, "column-major", 0,
                                     catalog.QUATERNION, (0, 4, 8, 14))
    assert readout.summary_or_marker(matrix_type, bytes(32)).startswith("<matrix: elements")


def test_typedef_names_and_std_array():
    assert catalog.classify_typedef("versor", 16).kind == catalog.QUATERNION
    assert catalog.classify_typedef("versor", 32) is None
    assert catalog.classify_typedef("mat3", 36).shape == (3, 3)
    assert catalog.classify("std::array<double, 16>", 128).layout is None  # decided by numbers
    assert catalog.classify("std::array<int, 16>", 64) is None
    assert catalog.classify("std::array<std::array<float, 4>, 4>", 64).scalar == "float"


def test_a_registration_of_a_typedef_name_shadows_no_catalog_reading_unasked():
    plain = catalog.array_type("double", (16,))
    known = catalog.classify("KDL::Rotation", 72)
    try:
        catalog.register_user_type("^dMatrix4$", layout="row-major", scalar="double")
        catalog.register_user_type("^dMatrix3$", shape=(3, 3), scalar="double")
        catalog.register_user_type("^Rot$", shape=(3, 3), scalar="double")
        assert catalog.classify_typedef("dMatrix4", 128, plain).layout == "row-major"
        assert catalog.classify_typedef("dMatrix3", 96, None).family == "ode"  # the catalog's
        assert catalog.classify_typedef("Rot", 72, known) is None  # KDL::Rotation's reading
        catalog.register_user_type("^dMatrix3$", shape=(3, 3), scalar="double",
                                   overrides=True)
        assert catalog.classify_typedef("dMatrix3", 96, None).family == "user"
    finally:
        catalog.clear_user_types()
    assert catalog.classify_typedef("dMatrix4", 128, plain) is None  # a plain array, then


def test_a_pose_and_a_lone_2d_turn_read_from_their_parts():
    half = math.sqrt(0.5)
    pose = catalog.MatrixType("geometry_msgs", "double", None, "column-major", 0, catalog.RIGID,
                              tuple(range(0, 56, 8)))
    data = struct.pack("=7d", 1, 2, 3, half, 0, 0, half)  # a quarter turn about z
    assert readout.summary_or_marker(pose, data) == "T=(1, 2, 3) R[xyz]=(0°, 0°, 90°) S=(1, 1, 1)"
    sine, cosine = math.sin(math.radians(-45)), math.cos(math.radians(-45))
    turn = catalog.MatrixType("kdl", "double", None, "column-major", 0, catalog.SINE_COSINE,
                              (0, 8))
    assert readout.summary_or_marker(turn, struct.pack("=2d", sine, cosine)) == \
        "T=(0, 0) R=-45° S=(1, 1)"
    # two numbers of a PLANAR type are a translation (Eigen's Translation2)
    assert decompose_planar((sine, cosine)).summary() == "T=(-0.707107, 0.707107) R=0° S=(1, 1)"


def test_quantities_of_the_new_kinds():
    quaternion = catalog.classify("Ogre::Quaternion", 16)
    half = math.sqrt(0.5)
    data = struct.pack("=4f", half, 0, 0, half)
    assert readout.quantity(quaternion, data, "rotation", 2) == pytest.approx(90.0)
    assert math.isnan(readout.quantity(quaternion, data, "translation", 0))
    planar = catalog.classify("_cairo_matrix", 48)
    data = struct.pack("=6d", *planar_values(5, 6, 30, 2, 3))
    assert readout.quantity(planar, data, "rotation", 0) == pytest.approx(30.0)
    assert math.isnan(readout.quantity(planar, data, "rotation", 2))
    assert readout.quantity(planar, data, "finite") == 1.0


@pytest.fixture
def clean_registrations():
    yield
    catalog.clear_user_types()


def test_register_options_build_each_kind(clean_registrations):
    strided = commands.register_command("^PaddedBasis$ --shape 3x3 --stride 16")
    assert strided.elements == (0, 4, 8, 16, 20, 24, 32, 36, 40)
    rows = commands.register_command("^Rows$ --shape 3x4 --layout row-major --stride 48 "
                                          "--scalar double")
    assert rows.elements[:5] == (0, 8, 16, 24, 48)
    quaternion = commands.register_command("^Q$ --kind quaternion --components wxyz "
                                                "--offset 4")
    assert quaternion.elements == (4, 8, 12, 16)
    named = commands.register_command("^N$ --kind quaternion --w qw --x qx --y qy --z qz")
    assert named.members == (("qw", 0), ("qx", 0), ("qy", 0), ("qz", 0))
    planar = commands.register_command("^P$ --kind 2d --shape 3x3 --layout row-major")
    assert planar.elements == (0, 12, 4, 16, 8, 20, 24, 28, 32)  # m00 m10 m01 m11 m02 m12 ...
    spaced = commands.register_command('"^Grid<3, 3, float>$" --shape 3x3')
    assert catalog.classify("Grid<3, 3, float>") == spaced


@pytest.mark.parametrize("line, message", [
    ("^X$ --kind blob", "unknown kind 'blob'"),
    ("^X$ --kind trs --translation t", "kind trs needs --rotation NAME"),
    ("^X$ --stride 3", "stride must be a positive multiple of 4 bytes"),
    ("^X$ --kind quaternion --components zyx", "components must be xyzw or wxyz"),
    ("^X$ --kind 2d --shape 3x4", "unknown shape 3x4 (expected 2x3 or 3x3)"),
    ("^X$ --shape 2x2", "unknown shape 2x2"),
    ("^X$ --basis b", "kind matrix has no member basis"),
])
def test_register_refuses_what_it_cannot_read(line, message, clean_registrations):
    with pytest.raises(commands.UsageError) as error:
        commands.register_command(line)
    assert message in str(error.value)
    assert catalog.user_types() == []


def test_a_registered_quaternion_reads_from_bytes(clean_registrations):
    matrix_type = commands.register_command("^Q$ --kind quaternion --components wxyz "
                                                 "--scalar double --offset 8")
    half = math.sqrt(0.5)
    data = struct.pack("=q4d", 7, half, 0, 0, half)
    assert readout.summary_or_marker(matrix_type, data) == "R[xyz]=(0°, 0°, 90°)"


def test_eigen_3x4_matrix_is_the_affine_with_its_bottom_row_implied():
    matrix_type = catalog.classify("Eigen::Matrix<float, 3, 4, 0, 3, 4>", 48)
    assert (matrix_type.shape, matrix_type.layout) == ((3, 4), "column-major")
    columns = [(0, 2, 0), (-3, 0, 0), (0, 0, 4), (1, 2, 3)]  # R(90 about z) * S(2, 3, 4), T
    data = struct.pack("=12f", *[value for column in columns for value in column])
    assert readout.summary_or_marker(matrix_type, data) == \
        "T=(1, 2, 3) R[xyz]=(0°, 0°, 90°) S=(2, 3, 4)"
    assert catalog.classify("Eigen::Matrix<float, 3, 4, 1, 3, 4>", 48).layout == "row-major"


def test_trs_and_rotator_markers():
    assert read_trs((1, 2, 3, 1, 0, 0, 0, 1, NAN, 1)).summary() == "non-finite: nan in scale.y"
    assert read_trs((1, 2, 3, 0, 0, 0, 0, 1, 1, 1)).summary() == \
        "T=(1, 2, 3) R=zero quaternion S=(1, 1, 1)"
    rotator = catalog.classify("FRotator", 24)
    offsets = {"Pitch": 0, "Yaw": 8, "Roll": 16}
    resolved = catalog.resolve(rotator, offsets.get)
    assert readout.summary_or_marker(resolved, struct.pack("=3d", 10, NAN, 30)) == \
        "non-finite: nan in yaw"
    assert readout.summary_or_marker(resolved, struct.pack("=3d", 10, 20, 30)) == \
        "R[pitch,yaw,roll]=(10°, 20°, 30°)"
    assert readout.summary_or_marker(resolved, b"\0" * 8).startswith("<matrix: 8 bytes where")


def test_eigen_maps_read_where_their_pointer_points():
    mapped = catalog.classify("Eigen::Map<Eigen::Matrix<float, 4, 4, 0, 4, 4>, 0, "
                              "Eigen::Stride<0, 0> >", 24)
    assert (mapped.pointer, mapped.shape) == ("m_data", (4, 4))
    quaternion = catalog.classify("Eigen::Map<Eigen::Quaternion<double, 0>, 0>", 24)
    assert (quaternion.pointer, quaternion.kind, quaternion.scalar) == \
        ("m_coeffs.m_data", catalog.QUATERNION, "double")
    assert catalog.classify("Eigen::Map<Eigen::Matrix<float, 4, 4, 0, 4, 4>, 0, "
                            "Eigen::Stride<4, 2> >", 24) is None  # strided: not read
    assert catalog.classify("Eigen::Map<Eigen::Matrix<float, -1, 1, 0, -1, 1>, 0, "
                            "Eigen::Stride<0, 0> >", 24) is None


@pytest.mark.parametrize("name, size, scalar", [
    ("CATransform3D", 128, "double"), ("CATransform3D", 64, "float"),  # CGFloat: 64 or 32 bits
    ("SCNMatrix4", 64, "float"), ("SCNMatrix4", 128, "double"),
    ("CGAffineTransform", 48, "double"), ("CGAffineTransform", 24, "float"),
    ("simd_float4x4", 64, "float"), ("simd_double4x4", 128, "double"),
    ("simd_quatf", 16, "float"), ("simd_quatd", 32, "double"), ("Matrix", 64, "float")])
def test_apple_and_raylib_scalars_come_from_the_size(name, size, scalar):
    found = catalog.classify(name, size)
    assert (found.family, found.scalar) == ("raylib" if name == "Matrix" else "apple", scalar)


@pytest.mark.parametrize("name, size", [("CATransform3D", 96), ("Matrix", 128),
                                        ("Matrix<float>", 64), ("simd_quatf", 32)])
def test_apple_and_raylib_names_of_another_size_are_no_entry(name, size):
    assert catalog.classify(name, size) is None


def test_row_vector_names_are_the_column_major_order():
    """CATransform3D's m41, m42, m43 (its 13th to 15th members) are the translation: the
    column-major elements 12, 13, 14; raylib's mK is the column-major element K."""
    layer, ray = catalog.classify("CATransform3D", 128), catalog.classify("Matrix", 64)
    assert layer.layout == ray.layout == "column-major"
    assert [path for path, _ in layer.members][12:15] == ["m41", "m42", "m43"]
    assert [path for path, _ in ray.members] == ["m%d" % k for k in range(16)]


_EUCLID_UNITS = "euclid::UnknownUnit, euclid::UnknownUnit"


@pytest.mark.parametrize("argument, size, scalar", [
    ("f32", 64, "float"), ("f64", 128, "double"),  # as GDB names Rust's scalars
    ("float", 64, "float"), ("double", 128, "double"),  # as LLDB does
    ("f32", None, "float")])
def test_euclids_transform3d_reads_its_row_vector_members(argument, size, scalar):
    """euclid's Transform3D<T, Src, Dst>: T the scalar, m11 ... m44 acting on row vectors
    (its transform_point3d: x' = x*m11 + y*m21 + z*m31 + m41), so memory order is the
    column-major order and m41, m42, m43 are the translation."""
    found = catalog.classify("euclid::transform3d::Transform3D<%s, %s>"
                             % (argument, _EUCLID_UNITS), size)
    assert (found.family, found.scalar, found.shape, found.layout, found.kind) == \
        ("euclid", scalar, (4, 4), "column-major", catalog.MATRIX)
    assert [path for path, _ in found.members][12:15] == ["m41", "m42", "m43"]


@pytest.mark.parametrize("name, size", [
    ("euclid::transform3d::Transform3D<i32, %s>" % _EUCLID_UNITS, 64),  # an integer scalar
    ("euclid::transform3d::Transform3D<f32, %s>" % _EUCLID_UNITS, 128),  # another body
    ("euclid::transform3d::Transform3D", 64)])  # no scalar named
def test_a_euclid_transform3d_of_no_float_scalar_or_another_size_is_no_entry(name, size):
    assert catalog.classify(name, size) is None
