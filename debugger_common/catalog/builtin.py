"""The built-in table: the library types the catalog knows, grouped by family.

A family (glm, eigen, ...) is a sub-printer a user can disable; each entry
is declared once, under its family, as ``base name -> classifier``: the base
name is the type's name before any "<", and the classifier turns the
template arguments and the type's byte size into a MatrixType (or None when
they say it is no transform).  Classifiers leave the family out; the lookup
writes the entry's family in.  ``FAMILIES`` is read off the table, so a new
family needs nothing else.

Adding a library type: one line in its family's dictionary (a new family is
a new key), with a classifier -- most take one of the factories below
(``_fixed``, ``_templated_matrix``, ``_quaternion``, ``_planar``...).
"""

from __future__ import annotations

import re

from matrix_decompose.kinds import SHAPE_COUNTS
from matrix_decompose.layout import COLUMN_MAJOR, ROW_MAJOR

from .arrays import ARRAY_BASES, ARRAY_FAMILY, array_type
from .model import (AXIS_ANGLE, DUAL_QUATERNION, DYNAMIC, MATRIX, PLANAR, QUATERNION, RIGID,
                    ROTATOR, SCALAR_SIZES, SINE_COSINE, TRS, MatrixType, planar_elements,
                    quaternion_elements, strided)

TYPE_CHECKING = False  # typing for the type checker only (see model)
if TYPE_CHECKING:
    from typing import List


def base_name(name: str) -> str:
    """The name before its template arguments: "glm::mat<4, 4, float, ...>" -> "glm::mat"."""
    cut = name.find("<")
    return name if cut < 0 else name[:cut]


def template_arguments(name: str) -> List[str]:
    """Top-level template arguments of ``name`` ("a<b, c<d>>" -> ["b", "c<d>"]).

    >>> template_arguments("glm::mat<4, 4, float, (glm::qualifier)0>")
    ['4', '4', 'float', '(glm::qualifier)0']
    """
    start = name.find("<")
    if start < 0 or not name.endswith(">"):
        return []
    arguments: List[str] = []
    current: List[str] = []
    depth = 0
    for char in name[start + 1:-1]:
        if char in "<(":
            depth += 1
        elif char in ">)":
            depth -= 1
        if char == "," and depth == 0:
            arguments.append("".join(current).strip())
            current = []
        else:
            current.append(char)
    arguments.append("".join(current).strip())
    return arguments


# the scalar a type argument names: C's names, and Rust's (GDB writes f32, f64; LLDB, which
# reads Rust's debug info as C++'s, float and double)
_SCALAR_NAMES = {"float": "float", "double": "double", "f32": "float", "f64": "double"}


def _scalar(argument):
    return _SCALAR_NAMES.get(argument.strip())


def _integer(argument):
    """An integral template argument as GDB or LLDB spell it: "4", "(Eigen::X)2", "4U"."""
    match = re.search(r"(-?\d+)[uUlL]*\s*$", argument)
    return int(match.group(1)) if match else None


def _glm_mat(arguments, size):
    if len(arguments) < 3:
        return None
    columns, rows, scalar = _integer(arguments[0]), _integer(arguments[1]), _scalar(arguments[2])
    if scalar is None or (columns, rows) not in ((4, 4), (3, 3), (4, 3), (3, 4)):
        return None
    element = SCALAR_SIZES[scalar]
    # aligned types (GLM_FORCE_DEFAULT_ALIGNED_GENTYPES) pad each column: the size tells
    column_stride = size // columns if size else rows * element
    if column_stride < rows * element or column_stride % element:
        return None
    if (columns, rows) == (3, 4):
        # mat3x4: three columns of four, each a row of the 3x4 affine (GLSL's transposed
        # packing of an affine transform); the bottom row (0, 0, 0, 1) is implied
        return strided(None, scalar, (3, 4), ROW_MAJOR, column_stride, element)
    # mat4x3: four columns of three, the 3x4 affine with its bottom row implied
    return strided(None, scalar, (rows, columns), COLUMN_MAJOR, element, column_stride)


_EIGEN_DYNAMIC = -1


def _eigen_matrix(arguments, size):
    if len(arguments) < 3:
        return None
    scalar, rows, columns = _scalar(arguments[0]), _integer(arguments[1]), _integer(arguments[2])
    options = _integer(arguments[3]) if len(arguments) > 3 else 0
    if scalar is not None and rows == columns == _EIGEN_DYNAMIC and options is not None:
        # Matrix<T, Dynamic, Dynamic>: DenseStorage's m_data, m_rows, m_cols
        return _dynamic(scalar, options & 1, "m_storage.m_data", "m_storage.m_rows",
                        "m_storage.m_cols")
    if scalar is None or (rows, columns) not in SHAPE_COUNTS or options is None:
        return None
    return MatrixType(None, scalar, (rows, columns), ROW_MAJOR if options & 1 else COLUMN_MAJOR,
                      0)


_EIGEN_AFFINE_COMPACT = 0x12


def _eigen_transform(arguments, size):
    if len(arguments) < 3:
        return None
    scalar, dimension, mode = _scalar(arguments[0]), _integer(arguments[1]), _integer(arguments[2])
    options = _integer(arguments[3]) if len(arguments) > 3 else 0
    if scalar is None or dimension not in (2, 3) or mode is None or options is None:
        return None
    layout = ROW_MAJOR if options & 1 else COLUMN_MAJOR
    if dimension == 2:  # Affine2f/d, Isometry2f/d, Projective2, AffineCompact2: a 2D transform
        return MatrixType(None, scalar, None, COLUMN_MAJOR, 0, PLANAR, planar_elements(
            scalar, 2 if mode == _EIGEN_AFFINE_COMPACT else 3, layout))
    shape = (3, 4) if mode == _EIGEN_AFFINE_COMPACT else (4, 4)
    return MatrixType(None, scalar, shape, layout, 0)


