"""debugger_common.structure against a fake type interface: the words, the counts, the grid
names, the component names and what is no candidate."""

import pytest

from debugger_common import catalog, structure

FLOAT, DOUBLE, INT = ("scalar", "float", 4), ("scalar", "double", 8), ("scalar", "integer", 4)


def array(element, count):
    return ("array", element, count)


def struct(*members, union=False):
    """Members (name, type) laid out back to back (all at 0 for a union)."""
    fields, offset = [], 0
    for name, member_type in members:
        fields.append((name, 0 if union else offset, member_type, False))
        offset = max(offset, FakeTypes().size(member_type)) if union else \
            offset + FakeTypes().size(member_type)
    return ("struct", fields)


class FakeTypes:
    def kind(self, t):
        return {"array": "array", "struct": "struct", "pointer": "pointer"}.get(t[0])

    def scalar(self, t):
        return t[1] if t[0] == "scalar" else None

    def size(self, t):
        if t[0] == "pointer":
            return 8
        if t[0] == "scalar":
            return t[2]
        if t[0] == "array":
            return self.size(t[1]) * t[2]
        return max((offset + self.size(member) for _, offset, member, _ in t[1]), default=0)

    def target(self, t):
        return t[1]

    def fields(self, t):
        return t[1]


def classify(name, t):
    return structure.classify(FakeTypes(), t, name)


def named(prefix, names, scalar=FLOAT):
    return struct(*[(prefix + member, scalar) for member in names])


def test_the_names_that_say_transform_and_those_that_do_not():
    for name in ("Matrix", "mat4", "ns::Mat4f<float>", "CATransform3D", "XForm", "Affine3",
                 "simd_float4x4", "Matrix3x3"):
        assert structure.named_like(name) == catalog.MATRIX, name
    for name in ("Quaternion", "simd_quatf", "Rotation3D", "Orientation", "versor"):
        assert structure.named_like(name) == catalog.QUATERNION, name
    for name in ("Format", "Material", "Vertex", "Mesh", "Formatter"):
        assert structure.named_like(name) is None, name


def test_sixteen_floats_in_memory_order_are_decided_from_the_numbers():
    found = classify("Matrix4", struct(("m", array(FLOAT, 16))))
    assert found.family == catalog.STRUCTURE_FAMILY and found.layout is None
    assert found.shape == (4, 4) and found.elements == tuple(range(0, 64, 4))


def test_grid_names_put_the_elements_in_grid_order():
    # raylib declares m0, m4, m8, m12 first: the names, not memory, give the order
    ray = named("", ["m%d" % k for k in (0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15)])
    offsets = classify("Matrix", ray).elements
    assert offsets[:4] == (0, 16, 32, 48) and offsets[12:] == (12, 28, 44, 60)
    one_based = named("m", ["%d%d" % (i, j) for i in range(1, 5) for j in range(1, 5)], DOUBLE)
    assert classify("CATransform3D", one_based).elements == tuple(range(0, 128, 8))
    assimp = named("", ["%s%d" % (row, column) for row in "abcd" for column in range(1, 5)])
    assert classify("aiLikeMatrix", assimp).elements == tuple(range(0, 64, 4))


def test_a_union_is_read_through_its_first_member():
    glk = struct(("", named("m", ["%d%d" % (i, j) for i in range(4) for j in range(4)])),
                 ("m", array(FLOAT, 16)), union=True)
    assert classify("_GLKMatrix4", glk).elements == tuple(range(0, 64, 4))


def test_quaternion_components_by_name():
    assert classify("Quaternion", named("", "wxyz", DOUBLE)).elements == (0, 8, 16, 24)
    assert classify("Quaternion", named("", "xyzw")).elements == (12, 0, 4, 8)
    assert classify("Rotation3D", named("", "ijkr")).elements == (12, 0, 4, 8)
    assert classify("simd_quatf", struct(("vector", array(FLOAT, 4)))).elements == (12, 0, 4, 8)
    glk = struct(("v", named("", "xyz")), ("s", FLOAT))
    assert classify("GLKQuaternion", glk).elements == (12, 0, 4, 8)
    assert classify("Quaternion", named("q", "xyzw")).elements == (12, 0, 4, 8)


def test_a_2d_affine_needs_its_libraries_names_or_an_array():
    found = classify("CGAffineTransform", named("", ["a", "b", "c", "d", "tx", "ty"], DOUBLE))
    assert found.kind == catalog.PLANAR and found.elements == tuple(range(0, 48, 8))
    assert classify("Transform2D", struct(("m", array(FLOAT, 6)))).kind == catalog.PLANAR
    assert classify("Transform2D", named("", ["x", "y", "angle", "sx", "sy", "pad"])) is None