def _fixed(scalar, shape=(4, 4)):
    def classify(arguments, size):
        return MatrixType(None, scalar, shape, COLUMN_MAJOR, 0)
    return classify


def _sized():
    """A type whose scalar is told by its size (Unreal's FMatrix: float in UE4, double in UE5)."""
    def classify(arguments, size):
        scalar = "double" if size == 128 else "float"
        return MatrixType(None, scalar, (4, 4), COLUMN_MAJOR, 0)
    return classify


def _matrix_at(shape, layout, scalars, start=0):
    """A contiguous matrix whose scalar is told by the size (``scalars``: size -> scalar)."""
    def classify(arguments, size):
        scalar = scalars.get(size) if size else scalars.get(None)
        return MatrixType(None, scalar, shape, layout, start) if scalar else None
    return classify


def _templated_matrix(shape, layout):
    """``Name<T>``: a contiguous matrix of T."""
    def classify(arguments, size):
        scalar = _scalar(arguments[0]) if arguments else None
        return MatrixType(None, scalar, shape, layout, 0) if scalar else None
    return classify


def _quaternion(order, scalars):
    def classify(arguments, size):
        scalar = scalars.get(size) if size else None
        if scalar is None and arguments:
            scalar = _scalar(arguments[0])
        if scalar is None:
            return None
        return MatrixType(None, scalar, None, COLUMN_MAJOR, 0, QUATERNION,
                          quaternion_elements(order, scalar))
    return classify


def _named_quaternion(names):
    """A quaternion found by its members' names ``names`` (w, x, y, z): glm stores xyzw, or
    wxyz under GLM_FORCE_QUAT_DATA_WXYZ -- the debug info says which."""
    def classify(arguments, size):
        scalar = _scalar(arguments[0]) if arguments else None
        if scalar is None:
            return None
        return MatrixType(None, scalar, None, COLUMN_MAJOR, 0, QUATERNION, None,
                          tuple((name, 0) for name in names))
    return classify


_eigen_quaternion = _quaternion("xyzw", {})


def _glm_dual_quaternion(arguments, size):
    """glm::tdualquat<T, Q>: two glm::qua members, ``real`` and ``dual``, found by name."""
    scalar = _scalar(arguments[0]) if arguments else None
    if scalar is None:
        return None
    return MatrixType(None, scalar, None, COLUMN_MAJOR, 0, DUAL_QUATERNION, None,
                      tuple(("%s.%s" % (part, axis), 0) for part in ("real", "dual")
                            for axis in "wxyz"))


def _dynamic(scalar, row_major, data, rows, columns, **more):
    """A DYNAMIC type: its header's roles (see model), each a member path or a number."""
    header = (("data", data), ("rows", rows), ("cols", columns),
              ("row-major", 1 if row_major else 0)) + tuple(sorted(more.items()))
    return MatrixType(None, scalar, None, None, 0, DYNAMIC, pointer=header)


def _eigen_map(arguments, size):
    """Eigen::Map<Matrix4f> (and the other fixed matrices), Map<Quaternionf>: the numbers
    are where m_data points (a quaternion's: m_coeffs.m_data).

    With the default stride (inner and outer 0: the matrix's own packing) a fixed matrix
    is read as one; a dynamic one (Map<MatrixXf>), or any with an outer stride
    (OuterStride<>, Stride<N, 0>), is DYNAMIC: its rows, columns and stride are the Map's.
    """
    mapped = arguments[0].replace("const ", "").replace(" const", "").strip() if arguments else ""
    if base_name(mapped) == "Eigen::Quaternion":
        quaternion = _eigen_quaternion(template_arguments(mapped), None)
        return quaternion._replace(pointer="m_coeffs.m_data") if quaternion is not None else None
    if base_name(mapped) != "Eigen::Matrix":
        return None
    stride = _eigen_outer_stride(arguments[2] if len(arguments) > 2 else "")
    if stride is None:
        return None
    matrix = template_arguments(mapped)
    plain = _eigen_matrix(matrix, None)
    if plain is None:
        return None
    if plain.kind == DYNAMIC or stride != 0:
        rows, columns = _integer(matrix[1]), _integer(matrix[2])
        return _dynamic(plain.scalar, plain.layout == ROW_MAJOR if plain.kind == MATRIX else
                        dict(plain.pointer)["row-major"], "m_data",
                        "m_rows.m_value" if rows == _EIGEN_DYNAMIC else rows,
                        "m_cols.m_value" if columns == _EIGEN_DYNAMIC else columns,
                        outer="m_stride.m_outer.m_value" if stride == _EIGEN_DYNAMIC else stride)
    return plain._replace(pointer="m_data")


def _eigen_outer_stride(argument):
    """A Map's outer stride from its Stride argument: 0 (packed), a number, -1 (dynamic: in
    the value); None for an inner stride (not one scalar after another)."""
    if not argument:
        return 0
    base, values = base_name(argument).strip(), template_arguments(argument)
    if base == "Eigen::OuterStride":
        return _integer(values[0]) if values else _EIGEN_DYNAMIC
    if base == "Eigen::Stride" and len(values) == 2 and _integer(values[1]) in (0, 1):
        return _integer(values[0])
    return None


def _opencv_mat(arguments, size):
    """cv::Mat: a 2D matrix of any type at ``data``, ``step.buf[0]`` bytes per row, its
    type in ``flags`` (read per value: CV_32F or CV_64F, one channel, 2 dims), its numbers
    before ``dataend``."""
    return _dynamic(None, True, "data", "rows", "cols", step="step.buf[0]", flags="flags",
                    dims="dims", end="dataend")


def _eigen_members(kind, parts):
    """An Eigen type read from its members: ``parts`` (member path, scalars in it) in the
    kind's order; the scalar is the first template argument."""
    def classify(arguments, size):
        scalar = _scalar(arguments[0]) if arguments else None
        if scalar is None:
            return None
        element = SCALAR_SIZES[scalar]
        members = tuple((path, index * element) for path, count in parts
                        for index in range(count))
        return MatrixType(None, scalar, None, COLUMN_MAJOR, 0, kind, None, members)
    return classify


def _eigen_translation(arguments, size):
    """Translation<T, Dim>: m_coeffs, a 3D translation (TRS of three numbers) or a 2D one."""
    dimension = _integer(arguments[1]) if len(arguments) > 1 else None
    if dimension not in (2, 3):
        return None
    return _eigen_members(PLANAR if dimension == 2 else TRS,
                          (("m_coeffs", dimension),))(arguments, size)


def _bullet_matrix3x3(arguments, size):
    scalar = {48: "float", 96: "double"}.get(size)
    if scalar is None:
        return None
    element = SCALAR_SIZES[scalar]
    return strided(None, scalar, (3, 3), ROW_MAJOR, 4 * element, element)


def _bullet_transform(arguments, size):
    """btTransform: btMatrix3x3 m_basis (rows of four scalars, three used), btVector3 m_origin."""
    scalar = _REAL_MATRIX4.get(size)
    if scalar is None:
        return None
    element = SCALAR_SIZES[scalar]
    origin = 12 * element
    elements = tuple(r * 4 * element + c * element if c < 3 else origin + r * element
                     for r in range(3) for c in range(4))
    return MatrixType(None, scalar, (3, 4), ROW_MAJOR, 0, MATRIX, elements)


def _opencv_matx(arguments, size):
    if len(arguments) < 3:
        return None
    return _shaped(_scalar(arguments[0]), _integer(arguments[1]),
                   _integer(arguments[2]), ROW_MAJOR)


def _qt_generic(arguments, size):
    """QGenericMatrix<N columns, M rows, T>: m[N][M], column-major."""
    if len(arguments) < 3:
        return None
    return _shaped(_scalar(arguments[2]), _integer(arguments[1]), _integer(arguments[0]),
                   COLUMN_MAJOR)


def _shaped(scalar, rows, columns, layout):
    """A rows x columns matrix of ``family`` (None unless the scalar and shape are known)."""
    if scalar is None or (rows, columns) not in SHAPE_COUNTS:
        return None
    return MatrixType(None, scalar, (rows, columns), layout, 0)


def _planar(scalar, elements):
    def classify(arguments, size):
        return MatrixType(None, scalar, None, COLUMN_MAJOR, 0, PLANAR, elements)
    return classify


def _templated_planar(rows, layout):
    """``Name<T>``: a 2D affine of T stored as ``rows`` x 3 in ``layout``."""
    def classify(arguments, size):
        scalar = _scalar(arguments[0]) if arguments else None
        return None if scalar is None else MatrixType(
            None, scalar, None, COLUMN_MAJOR, 0, PLANAR, planar_elements(scalar, rows, layout))
    return classify


# Imath's namespace carries its version (Imath::M44f is Imath_3_1::Matrix44<float>)
_IMATH_NAMESPACES = ("Imath_2_5", "Imath_3_0", "Imath_3_1", "Imath_3_2")


# sf::Transform: a float[16] column-major 4x4 embedding of the 2D 3x3
_SFML_PLANAR = tuple(4 * index for index in (0, 1, 4, 5, 12, 13, 3, 7, 15))
# QTransform, row vectors (the transposed 2D affine), in PLANAR's order (m11 m12 m21 m22 dx dy
# m13 m23 m33).  Qt 5 (88 bytes): QMatrix affine (_m11 _m12 _m21 _m22 _dx _dy), m_13 m_23 m_33,
# the type bits, Private *d; Qt 6 (80 bytes): qreal m_matrix[3][3] row by row, the type bits
_QT5_PLANAR = tuple(8 * index for index in range(9))
_QT6_PLANAR = tuple(8 * index for index in (0, 1, 3, 4, 6, 7, 2, 5, 8))
_QT_TRANSFORMS = {88: _QT5_PLANAR, 80: _QT6_PLANAR, None: _QT5_PLANAR}


def _qt_transform(arguments, size):
    """QTransform: Qt 5's or Qt 6's storage, told by the size (None: Qt 5's, the size
    DECLARED_TABLE gives); another size (qreal float) is no known QTransform."""
    elements = _QT_TRANSFORMS.get(size or None)
    return MatrixType(None, "double", None, COLUMN_MAJOR, 0, PLANAR, elements) \
        if elements is not None else None
_CAIRO_PLANAR = tuple(8 * index for index in range(6))
_BOX2D_PLANAR = (0, 4, 8, 12)  # b2Vec2 p (x, y); b2Rot q (s, c)