@pytest.mark.parametrize("name,struct_type", [
    ("Material", struct(("values", array(FLOAT, 16)))),  # no transform word
    ("IntMatrix", struct(("m", array(INT, 16)))),  # integers
    ("Matrix", struct(("m", array(FLOAT, 15)))),  # no transform's count
    ("Matrix", struct(("m", array(FLOAT, 15)), ("id", INT))),  # an integer beside
    ("Matrix", struct(("m", array(FLOAT, 8)), ("n", array(DOUBLE, 8)))),  # two scalars
    ("Matrix", struct(("next", ("pointer",)), ("m", array(FLOAT, 16)))),  # a pointer
    ("Matrix", struct(("m", array(FLOAT, 64)))),  # too many
    ("Rotation", named("", ["axis_x", "axis_y", "axis_z", "angle"])),  # an axis and an angle
    ("Rotation", named("", ["pitch", "yaw", "roll", "pad"])),  # Euler angles
])
def test_no_candidate(name, struct_type):
    assert classify(name, struct_type) is None


VEC3 = named("", "xyz")


def test_a_basis_of_rows_beside_an_origin_is_a_3x4_row_by_row():
    godot = struct(("basis", struct(("rows", array(VEC3, 3)))), ("origin", VEC3))
    found = classify("Transform3D", godot)
    assert found.kind == catalog.MATRIX and found.shape == (3, 4) and found.layout == "row-major"
    # row r: the basis's row r, then origin[r] (at 36 + 4 r)
    assert found.elements == (0, 4, 8, 36, 12, 16, 20, 40, 24, 28, 32, 44)
    assert "basis (3x3 as rows) + origin (translation)" in found.rule
    columns = struct(("m_rotation", struct(("columns", array(VEC3, 3)))), ("mOrigin", VEC3))
    assert classify("Placement", columns).elements[:3] == (0, 12, 24)


def test_a_quaternion_beside_a_position_and_a_scale_is_a_trs():
    pose = struct(("position", named("", "xyz", DOUBLE)), ("orientation", named("", "xyzw",
                                                                                 DOUBLE)))
    found = classify("Pose", pose)
    assert found.kind == catalog.TRS and found.elements == (0, 8, 16, 48, 24, 32, 40)
    node = struct(("t", VEC3), ("q", named("", "wxyz")), ("s", VEC3))
    assert classify("Node", node).elements == tuple(range(0, 40, 4))


def test_a_2d_rotation_stored_as_sine_and_cosine():
    flat = struct(("s", FLOAT), ("c", FLOAT), ("t", named("", "xy")))
    assert classify("Rigid", flat).elements == (8, 12, 0, 4)
    nested = struct(("p", named("", "xy")), ("q", named("", ["c", "s"])))
    found = classify("Frame2", nested)
    assert found.kind == catalog.PLANAR and found.elements == (0, 4, 12, 8)


@pytest.mark.parametrize("struct_type", [
    struct(("position", VEC3), ("velocity", VEC3)),  # no rotation's name
    struct(("position", VEC3), ("orientation", named("", "xyzw")), ("fov", FLOAT)),  # more
    struct(("basis", struct(("m", array(FLOAT, 9)))), ("origin", VEC3)),  # layout unknown
    struct(("position", named("", "xyz", INT)), ("orientation", named("", "xyzw", INT))),
    struct(("position", named("", "xyz", DOUBLE)), ("orientation", named("", "xyzw"))),
    struct(("basis", struct(("rows", array(VEC3, 3)))), ("origin", VEC3), ("scale", VEC3)),
])
def test_no_composite(struct_type):
    assert classify("Frame", struct_type) is None


def test_a_composite_must_form_a_transform():
    pose = classify("Pose", struct(("p", VEC3), ("q", named("", "wxyz"))))
    assert structure.forms_transform(pose, (1, 2, 3, 1, 0, 0, 0))
    assert not structure.forms_transform(pose, (1, 2, 3, 0, 0, 0, 0))
    assert not structure.forms_transform(pose, (1, 2, 3, 2, 0, 0, 0))
    assert not structure.forms_transform(pose, (float("nan"), 2, 3, 1, 0, 0, 0))
    rigid = classify("Rigid", struct(("s", FLOAT), ("c", FLOAT), ("t", named("", "xy"))))
    assert structure.forms_transform(rigid, (5, 6, 0.5, 0.75 ** 0.5))
    assert not structure.forms_transform(rigid, (5, 6, 3, 4))
    quaternion = classify("Quaternion", named("", "wxyz"))
    assert structure.forms_transform(quaternion, (0, 0, 0, 0))  # its name says: it reads