def _unreal_scalar(float_size):
    """UE4 stores float, UE5 double: the size tells."""
    return {float_size: "float", 2 * float_size: "double"}


def _unreal_quaternion(arguments, size):
    scalar = _unreal_scalar(16).get(size) or (_scalar(arguments[0]) if arguments else None)
    if scalar is None:
        return None
    return MatrixType(None, scalar, None, COLUMN_MAJOR, 0, QUATERNION, None,
                      tuple((name, 0) for name in ("W", "X", "Y", "Z")))


def _unreal_transform(arguments, size):
    """FTransform: Rotation (x, y, z, w), Translation and Scale3D, each a vector member."""
    scalar = _unreal_scalar(48).get(size) or (_scalar(arguments[0]) if arguments else None)
    if scalar is None:
        return None
    element = SCALAR_SIZES[scalar]
    members = tuple(("Translation", i * element) for i in range(3)) + \
        tuple(("Rotation", i * element) for i in (3, 0, 1, 2)) + \
        tuple(("Scale3D", i * element) for i in range(3))
    return MatrixType(None, scalar, None, COLUMN_MAJOR, 0, TRS, None, members)


def _unreal_rotator(arguments, size):
    scalar = _unreal_scalar(12).get(size) or (_scalar(arguments[0]) if arguments else None)
    if scalar is None:
        return None
    return MatrixType(None, scalar, None, COLUMN_MAJOR, 0, ROTATOR, None,
                      tuple((name, 0) for name in ("Pitch", "Yaw", "Roll")))


def _std_array(arguments, size):
    """std::array<float, 16> and std::array<std::array<float, 4>, 4>: like plain arrays."""
    if len(arguments) != 2:
        return None
    count = _integer(arguments[1])
    inner = template_arguments(arguments[0]) if arguments[0].startswith("std::") else []
    if inner and base_name(arguments[0]).endswith("array") and len(inner) == 2:
        scalar, inner_count = _scalar(inner[0]), _integer(inner[1])
        return array_type(scalar, (count, inner_count)) if count == 4 else None
    return array_type(_scalar(arguments[0]), (count,)) if count == 16 else None


_REAL_MATRIX4 = {64: "float", 128: "double"}
_REAL_MATRIX3 = {36: "float", 72: "double"}
_REAL_QUATERNION = {16: "float", 32: "double"}


# -- VTK, Orocos KDL, ROS (tf2, geometry_msgs) and ODE: their members name the numbers --

def _member_matrix(scalar, shape, layout, member):
    """A matrix whose numbers are the array member ``member`` (VTK's ``double Element[4][4]``,
    stored row by row: the layout is the library's, never guessed)."""
    element = SCALAR_SIZES[scalar]
    members = tuple((member, index * element) for index in range(SHAPE_COUNTS[shape]))

    def classify(arguments, size):
        return MatrixType(None, scalar, shape, layout, 0, MATRIX, None, members)
    return classify


def _member_quaternion(order, scalars, member=None):
    """A quaternion stored in ``order``: in the array member ``member`` (vtkQuaternion's
    ``Data``, w, x, y, z), or, ``member`` None, as members named x, y, z, w; the scalar from
    the template argument, else from the size (``scalars``: size -> scalar)."""
    def classify(arguments, size):
        scalar = (_scalar(arguments[0]) if arguments else None) or scalars.get(size)
        if scalar is None:
            return None
        if member is None:
            return MatrixType(None, scalar, None, COLUMN_MAJOR, 0, QUATERNION, None,
                              tuple((axis, 0) for axis in "wxyz"))
        element = SCALAR_SIZES[scalar]
        return MatrixType(None, scalar, None, COLUMN_MAJOR, 0, QUATERNION, None,
                          tuple((member, order.index(axis) * element) for axis in "wxyz"))
    return classify


def _kdl_frame(arguments, size):
    """KDL::Frame: Vector p (double data[3]), Rotation M (double data[9], row by row)."""
    return MatrixType(None, "double", (3, 4), ROW_MAJOR, 0, MATRIX, None,
                      tuple(("M.data", (3 * r + c) * 8) if c < 3 else ("p.data", r * 8)
                            for r in range(3) for c in range(4)))


def _kdl_planar(members, kind=PLANAR):
    """KDL's 2D types: Frame2 x, y, sin, cos (PLANAR's short order); Rotation2 sin, cos."""
    def classify(arguments, size):
        return MatrixType(None, "double", None, COLUMN_MAJOR, 0, kind, None, members)
    return classify


def _rigid(translation, rotation):
    """A pose of a point ``translation`` (x, y, z members) and a quaternion ``rotation``
    (x, y, z, w members), in double (ROS messages)."""
    members = tuple(("%s.%s" % (translation, axis), 0) for axis in "xyz") + \
        tuple(("%s.%s" % (rotation, axis), 0) for axis in "wxyz")

    def classify(arguments, size):
        return MatrixType(None, "double", None, COLUMN_MAJOR, 0, RIGID, None, members)
    return classify


def _ode_rotation(size):
    """ODE's dMatrix3: dReal[12], three rows of four, the fourth of each row padding (no
    translation): a row-major 3x3 whose rows are four scalars apart."""
    scalar = {48: "float", 96: "double"}.get(size)
    if scalar is None:
        return None
    element = SCALAR_SIZES[scalar]
    return strided(None, scalar, (3, 3), ROW_MAJOR, 4 * element, element)


def _ode_quaternion(size):
    """ODE's dQuaternion: dReal[4], w, x, y, z."""
    scalar = _REAL_QUATERNION.get(size)
    if scalar is None:
        return None
    return MatrixType(None, scalar, None, COLUMN_MAJOR, 0, QUATERNION,
                      quaternion_elements("wxyz", scalar))


# -- raylib and Apple (test types of their documented layouts): members name the numbers --

def _named(kind, scalars, names, shape=None):
    """A transform whose numbers are the members ``names`` (each a scalar), in column-major
    order for a 4x4 (``shape``), in PLANAR's order for a 2D affine; the scalar from the size
    (``scalars``: size -> scalar; None for another size: a type of that name with another
    body is no entry's)."""
    members = tuple((name, 0) for name in names)

    def classify(arguments, size):
        scalar = scalars.get(size)
        if scalar is None or arguments:
            return None
        return MatrixType(None, scalar, shape, COLUMN_MAJOR, 0, kind, None, members)
    return classify


def _sized_member_matrix(scalars, member):
    """A column-major 4x4 in the array member ``member``, its scalar from the size."""
    def classify(arguments, size):
        scalar = scalars.get(size)
        return _member_matrix(scalar, (4, 4), COLUMN_MAJOR, member)(arguments, size) \
            if scalar else None
    return classify


# raylib's Matrix: m0, m4, m8, m12 declared first (rows in memory), the names counting
# column-major (OpenGL): mK is the column-major element K, translation m12, m13, m14
_RAYLIB_NAMES = tuple("m%d" % index for index in range(16))
# m11 ... m44 of a row-vector matrix (CATransform3D, SCNMatrix4): row i is the column-vector
# matrix's column i, so memory order is the column-major order, translation m41, m42, m43
_ROW_VECTOR_NAMES = tuple("m%d%d" % (row, column) for row in range(1, 5)
                          for column in range(1, 5))
# CGAffineTransform: x' = a x + c y + tx, y' = b x + d y + ty, in PLANAR's order
_CG_AFFINE_NAMES = ("a", "b", "c", "d", "tx", "ty")
_SIMD_MATRIX = {64: "float", 128: "double"}


def _euclid_matrix(names, shape):
    """euclid's Transform3D<T, Src, Dst>: the members ``names`` (m11 ... m44, acting on row
    vectors, as CATransform3D's), T the scalar; Src and Dst are units, a zero-sized
    PhantomData member after the numbers.  A body of another size is no entry's."""
    members = tuple((name, 0) for name in names)

    def classify(arguments, size):
        scalar = _scalar(arguments[0]) if arguments else None
        if scalar is None or (size and size != len(names) * SCALAR_SIZES[scalar]):
            return None
        return MatrixType(None, scalar, shape, COLUMN_MAJOR, 0, MATRIX, None, members)
    return classify


# family -> {base name -> classifier(template arguments, byte size)}
TABLE = {
    "glm": {
        "glm::mat": _glm_mat,
        "glm::tmat4x4": _templated_matrix((4, 4), COLUMN_MAJOR),
        "glm::tmat3x3": _templated_matrix((3, 3), COLUMN_MAJOR),
        "glm::detail::tmat4x4": _templated_matrix((4, 4), COLUMN_MAJOR),
        "glm::detail::tmat3x3": _templated_matrix((3, 3), COLUMN_MAJOR),
        "glm::qua": _named_quaternion(("w", "x", "y", "z")),
        "glm::tquat": _named_quaternion(("w", "x", "y", "z")),
        "glm::tdualquat": _glm_dual_quaternion,
    },
    "eigen": {
        "Eigen::Matrix": _eigen_matrix,
        "Eigen::Transform": _eigen_transform,
        "Eigen::Quaternion": _eigen_quaternion,
        "Eigen::Map": _eigen_map,
        "Eigen::Rotation2D": _eigen_members(PLANAR, (("m_angle", 1),)),
        "Eigen::AngleAxis": _eigen_members(AXIS_ANGLE, (("m_axis", 3), ("m_angle", 1))),
        "Eigen::Translation": _eigen_translation,
    },
    "directx": {name: _fixed("float") for name in (
        "D3DMATRIX", "_D3DMATRIX", "D3DXMATRIX", "D3DXMATRIXA16", "DirectX::XMFLOAT4X4",
        "DirectX::XMFLOAT4X4A", "DirectX::XMMATRIX", "XMFLOAT4X4", "XMMATRIX")},
    "unreal": {
        "FMatrix": _sized(),
        "FMatrix44f": _fixed("float"),
        "FMatrix44d": _fixed("double"),
        "UE::Math::TMatrix": _templated_matrix((4, 4), COLUMN_MAJOR),
        "FQuat": _unreal_quaternion,
        "UE::Math::TQuat": _unreal_quaternion,
        "FTransform": _unreal_transform,
        "UE::Math::TTransform": _unreal_transform,
        "FRotator": _unreal_rotator,
        "UE::Math::TRotator": _unreal_rotator,
    },
    "qt": {
        "QMatrix4x4": _fixed("float"),
        "QQuaternion": _quaternion("wxyz", {16: "float"}),
        "QGenericMatrix": _qt_generic,
        "QTransform": _qt_transform,
    },
    "assimp": {
        "aiMatrix4x4t": _templated_matrix((4, 4), ROW_MAJOR),
        "aiMatrix3x3t": _templated_matrix((3, 3), ROW_MAJOR),
        "aiQuaterniont": _quaternion("wxyz", {}),
    },
    "bullet": {
        "btMatrix3x3": _bullet_matrix3x3,
        "btTransform": _bullet_transform,
        "btQuaternion": _quaternion("xyzw", _REAL_QUATERNION),
    },
    "osg": {
        "osg::Matrixd": _fixed("double"),
        "osg::Matrixf": _fixed("float"),
        "osg::Quat": _quaternion("xyzw", {32: "double"}),
    },
    "ogre": {
        "Ogre::Matrix4": _matrix_at((4, 4), ROW_MAJOR, _REAL_MATRIX4),
        "Ogre::Affine3": _matrix_at((4, 4), ROW_MAJOR, _REAL_MATRIX4),
        "Ogre::Matrix3": _matrix_at((3, 3), ROW_MAJOR, _REAL_MATRIX3),
        "Ogre::Quaternion": _quaternion("wxyz", _REAL_QUATERNION),
    },
    "irrlicht": {
        "irr::core::CMatrix4": _templated_matrix((4, 4), COLUMN_MAJOR),
        "irr::core::quaternion": _quaternion("xyzw", {16: "float"}),
    },
    "opencv": {
        "cv::Matx": _opencv_matx,
        "cv::Affine3": _templated_matrix((4, 4), ROW_MAJOR),
        "cv::Mat": _opencv_mat,
    },
    "sfml": {"sf::Transform": _planar("float", _SFML_PLANAR)},
    "cairo": {
        "_cairo_matrix": _planar("double", _CAIRO_PLANAR),
        "cairo_matrix_t": _planar("double", _CAIRO_PLANAR),
    },
    "box2d": {"b2Transform": _planar("float", _BOX2D_PLANAR)},
    "vulkan": {
        "VkTransformMatrixKHR": _matrix_at((3, 4), ROW_MAJOR, {48: "float", None: "float"}),
    },
    # std::array<float, 16> and the like: read with the plain arrays' options
    ARRAY_FAMILY: {base: _std_array for base in ARRAY_BASES},
    "vtk": {
        "vtkMatrix4x4": _member_matrix("double", (4, 4), ROW_MAJOR, "Element"),
        "vtkMatrix3x3": _member_matrix("double", (3, 3), ROW_MAJOR, "Element"),
        "vtkQuaternion": _member_quaternion("wxyz", {}, "Data"),
        "vtkQuaternionf": _member_quaternion("wxyz", {16: "float"}, "Data"),
        "vtkQuaterniond": _member_quaternion("wxyz", {32: "double"}, "Data"),
    },
    "kdl": {
        "KDL::Frame": _kdl_frame,
        "KDL::Rotation": _matrix_at((3, 3), ROW_MAJOR, {72: "double", None: "double"}),
        "KDL::Frame2": _kdl_planar((("p.data", 0), ("p.data", 8), ("M.s", 0), ("M.c", 0))),
        "KDL::Rotation2": _kdl_planar((("s", 0), ("c", 0)), SINE_COSINE),
    },
    "tf2": {  # Bullet's LinearMath, in tf2Scalar (double)
        "tf2::Matrix3x3": _bullet_matrix3x3,
        "tf2::Transform": _bullet_transform,
        "tf2::Quaternion": _quaternion("xyzw", _REAL_QUATERNION),
    },
    "geometry_msgs": {  # ROS messages: Pose_<Allocator> and the others, in double
        "geometry_msgs::Pose_": _rigid("position", "orientation"),
        "geometry_msgs::Transform_": _rigid("translation", "rotation"),
        "geometry_msgs::Quaternion_": _member_quaternion("xyzw", {32: "double"}),
    },
    "raylib": {  # its Quaternion is a typedef of Vector4 (x, y, z, w): the typedef's name tells
        "Matrix": _named(MATRIX, {64: "float"}, _RAYLIB_NAMES, (4, 4)),
        "Quaternion": _member_quaternion("xyzw", {16: "float"}),
    },
    "apple": {  # simd, Core Animation, Core Graphics, SceneKit, GLKit (CGFloat: by the size)
        "simd_float4x4": _sized_member_matrix({64: "float"}, "columns"),
        "simd_double4x4": _sized_member_matrix({128: "double"}, "columns"),
        # their older names: typedefs of the typedef'd unnamed structs, so under clang a
        # debugger may see no other name
        "matrix_float4x4": _sized_member_matrix({64: "float"}, "columns"),
        "matrix_double4x4": _sized_member_matrix({128: "double"}, "columns"),
        "simd_quatf": _member_quaternion("xyzw", {16: "float"}, "vector"),
        "simd_quatd": _member_quaternion("xyzw", {32: "double"}, "vector"),
        "CATransform3D": _named(MATRIX, _SIMD_MATRIX, _ROW_VECTOR_NAMES, (4, 4)),
        "SCNMatrix4": _named(MATRIX, _SIMD_MATRIX, _ROW_VECTOR_NAMES, (4, 4)),
        "CGAffineTransform": _named(PLANAR, {48: "double", 24: "float"}, _CG_AFFINE_NAMES),
        "_GLKMatrix4": _sized_member_matrix({64: "float"}, "m"),
        "GLKMatrix4": _sized_member_matrix({64: "float"}, "m"),
        "_GLKQuaternion": _member_quaternion("xyzw", {16: "float"}, "q"),
        "GLKQuaternion": _member_quaternion("xyzw", {16: "float"}, "q"),
    },
    # Rust's euclid (0.20, Debian's librust-euclid-dev): its member names fix no side for the
    # first index, and a pure rotation fits both; euclid's row vectors do.  Transform2D
    # (m11 ... m32) and Rotation3D (i, j, k, r) read right by their structure
    "euclid": {"euclid::transform3d::Transform3D": _euclid_matrix(_ROW_VECTOR_NAMES, (4, 4))},
    # Coin (Open Inventor): row vectors (multVecMatrix: dst = src * M), so float matrix[4][4]
    # holds M's columns; SbRotation's quat (an SbVec4f) is x, y, z, w
    "coin": {
        "SbMatrix": _member_matrix("float", (4, 4), COLUMN_MAJOR, "matrix"),
        "SbDPMatrix": _member_matrix("double", (4, 4), COLUMN_MAJOR, "matrix"),
        "SbRotation": _member_quaternion("xyzw", {16: "float"}, "quat.vec"),
        "SbDPRotation": _member_quaternion("xyzw", {32: "double"}, "quat.vec"),
    },
    # Imath (OpenEXR's and the VFX platform's math; Debian's libimath-dev): row vectors, so
    # T x[4][4] holds M's columns; Matrix33 is Imath's 2D transform (its translate, rotate and
    # scale take a Vec2 and an angle); Quat is r (w), then v (x, y, z)
    "imath": dict(pair for namespace in _IMATH_NAMESPACES for pair in (
        (namespace + "::Matrix44", _templated_matrix((4, 4), COLUMN_MAJOR)),
        (namespace + "::Matrix33", _templated_planar(3, COLUMN_MAJOR)),
        (namespace + "::Quat", _quaternion("wxyz", {})),
    )),
}

# family -> {typedef name -> classifier(byte size)}: typedef names that say more than the
# array they stand for (cglm: mat3 is float[3][3], versor is float[4]); asked only about
# typedefs, with the array's size
TYPEDEF_TABLE = {
    "cglm": {
        "versor": lambda size: MatrixType(None, "float", None, COLUMN_MAJOR, 0, QUATERNION,
                                          quaternion_elements("xyzw", "float"))
        if size == 16 else None,
        "mat3": lambda size: MatrixType(None, "float", (3, 3), COLUMN_MAJOR, 0)
        if size == 36 else None,
    },
    # dMatrix4 has no entry: ODE fixes no layout for it (no ODE function builds one), so it
    # reads as the plain dReal[16] it is, the numbers deciding and the summary saying so
    "ode": {"dMatrix3": _ode_rotation, "dQuaternion": _ode_quaternion},
}


# -- layouts fixed by the library, for types the debug info has by name only --------------
#
# clang's default -fno-standalone-debug leaves out the body of a class whose constructors
# or vtable live in a library (osg::Matrixf, sf::Transform, QMatrix3x3), and any compiler
# writes only a declaration for a template a compilation unit names but never instantiates
# (a pointer to glm::mat4 there).  Where the library fixes the layout, the entries below
# give the type's byte size (from its template arguments) and the shared objects that
# define it; the entry's classifier, asked with that size, places the numbers.  A name not
# here, or whose arguments leave the layout open, keeps the incomplete-type marker.

def _declared(size, *libraries):
    """A class of one size, defined by one of ``libraries`` (file name stems)."""
    return lambda arguments: (size, libraries)


_QT_GUI = ("libQt5Gui.so", "libQt6Gui.so")
# glm::qualifier's packed values, as a number ("(glm::qualifier)0") or an enumerator's name
# (GDB: "glm::packed_highp"); highp, mediump and lowp are packed too (defaultp may be aligned)
_GLM_PACKED = (0, 1, 2)
_GLM_PACKED_NAMES = ("packed_highp", "packed_mediump", "packed_lowp", "highp", "mediump",
                     "lowp")


def _glm_packed(argument):
    return _integer(argument) in _GLM_PACKED or \
        argument.strip().rsplit("::", 1)[-1] in _GLM_PACKED_NAMES


def _glm_mat_declared(arguments):
    """glm::mat<C, R, T, Q>: C columns of R packed scalars; an aligned qualifier (3 and up,
    with GLM_FORCE_DEFAULT_ALIGNED_GENTYPES) pads a 3-row column to four: not fixed here."""
    if len(arguments) < 4:
        return None
    columns, rows, scalar = _integer(arguments[0]), _integer(arguments[1]), _scalar(arguments[2])
    if scalar is None or columns is None or rows is None or \
            not (rows == 4 or _glm_packed(arguments[3])):
        return None
    return columns * rows * SCALAR_SIZES[scalar], ()


def _templated_declared(columns, rows):
    """``Name<T, ...>``: columns x rows packed scalars of T (glm 0.9.8's tmat4x4<T, P>)."""
    def size(arguments):
        scalar = _scalar(arguments[0]) if arguments else None
        return (columns * rows * SCALAR_SIZES[scalar], ()) if scalar else None
    return size


def _eigen_matrix_declared(arguments):
    """Eigen::Matrix<T, R, C, Options, MaxR, MaxC> of fixed size: R * C scalars, no more."""
    if len(arguments) < 3:
        return None
    scalar, rows, columns = _scalar(arguments[0]), _integer(arguments[1]), _integer(arguments[2])
    maxima = [_integer(argument) for argument in arguments[4:6]]
    if scalar is None or (rows, columns) not in SHAPE_COUNTS or \
            any(maximum != wanted for maximum, wanted in zip(maxima, (rows, columns))):
        return None
    return rows * columns * SCALAR_SIZES[scalar], ()


def _eigen_quaternion_declared(arguments):
    """Eigen::Quaternion<T, Options>: m_coeffs, four scalars x, y, z, w."""
    scalar = _scalar(arguments[0]) if arguments else None
    return (4 * SCALAR_SIZES[scalar], ()) if scalar else None


def _eigen_transform_declared(arguments):
    """Eigen::Transform<T, Dim, Mode, Options>: m_matrix, (Dim + 1)^2 scalars, or
    Dim x (Dim + 1) for AffineCompact."""
    if len(arguments) < 3:
        return None
    scalar, dimension, mode = _scalar(arguments[0]), _integer(arguments[1]), _integer(arguments[2])
    if scalar is None or dimension not in (2, 3) or mode is None:
        return None
    rows = dimension if mode == _EIGEN_AFFINE_COMPACT else dimension + 1
    return rows * (dimension + 1) * SCALAR_SIZES[scalar], ()


def _qt_generic_declared(arguments):
    """QGenericMatrix<N, M, T>: T m[N][M], nothing else."""
    if len(arguments) < 3:
        return None
    columns, rows, scalar = _integer(arguments[0]), _integer(arguments[1]), _scalar(arguments[2])
    if scalar is None or columns is None or rows is None:
        return None
    return columns * rows * SCALAR_SIZES[scalar], ()


# base name -> size(template arguments): (byte size, libraries) or None (the layout is open)
DECLARED_TABLE = {
    # float/double _mat[4][4], no vtable (Matrixf, Matrixd); _v[4] (Quat)
    "osg::Matrixf": _declared(64, "libosg.so"),
    "osg::Matrixd": _declared(128, "libosg.so"),
    "osg::Quat": _declared(32, "libosg.so"),
    "sf::Transform": _declared(64, "libsfml-graphics.so"),  # float m_matrix[16]
    # Qt 5's QTransform (88 bytes, see _QT5_PLANAR); Qt 6's (80 bytes) stores its numbers in
    # another order, and its name does not say which: with Qt 6's library alone, the marker
    "QTransform": _declared(88, "libQt5Gui.so"),
    "QMatrix4x4": _declared(68, *_QT_GUI),  # float m[4][4], int flagBits
    "QQuaternion": _declared(16, *_QT_GUI),  # float wp, xp, yp, zp
    "QGenericMatrix": _qt_generic_declared,
    "glm::mat": _glm_mat_declared,
    "glm::tmat4x4": _templated_declared(4, 4),
    "glm::tmat3x3": _templated_declared(3, 3),
    "glm::detail::tmat4x4": _templated_declared(4, 4),
    "glm::detail::tmat3x3": _templated_declared(3, 3),
    "Eigen::Matrix": _eigen_matrix_declared,
    "Eigen::Quaternion": _eigen_quaternion_declared,
    "Eigen::Transform": _eigen_transform_declared,
}
# not here, the layout being open: glm's qua and tdualquat (x, y, z, w, or w, x, y, z under
# GLM_FORCE_QUAT_DATA_WXYZ, which the name does not say), types whose scalar follows their
# size (Unreal's FMatrix, Bullet's, Ogre's), names other code gives its own types (raylib's
# Matrix), types read through members or pointers (Eigen::Map, cv::Mat, VTK, KDL, ROS)


def _by_name(table):
    """{name -> (family, classifier)}; a name declared under two families is refused."""
    entries = {}
    for family, classifiers in table.items():
        for name, classifier in classifiers.items():
            if name in entries:
                raise ValueError("catalog: %s is declared under %s and %s"
                                 % (name, entries[name][0], family))
            entries[name] = (family, classifier)
    return entries


BUILTIN = _by_name(TABLE)
TYPEDEFS = _by_name(TYPEDEF_TABLE)

# anchored regular expressions on the whole name that match every name
# BUILTIN knows; LLDB registers its formatters with these (std::array among
# them with the plain arrays' options: most std::arrays are no matrix)
# -- except the names of GENERIC_NAME_FAMILY, which other code gives its own types too
# (raylib's Matrix and Quaternion): LLDB 16+ finds those by asking the catalog about each type
# (a recognizer), so a Matrix that is not raylib's keeps LLDB's own display; GENERIC_PATTERNS
# are their regexes for older LLDBs
GENERIC_NAME_FAMILY = "raylib"
_PATTERN_BASES = tuple(base for base in BUILTIN if base not in ARRAY_BASES and
                       BUILTIN[base][0] != GENERIC_NAME_FAMILY)
BUILTIN_PATTERNS = tuple("^" + re.escape(base) + "(<.+>)?$" for base in _PATTERN_BASES)
TYPEDEF_PATTERNS = tuple("^" + re.escape(name) + "$" for name in TYPEDEFS)
GENERIC_PATTERNS = tuple("^" + re.escape(name) + "$" for name in TABLE[GENERIC_NAME_FAMILY])
# each of those patterns -> the family of the names it matches (what `matrix disable FAMILY`
# takes away in LLDB)
PATTERN_FAMILIES = dict(zip(BUILTIN_PATTERNS + TYPEDEF_PATTERNS + GENERIC_PATTERNS,
                            [BUILTIN[base][0] for base in _PATTERN_BASES] +
                            [TYPEDEFS[name][0] for name in TYPEDEFS] +
                            [GENERIC_NAME_FAMILY] * len(GENERIC_PATTERNS)))
