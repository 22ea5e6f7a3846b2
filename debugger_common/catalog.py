"""The catalog of transform types: which type names hold a transform, and where.

Debugger-neutral: both the GDB printers and the LLDB formatters ask it about
a type *name* (unqualified, typedefs stripped) and get back a MatrixType --
family, scalar type, kind, shape, memory layout and where the scalars are --
or None.  Row-vector libraries (Direct3D, DirectXMath, Unreal, OpenSceneGraph,
Irrlicht) store their matrices row by row, which is the memory image of our
``column-major`` layout (translation at indices 12, 13, 14).

Where the scalars are (the model): contiguous from ``offset`` when
``elements`` is None (the common case, 16/12/9 scalars in ``layout``);
otherwise ``elements`` lists the byte offset of every scalar the kind needs,
in its order -- element (r, c) of a strided matrix lives at
O + r * row_stride + c * column_stride (glm's aligned mat3: 16-byte columns;
Bullet: rows of four scalars of which three are used), a missing bottom row
is implied, and a basis + origin pair is a 3x4 matrix whose last column lies
elsewhere.  ``members`` names members instead (("w", 0), ...: member path,
bytes after it), for layouts that only the debug info knows; an adapter
turns them into ``elements`` with ``resolve`` and the member offsets of its
debugger.  Kinds and their element order:

``matrix``     the 16/12/9 numbers of M in ``layout`` memory order;
``quaternion`` w, x, y, z (each library's storage order is in ``elements``);
``trs``        translation x, y, z; rotation quaternion w, x, y, z; scale x, y, z;
``2d``         a 2D affine: m00, m10, m01, m11, m02, m12 (cairo's order), and
               optionally the bottom row m20, m21, m22; or x, y, sin, cos (Box2D);
``rotator``    Unreal's FRotator: pitch, yaw, roll in degrees;
``incomplete`` a type the debugger knows by name only (no body in the debug info).

Families name the sub-printers a user can disable.  Each has a default
clip-space depth for projections (DEFAULT_DEPTH): Direct3D, DirectXMath,
Unreal and Irrlicht build [0, 1]-depth projections.  Lookups are cached by
name, so asking about every value a debugger prints stays a dictionary hit.
"""

import itertools
import math
import re
import warnings
from collections import namedtuple

from matrix_decompose.kinds import SHAPE_COUNTS
from matrix_decompose.layout import COLUMN_MAJOR, ROW_MAJOR, normalize_layout

FAMILIES = ("glm", "eigen", "directx", "unreal", "qt", "assimp", "bullet", "osg", "ogre",
            "irrlicht", "opencv", "sfml", "cglm", "cairo", "box2d", "vulkan", "arrays", "user")
SCALAR_SIZES = {"float": 4, "double": 8}
MATRIX, QUATERNION, TRS, PLANAR, ROTATOR, INCOMPLETE = (
    "matrix", "quaternion", "trs", "2d", "rotator", "incomplete")
# clip-space depth of the projections each family's own builders write
DEFAULT_DEPTH = {"directx": "d3d", "unreal": "d3d", "irrlicht": "d3d"}


class MatrixType(namedtuple("MatrixType",
                            "family scalar shape layout offset kind elements members pointer",
                            defaults=(MATRIX, None, None, None))):
    """Where a transform's numbers are: ``layout`` None means "decide from the numbers" (arrays).

    ``elements``: byte offsets of the scalars (None: contiguous from ``offset``);
    ``members``: (member path, bytes after it) per scalar, still to be resolved;
    ``pointer``: the member holding the address the scalars live at (Eigen::Map's
    m_data; an adapter may replace the name by the member's byte offset), read
    there in one read, else None (the scalars are in the value).
    """

    __slots__ = ()

    @property
    def count(self):
        if self.elements is not None:
            return len(self.elements)
        if self.members is not None:
            return len(self.members)
        return SHAPE_COUNTS[self.shape]

    @property
    def byte_size(self):
        """Bytes from ``offset`` to the end of the last scalar."""
        size = SCALAR_SIZES[self.scalar]
        if self.elements is not None:
            return max(self.elements) + size - self.offset
        return self.count * size

    @property
    def bytes_needed(self):
        """Bytes from the value's start to the end of its last scalar: what a read must hold."""
        return self.offset + self.byte_size

    @property
    def struct_format(self):
        return "=%d%s" % (self.count, "f" if self.scalar == "float" else "d")

    @property
    def depth(self):
        """The depth range this family's projections use ("gl" or "d3d")."""
        return DEFAULT_DEPTH.get(self.family, "gl")

    @property
    def dtype(self):
        return "float32" if self.scalar == "float" else "float64"


def _scalar(argument):
    argument = argument.strip()
    if argument == "float":
        return "float"
    if argument == "double":
        return "double"
    return None


def _template_arguments(name):
    """Top-level template arguments of ``name`` ("a<b, c<d>>" -> ["b", "c<d>"])."""
    start = name.find("<")
    if start < 0 or not name.endswith(">"):
        return []
    arguments, depth, current = [], 0, []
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


def _integer(argument):
    """An integral template argument as GDB or LLDB spell it: "4", "(Eigen::X)2", "4U"."""
    match = re.search(r"(-?\d+)[uUlL]*\s*$", argument)
    return int(match.group(1)) if match else None


def grid(rows, columns, layout, row_stride, column_stride, start=0):
    """Byte offsets of a rows x columns matrix's elements in ``layout`` memory order.

    Element (r, c) lives at start + r * row_stride + c * column_stride.
    """
    if layout == COLUMN_MAJOR:
        return tuple(start + r * row_stride + c * column_stride
                     for c in range(columns) for r in range(rows))
    return tuple(start + r * row_stride + c * column_stride
                 for r in range(rows) for c in range(columns))


def _strided(family, scalar, shape, layout, row_stride, column_stride, start=0):
    """A matrix whose rows or columns are padded; contiguous ones keep ``elements`` None."""
    rows, columns = shape
    size = SCALAR_SIZES[scalar]
    packed = (row_stride, column_stride) == ((size, rows * size) if layout == COLUMN_MAJOR
                                             else (columns * size, size))
    elements = None if packed else grid(rows, columns, layout, row_stride, column_stride, start)
    return MatrixType(family, scalar, shape, layout, start, MATRIX, elements)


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
        return _strided("glm", scalar, (3, 4), ROW_MAJOR, column_stride, element)
    # mat4x3: four columns of three, the 3x4 affine with its bottom row implied
    return _strided("glm", scalar, (rows, columns), COLUMN_MAJOR, element, column_stride)


def _eigen_matrix(arguments, size):
    if len(arguments) < 3:
        return None
    scalar, rows, columns = _scalar(arguments[0]), _integer(arguments[1]), _integer(arguments[2])
    options = _integer(arguments[3]) if len(arguments) > 3 else 0
    if scalar is None or (rows, columns) not in SHAPE_COUNTS or options is None:
        return None
    return MatrixType("eigen", scalar, (rows, columns), ROW_MAJOR if options & 1 else COLUMN_MAJOR,
                      0)


_EIGEN_AFFINE_COMPACT = 0x12


def _eigen_transform(arguments, size):
    if len(arguments) < 3:
        return None
    scalar, dimension, mode = _scalar(arguments[0]), _integer(arguments[1]), _integer(arguments[2])
    options = _integer(arguments[3]) if len(arguments) > 3 else 0
    if scalar is None or dimension != 3 or mode is None or options is None:
        return None
    shape = (3, 4) if mode == _EIGEN_AFFINE_COMPACT else (4, 4)
    return MatrixType("eigen", scalar, shape, ROW_MAJOR if options & 1 else COLUMN_MAJOR, 0)


def _fixed(family, scalar, shape=(4, 4)):
    def classify(arguments, size):
        return MatrixType(family, scalar, shape, COLUMN_MAJOR, 0)
    return classify


def _sized(family):
    """A type whose scalar is told by its size (Unreal's FMatrix: float in UE4, double in UE5)."""
    def classify(arguments, size):
        scalar = "double" if size == 128 else "float"
        return MatrixType(family, scalar, (4, 4), COLUMN_MAJOR, 0)
    return classify


def _matrix_at(family, shape, layout, scalars, start=0):
    """A contiguous matrix whose scalar is told by the size (``scalars``: size -> scalar)."""
    def classify(arguments, size):
        scalar = scalars.get(size) if size else scalars.get(None)
        return MatrixType(family, scalar, shape, layout, start) if scalar else None
    return classify


def _templated_matrix(family, shape, layout):
    """``Name<T>``: a contiguous matrix of T."""
    def classify(arguments, size):
        scalar = _scalar(arguments[0]) if arguments else None
        return MatrixType(family, scalar, shape, layout, 0) if scalar else None
    return classify


def quaternion_elements(order, scalar, start=0):
    """Byte offsets of (w, x, y, z) for components stored in ``order`` ("xyzw" or "wxyz")."""
    size = SCALAR_SIZES[scalar]
    return tuple(start + order.index(axis) * size for axis in "wxyz")


def _quaternion(family, order, scalars):
    def classify(arguments, size):
        scalar = scalars.get(size) if size else None
        if scalar is None and arguments:
            scalar = _scalar(arguments[0])
        if scalar is None:
            return None
        return MatrixType(family, scalar, None, COLUMN_MAJOR, 0, QUATERNION,
                          quaternion_elements(order, scalar))
    return classify


def _named_quaternion(family, names):
    """A quaternion found by its members' names ``names`` (w, x, y, z): glm stores xyzw, or
    wxyz under GLM_FORCE_QUAT_DATA_WXYZ -- the debug info says which."""
    def classify(arguments, size):
        scalar = _scalar(arguments[0]) if arguments else None
        if scalar is None:
            return None
        return MatrixType(family, scalar, None, COLUMN_MAJOR, 0, QUATERNION, None,
                          tuple((name, 0) for name in names))
    return classify


_eigen_quaternion = _quaternion("eigen", "xyzw", {})


def _eigen_map(arguments, size):
    """Eigen::Map<Matrix4f> (and the other fixed matrices), Map<Quaternionf>: the numbers
    are where m_data points (a quaternion's: m_coeffs.m_data).

    Only with the default stride (inner and outer 0: the matrix's own packing).
    """
    mapped = arguments[0].replace("const ", "").replace(" const", "").strip() if arguments else ""
    if base_name(mapped) == "Eigen::Quaternion":
        quaternion = _eigen_quaternion(_template_arguments(mapped), None)
        return quaternion._replace(pointer="m_coeffs.m_data") if quaternion is not None else None
    if base_name(mapped) != "Eigen::Matrix":
        return None
    if len(arguments) > 2 and _template_arguments(arguments[2]) not in ([], ["0", "0"]):
        return None
    plain = _eigen_matrix(_template_arguments(mapped), None)
    return plain._replace(pointer="m_data") if plain is not None else None


def _bullet_matrix3x3(arguments, size):
    scalar = {48: "float", 96: "double"}.get(size)
    if scalar is None:
        return None
    element = SCALAR_SIZES[scalar]
    return _strided("bullet", scalar, (3, 3), ROW_MAJOR, 4 * element, element)


def _bullet_transform(arguments, size):
    """btTransform: btMatrix3x3 m_basis (rows of four scalars, three used), btVector3 m_origin."""
    scalar = _REAL_MATRIX4.get(size)
    if scalar is None:
        return None
    element = SCALAR_SIZES[scalar]
    origin = 12 * element
    elements = tuple(r * 4 * element + c * element if c < 3 else origin + r * element
                     for r in range(3) for c in range(4))
    return MatrixType("bullet", scalar, (3, 4), ROW_MAJOR, 0, MATRIX, elements)


def _opencv_matx(arguments, size):
    if len(arguments) < 3:
        return None
    return _shaped("opencv", _scalar(arguments[0]), _integer(arguments[1]),
                   _integer(arguments[2]), ROW_MAJOR)


def _qt_generic(arguments, size):
    """QGenericMatrix<N columns, M rows, T>: m[N][M], column-major."""
    if len(arguments) < 3:
        return None
    return _shaped("qt", _scalar(arguments[2]), _integer(arguments[1]), _integer(arguments[0]),
                   COLUMN_MAJOR)


def _shaped(family, scalar, rows, columns, layout):
    """A rows x columns matrix of ``family`` (None unless the scalar and shape are known)."""
    if scalar is None or (rows, columns) not in SHAPE_COUNTS:
        return None
    return MatrixType(family, scalar, (rows, columns), layout, 0)


def _planar(family, scalar, elements):
    def classify(arguments, size):
        return MatrixType(family, scalar, None, COLUMN_MAJOR, 0, PLANAR, elements)
    return classify


# sf::Transform: a float[16] column-major 4x4 embedding of the 2D 3x3
_SFML_PLANAR = tuple(4 * index for index in (0, 1, 4, 5, 12, 13, 3, 7, 15))
# QTransform: _m11 _m12 _m21 _m22 _dx _dy (row vectors: the transposed 2D affine), m_13 m_23 m_33
_QT_PLANAR = tuple(8 * index for index in range(9))
_CAIRO_PLANAR = tuple(8 * index for index in range(6))
_BOX2D_PLANAR = (0, 4, 8, 12)  # b2Vec2 p (x, y); b2Rot q (s, c)


def _unreal_scalar(float_size):
    """UE4 stores float, UE5 double: the size tells."""
    return {float_size: "float", 2 * float_size: "double"}


def _unreal_quaternion(arguments, size):
    scalar = _unreal_scalar(16).get(size) or (_scalar(arguments[0]) if arguments else None)
    if scalar is None:
        return None
    return MatrixType("unreal", scalar, None, COLUMN_MAJOR, 0, QUATERNION, None,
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
    return MatrixType("unreal", scalar, None, COLUMN_MAJOR, 0, TRS, None, members)


def _unreal_rotator(arguments, size):
    scalar = _unreal_scalar(12).get(size) or (_scalar(arguments[0]) if arguments else None)
    if scalar is None:
        return None
    return MatrixType("unreal", scalar, None, COLUMN_MAJOR, 0, ROTATOR, None,
                      tuple((name, 0) for name in ("Pitch", "Yaw", "Roll")))


def _std_array(arguments, size):
    """std::array<float, 16> and std::array<std::array<float, 4>, 4>: like plain arrays."""
    if len(arguments) != 2:
        return None
    count = _integer(arguments[1])
    inner = _template_arguments(arguments[0]) if arguments[0].startswith("std::") else []
    if inner and base_name(arguments[0]).endswith("array") and len(inner) == 2:
        scalar, inner_count = _scalar(inner[0]), _integer(inner[1])
        return array_type(scalar, (count, inner_count)) if count == 4 else None
    return array_type(_scalar(arguments[0]), (count,)) if count == 16 else None


_REAL_MATRIX4 = {64: "float", 128: "double"}
_REAL_MATRIX3 = {36: "float", 72: "double"}
_REAL_QUATERNION = {16: "float", 32: "double"}


# base name (before any "<") -> classifier(template arguments, byte size)
BUILTIN = {
    "glm::mat": _glm_mat,
    "glm::tmat4x4": _templated_matrix("glm", (4, 4), COLUMN_MAJOR),
    "glm::tmat3x3": _templated_matrix("glm", (3, 3), COLUMN_MAJOR),
    "glm::detail::tmat4x4": _templated_matrix("glm", (4, 4), COLUMN_MAJOR),
    "glm::detail::tmat3x3": _templated_matrix("glm", (3, 3), COLUMN_MAJOR),
    "Eigen::Matrix": _eigen_matrix,
    "Eigen::Transform": _eigen_transform,
    "D3DMATRIX": _fixed("directx", "float"),
    "_D3DMATRIX": _fixed("directx", "float"),
    "D3DXMATRIX": _fixed("directx", "float"),
    "D3DXMATRIXA16": _fixed("directx", "float"),
    "DirectX::XMFLOAT4X4": _fixed("directx", "float"),
    "DirectX::XMFLOAT4X4A": _fixed("directx", "float"),
    "DirectX::XMMATRIX": _fixed("directx", "float"),
    "XMFLOAT4X4": _fixed("directx", "float"),
    "XMMATRIX": _fixed("directx", "float"),
    "FMatrix": _sized("unreal"),
    "FMatrix44f": _fixed("unreal", "float"),
    "FMatrix44d": _fixed("unreal", "double"),
    "UE::Math::TMatrix": _templated_matrix("unreal", (4, 4), COLUMN_MAJOR),
    "QMatrix4x4": _fixed("qt", "float"),
    "glm::qua": _named_quaternion("glm", ("w", "x", "y", "z")),
    "glm::tquat": _named_quaternion("glm", ("w", "x", "y", "z")),
    "Eigen::Quaternion": _eigen_quaternion,
    "Eigen::Map": _eigen_map,
    "QQuaternion": _quaternion("qt", "wxyz", {16: "float"}),
    "QGenericMatrix": _qt_generic,
    "QTransform": _planar("qt", "double", _QT_PLANAR),
    "aiMatrix4x4t": _templated_matrix("assimp", (4, 4), ROW_MAJOR),
    "aiMatrix3x3t": _templated_matrix("assimp", (3, 3), ROW_MAJOR),
    "aiQuaterniont": _quaternion("assimp", "wxyz", {}),
    "btMatrix3x3": _bullet_matrix3x3,
    "btTransform": _bullet_transform,
    "btQuaternion": _quaternion("bullet", "xyzw", _REAL_QUATERNION),
    "osg::Matrixd": _fixed("osg", "double"),
    "osg::Matrixf": _fixed("osg", "float"),
    "osg::Quat": _quaternion("osg", "xyzw", {32: "double"}),
    "Ogre::Matrix4": _matrix_at("ogre", (4, 4), ROW_MAJOR, _REAL_MATRIX4),
    "Ogre::Affine3": _matrix_at("ogre", (4, 4), ROW_MAJOR, _REAL_MATRIX4),
    "Ogre::Matrix3": _matrix_at("ogre", (3, 3), ROW_MAJOR, _REAL_MATRIX3),
    "Ogre::Quaternion": _quaternion("ogre", "wxyz", _REAL_QUATERNION),
    "irr::core::CMatrix4": _templated_matrix("irrlicht", (4, 4), COLUMN_MAJOR),
    "irr::core::quaternion": _quaternion("irrlicht", "xyzw", {16: "float"}),
    "cv::Matx": _opencv_matx,
    "cv::Affine3": _templated_matrix("opencv", (4, 4), ROW_MAJOR),
    "sf::Transform": _planar("sfml", "float", _SFML_PLANAR),
    "_cairo_matrix": _planar("cairo", "double", _CAIRO_PLANAR),
    "cairo_matrix_t": _planar("cairo", "double", _CAIRO_PLANAR),
    "b2Transform": _planar("box2d", "float", _BOX2D_PLANAR),
    "VkTransformMatrixKHR": _matrix_at("vulkan", (3, 4), ROW_MAJOR, {48: "float", None: "float"}),
    "FQuat": _unreal_quaternion,
    "UE::Math::TQuat": _unreal_quaternion,
    "FTransform": _unreal_transform,
    "UE::Math::TTransform": _unreal_transform,
    "FRotator": _unreal_rotator,
    "UE::Math::TRotator": _unreal_rotator,
    "std::array": _std_array,
    "std::__1::array": _std_array,
}

# typedef names that say more than the array they stand for (cglm: mat3 is float[3][3],
# versor is float[4]); asked only about typedefs, with the array's size
TYPEDEFS = {
    "versor": lambda size: MatrixType("cglm", "float", None, COLUMN_MAJOR, 0, QUATERNION,
                                      quaternion_elements("xyzw", "float"))
    if size == 16 else None,
    "mat3": lambda size: MatrixType("cglm", "float", (3, 3), COLUMN_MAJOR, 0)
    if size == 36 else None,
}

# anchored regular expressions on the whole name that match every name
# BUILTIN knows; LLDB registers its formatters with these (std::array among
# them with the plain arrays' options: most std::arrays are no matrix)
ARRAY_BASES = ("std::array", "std::__1::array")
BUILTIN_PATTERNS = tuple("^" + re.escape(base) + "(<.+>)?$" for base in BUILTIN
                         if base not in ARRAY_BASES)
ARRAY_CLASS_PATTERNS = tuple("^" + re.escape(base) + "<.+>$" for base in ARRAY_BASES)
TYPEDEF_PATTERNS = tuple("^" + re.escape(name) + "$" for name in TYPEDEFS)


class UserType(namedtuple("UserType", "pattern regex matrix_type overrides serial")):
    """A registration: ``pattern`` anchored; ``overrides`` lets it shadow a catalog type;
    ``serial`` orders registrations (the newest match wins)."""

    __slots__ = ()


# Dicts, so that registering is O(1).  A pattern that is one plain name ("^MyMatrix$") is
# found by name; only the others are matched one by one.
_user_types = {}  # anchored pattern -> UserType, oldest first
_by_name = {}  # type name -> [UserType] of the plain-name patterns for it, oldest first
_by_regex = {}  # anchored pattern -> UserType, the other patterns, oldest first
_serials = itertools.count()
_cache = {}  # (name, size) -> MatrixType or None, valid while _cache_generation == GENERATION
_cache_generation = 0
# Bumped on every change to the registrations: a cache of what classify returned is valid
# only while the generation it was filled at is this one.
GENERATION = 0


def _registrations_changed():
    global GENERATION
    GENERATION += 1

# A user pattern runs once per type name (the result is cached), on names up to this long:
# with the limits check_pattern puts on a pattern, that bounds its cost.
USER_NAME_LIMIT = 4096
PATTERN_LIMIT = 1000


def base_name(name):
    """The name before its template arguments: "glm::mat<4, 4, float, ...>" -> "glm::mat"."""
    cut = name.find("<")
    return name if cut < 0 else name[:cut]


def classify(name, size=None):
    """Return the MatrixType for a type ``name`` (unqualified, typedefs stripped), or None.

    ``size`` is the type's size in bytes where known; it settles types whose
    scalar differs between library versions.  Never raises.
    """
    global _cache_generation
    if _cache_generation != GENERATION:
        _cache.clear()
        _cache_generation = GENERATION
    key = (name, size)
    try:
        return _cache[key]
    except KeyError:
        pass
    except TypeError:
        return None
    found = None
    if isinstance(name, str):
        classifier = BUILTIN.get(base_name(name).strip())
        if classifier is not None:
            try:
                found = classifier(_template_arguments(name), size)
            except Exception:  # a name we cannot parse is not a matrix
                found = None
        if len(name) <= USER_NAME_LIMIT:
            user = _user_match(name, found is not None)
            if user is not None:
                found = user.matrix_type
    _cache[key] = found
    return found


def classify_typedef(name, size):
    """The MatrixType a typedef's own name tells (cglm's ``versor``, ``mat3``), or None."""
    classifier = TYPEDEFS.get(name)
    return classifier(size) if classifier is not None else None


def resolve(matrix_type, member_offset):
    """``matrix_type`` with its ``members`` turned into ``elements``; None if one is missing.

    ``member_offset(path)`` is the adapter's: the byte offset of the member
    ``path`` ("a.b"; base classes and anonymous unions looked through) from
    the value's start, or None.  Types without members come back unchanged.
    """
    if matrix_type is None or matrix_type.members is None:
        return matrix_type
    offsets, elements = {}, []
    for path, extra in matrix_type.members:
        if path not in offsets:
            offsets[path] = member_offset(path)
        if offsets[path] is None:
            return None
        elements.append(offsets[path] + extra)
    return matrix_type._replace(elements=tuple(elements), members=None)


def incomplete(matrix_type):
    """The marker type for a catalog type whose body the debug info lacks."""
    return MatrixType(matrix_type.family, matrix_type.scalar or "float", None, COLUMN_MAJOR, 0,
                      INCOMPLETE)


def _user_match(name, in_catalog):
    """The newest registration for ``name`` (for a catalog type: one with --override-catalog)."""
    named = _by_name.get(name)
    by_name = named[-1] if named and (named[-1].overrides or not in_catalog) else None
    for user in reversed(_by_regex.values()):
        if by_name is not None and user.serial < by_name.serial:
            break
        if (user.overrides or not in_catalog) and user.regex.fullmatch(name):
            return user
    return by_name


def register_user_type(pattern, layout=COLUMN_MAJOR, scalar="float", offset=0, shape=(4, 4),
                       kind=MATRIX, stride=None, components="xyzw", members=None,
                       overrides=False):
    """Register a user type: every type name ``pattern`` (a regex on the whole
    name) matches.

    ``kind`` is matrix (``shape`` 4x4, 3x4 or 3x3 in ``layout``, ``stride``
    bytes from one column -- column-major -- or row -- row-major -- to the
    next), basis-origin (``members`` {"basis", "origin"}: a 3x3 of rows
    ``stride`` bytes apart and a 3-vector), quaternion (four scalars in
    ``components`` order, or ``members`` {"w", "x", "y", "z"}), trs
    (``members`` {"translation", "rotation", "scale"}, the rotation in
    ``components`` order) or 2d (six scalars m00, m10, m01, m11, m02, m12;
    with ``shape`` 3x3, the whole 3x3 in ``layout``).  The pattern is anchored (``^(?:...)$`` is added unless it is
    ``^...$`` already) and checked by check_pattern; it never changes how a
    catalog type reads unless ``overrides``.  Registering the same pattern
    again replaces it.  Returns the MatrixType; raises ValueError with the reason.
    """
    pattern, items = _anchored(pattern)
    _check_cost(items, pattern)
    regex = _compile(pattern)
    matrix_type = user_matrix_type(layout, scalar, offset, shape, kind, stride, components,
                                   members or {})
    unregister_user_type(pattern)
    user = _user_types[pattern] = UserType(pattern, regex, matrix_type, bool(overrides),
                                           next(_serials))
    name = literal_name(pattern)
    if name is None:
        _by_regex[pattern] = user
    else:
        _by_name.setdefault(name, []).append(user)
    _registrations_changed()
    return matrix_type


REGISTER_KINDS = (MATRIX, "basis-origin", QUATERNION, TRS, PLANAR)
# the 2D kind's element order: (row, column) of m00, m10, m01, m11, m02, m12, m20, m21, m22
_PLANAR_ORDER = ((0, 0), (1, 0), (0, 1), (1, 1), (0, 2), (1, 2), (2, 0), (2, 1), (2, 2))
_KIND_MEMBERS = {MATRIX: (), "basis-origin": ("basis", "origin"), QUATERNION: ("w", "x", "y", "z"),
                 TRS: ("translation", "rotation", "scale"), PLANAR: ()}


def user_matrix_type(layout, scalar, offset, shape, kind, stride, components, members):
    """The MatrixType a ``matrix register`` line describes (see register_user_type)."""
    if scalar not in SCALAR_SIZES:
        raise ValueError("unknown scalar %r (expected float or double)" % (scalar,))
    offset = int(offset)
    if offset < 0:
        raise ValueError("offset must be >= 0, got %d" % offset)
    if kind not in REGISTER_KINDS:
        raise ValueError("unknown kind %r (one of %s)" % (kind, ", ".join(REGISTER_KINDS)))
    if components not in ("xyzw", "wxyz"):
        raise ValueError("components must be xyzw or wxyz, got %r" % (components,))
    shape = tuple(shape)
    if kind == PLANAR and shape == (4, 4):  # the option's default: the 2D affine's six
        shape = (2, 3)
    if shape not in ((2, 3), (3, 3)) if kind == PLANAR else shape not in SHAPE_COUNTS:
        raise ValueError("unknown shape %s (expected %s)" % (
            "x".join(map(str, shape)), "2x3 or 3x3" if kind == PLANAR else "4x4, 3x4 or 3x3"))
    unknown = sorted(set(members) - set(_KIND_MEMBERS[kind]))
    if unknown:
        raise ValueError("kind %s has no member %s" % (kind, unknown[0]))
    layout = normalize_layout(layout)
    size = SCALAR_SIZES[scalar]
    if stride is not None and (int(stride) < size or int(stride) % size):
        raise ValueError("stride must be a positive multiple of %d bytes, got %s" % (size, stride))
    if kind == MATRIX:
        if stride is None:
            return MatrixType("user", scalar, shape, layout, offset)
        rows, columns = shape
        steps = (size, int(stride)) if layout == COLUMN_MAJOR else (int(stride), size)
        return _strided("user", scalar, shape, layout, steps[0], steps[1], offset)
    if kind == PLANAR:
        # (2, 3): six scalars, the bottom row (0, 0, 1) implied; (3, 3): all nine
        rows = shape[0]
        stored = [(r, c) for c in range(3) for r in range(rows)] if layout == COLUMN_MAJOR \
            else [(r, c) for r in range(rows) for c in range(3)]
        wanted = _PLANAR_ORDER[:6 if rows == 2 else 9]
        return MatrixType("user", scalar, None, COLUMN_MAJOR, offset, PLANAR,
                          tuple(offset + stored.index(place) * size for place in wanted))
    if kind == QUATERNION and not members:
        return MatrixType("user", scalar, None, COLUMN_MAJOR, offset, QUATERNION,
                          quaternion_elements(components, scalar, offset))
    missing = [name for name in _KIND_MEMBERS[kind] if name not in members]
    if missing:
        raise ValueError("kind %s needs --%s NAME" % (kind, missing[0]))
    if kind == QUATERNION:
        found = tuple((members[name], 0) for name in "wxyz")
        return MatrixType("user", scalar, None, COLUMN_MAJOR, 0, QUATERNION, None, found)
    if kind == TRS:
        rotation = quaternion_elements(components, scalar)
        found = tuple((members["translation"], i * size) for i in range(3)) + \
            tuple((members["rotation"], extra) for extra in rotation) + \
            tuple((members["scale"], i * size) for i in range(3))
        return MatrixType("user", scalar, None, COLUMN_MAJOR, 0, TRS, None, found)
    # basis-origin: a 3x4 row-major matrix, basis rows ``stride`` apart, the origin elsewhere
    row_stride = int(stride) if stride is not None else 3 * size
    found = tuple((members["basis"], r * row_stride + c * size) if c < 3
                  else (members["origin"], r * size) for r in range(3) for c in range(4))
    return MatrixType("user", scalar, (3, 4), ROW_MAJOR, 0, MATRIX, None, found)


def user_types():
    """The registered user types, newest first."""
    return list(reversed(_user_types.values()))


def newest_user_type():
    """The registration made last, or None."""
    return next(reversed(_user_types.values()), None)


def unregister_user_type(pattern):
    """Drop the registration of ``pattern`` (as anchored), if there is one."""
    user = _user_types.pop(pattern, None)
    if user is None:
        return
    _registrations_changed()
    if _by_regex.pop(pattern, None) is None:
        name = literal_name(pattern)
        _by_name[name].remove(user)
        if not _by_name[name]:
            del _by_name[name]


# a name: word characters, ::, <>, commas, spaces, & and escaped punctuation (\*, \.)
_LITERAL_NAME = re.compile(r"\^((?:[\w:<>, &]|\\[^\w])+)\$")


def literal_name(pattern):
    """The one type name an anchored ``pattern`` matches when it is a plain name, else None."""
    if pattern.startswith("^(?:") and pattern.endswith(")$"):
        pattern = "^" + pattern[4:-2] + "$"
    match = _LITERAL_NAME.fullmatch(pattern)
    return re.sub(r"\\(.)", r"\1", match.group(1)) if match else None


def clear_user_types():
    for registrations in (_user_types, _by_name, _by_regex):
        registrations.clear()
    _registrations_changed()


try:  # the regex parser: re._parser from 3.11 (importing sre_parse there warns)
    from re import _constants as _sre, _parser as _sre_parse
except ImportError:  # Python 3.8 to 3.10
    import sre_constants as _sre
    import sre_parse as _sre_parse

_REPEATS = tuple(getattr(_sre, name) for name in ("MAX_REPEAT", "MIN_REPEAT", "POSSESSIVE_REPEAT")
                 if hasattr(_sre, name))
_SUBPATTERNS = tuple(getattr(_sre, name) for name in ("ATOMIC_GROUP",) if hasattr(_sre, name))
_WIDE_REPEAT = 64  # a repeat bounded above this counts as unbounded


def _parse(pattern):
    return _without_warnings(_sre_parse.parse, pattern)


def _without_warnings(step, pattern):
    """``step(pattern)``; a regex error or warning becomes a ValueError, never console text.

    Python warns (FutureWarning "possible nested set") on [[:alpha:]] and the like.
    """
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            return step(pattern)
        except (re.error, FutureWarning, DeprecationWarning) as error:
            raise ValueError("bad regex %s: %s" % (pattern, error)) from None


def anchored(pattern):
    """``pattern`` matching whole names: itself when it is ``^...$``, else ``^(?:pattern)$``.

    The group captures nothing, so the pattern's own groups keep their numbers.
    """
    return _anchored(pattern)[0]


def _anchored(pattern):
    """(anchored pattern, the parsed items of ``pattern``)."""
    if not isinstance(pattern, str) or not pattern:
        raise ValueError("empty regex")
    if len(pattern) > PATTERN_LIMIT:
        raise ValueError("regex longer than %d characters" % PATTERN_LIMIT)
    items = _parse(pattern)
    if len(items) >= 2 and items[0] == (_sre.AT, _sre.AT_BEGINNING) and \
            items[-1][0] == _sre.AT and items[-1][1] in (_sre.AT_END, _sre.AT_END_STRING):
        return pattern, items  # a top-level alternation would parse as one BRANCH item
    return "^(?:" + pattern + ")$", items


def check_pattern(pattern):
    """Refuse a regex whose matching cost could explode: raise ValueError saying why.

    Python's regex engine backtracks: ``(\\w+)+`` takes exponential time on a
    long name that almost matches.  Refused: a repeat inside a repeat, an
    alternation inside an unbounded repeat, and any pattern that could try
    more than MATCH_WAYS_LIMIT ways through a name of USER_NAME_LIMIT
    characters (an unbounded repeat ``*``, ``+``, ``{n,}`` counts as one way
    per character; ``a?`` as two; ``(a|b|c)`` as three; a sequence multiplies).
    """
    _check_cost(_parse(pattern), pattern)


MATCH_WAYS_LIMIT = 10 ** 8  # two unbounded repeats over 4096 characters, and some alternatives


def _check_cost(items, pattern):
    ways = _ways(items, pattern, None)
    if ways > MATCH_WAYS_LIMIT:
        raise ValueError("regex %s could try about %.0e ways to match a long name (more than "
                         "%.0e: too many repeats or alternatives); simplify it"
                         % (pattern, ways, MATCH_WAYS_LIMIT))


def _ways(items, pattern, enclosing):
    """How many ways the sequence ``items`` may match, at most; ``enclosing``: the repeat it is in.

    An over-estimate, capped so that it stays a small number.
    """
    ways = 1
    for op, argument in items:
        if op in _REPEATS:
            low, high, body = argument
            wide = high == _sre.MAXREPEAT or high > _WIDE_REPEAT
            if low != high and enclosing is not None:  # (a?a?)+ is as bad as (a+)+
                raise ValueError("regex %s has a repeat inside a repeat (as in (\\w+)+), which can "
                                 "take exponential time; write it without nesting" % pattern)
            inner = _ways(body, pattern, (op, wide) if high > 1 else enclosing)
            if wide:
                ways *= USER_NAME_LIMIT * inner
            else:
                ways *= (high - low + 1) * inner ** min(high, 64)
        elif op == _sre.BRANCH:
            if enclosing is not None and enclosing[1]:
                raise ValueError("regex %s has an alternation inside an unbounded repeat (as in "
                                 "(a|ab)*), which can take exponential time" % pattern)
            ways *= sum(_ways(branch, pattern, enclosing) for branch in argument[1])
        elif op == _sre.SUBPATTERN:
            ways *= _ways(argument[-1], pattern, enclosing)
        elif op in _SUBPATTERNS:
            ways *= _ways(argument, pattern, enclosing)
        elif op in (_sre.ASSERT, _sre.ASSERT_NOT):
            ways *= _ways(argument[1], pattern, enclosing)
        elif op == _sre.GROUPREF_EXISTS:
            ways *= sum(_ways(branch, pattern, enclosing) for branch in argument[1:]
                        if branch is not None)
        ways = min(ways, MATCH_WAYS_LIMIT * 1000)
    return ways


def compile_pattern(pattern):
    """The compiled regex of an anchored, checked ``pattern``; ValueError when refused."""
    check_pattern(pattern)
    return _compile(pattern)


def _compile(pattern):
    return _without_warnings(re.compile, pattern)


# plain C array dimensions that may hold a transform -> its shape: float[3][4] is the 3x4
# affine stored row by row (Vulkan's VkTransformMatrixKHR), float[3][3] a 3x3
ARRAY_SHAPES = {(16,): (4, 4), (4, 4): (4, 4), (3, 4): (3, 4), (3, 3): (3, 3)}
ARRAY_RANK = max(len(dimensions) for dimensions in ARRAY_SHAPES)  # dimensions an adapter reads


def decayed_array_dimensions(inner):
    """The dimensions of the 16-scalar array a pointer to ``inner`` decayed from, or None.

    GDB hands a convenience function a plain array as a pointer to its first
    element: float[16] as a float * (``inner`` ()), double[4][4] as a
    double (*)[4] (``inner`` (4,)); such a pointer is read as 16 scalars.
    """
    inner = tuple(inner)
    for dimensions in ARRAY_SHAPES:
        if dimensions[1:] == inner and SHAPE_COUNTS[ARRAY_SHAPES[dimensions]] == 16:
            return dimensions
    return None


def _array_pattern(element, dimensions):
    """The anchored regex of LLDB's name for an ``element`` array: "float [4][4]"."""
    return "^%s ?%s$" % (element, "".join(r"\[%d\]" % count for count in dimensions))


# LLDB finds plain arrays by their type names: float or double in every shape above, and
# a 4x4 of a typedef'd element (osg's value_type _mat[4][4]; the summary looks at the
# canonical element type) -- qualified names and the usual scalar typedefs only: a
# summary, even "", changes how LLDB lays out char[4][4]
ARRAY_ELEMENT_TYPEDEFS = (r"([A-Za-z_][A-Za-z_0-9]*::)+[A-Za-z_][A-Za-z_0-9]*",
                          r"(GLfloat|GLdouble|real|Real|Scalar|scalar|value_type)")
ARRAY_PATTERNS = tuple(_array_pattern("(%s)" % "|".join(SCALAR_SIZES), dimensions)
                       for dimensions in ARRAY_SHAPES) + \
    tuple(_array_pattern(element, (4, 4)) for element in ARRAY_ELEMENT_TYPEDEFS) + \
    ARRAY_CLASS_PATTERNS


def array_type(scalar, dimensions):
    """The MatrixType for a plain C array of float or double, or None.

    ``dimensions``: the array's, e.g. (4, 4) or (16,) (16 alone means (16,)).
    """
    if dimensions == 16:
        dimensions = (16,)
    shape = ARRAY_SHAPES.get(tuple(dimensions))
    if scalar not in SCALAR_SIZES or shape is None:
        return None
    return MatrixType("arrays", scalar, shape, None, 0)


ARRAY_MODES = ("auto", "on", "off", COLUMN_MAJOR, ROW_MAJOR)


def array_layout(values, mode="auto", tolerance=1e-5):
    """The layout in which the ``values`` of a plain array read as a transform, or None.

    16 numbers, ``auto``: only when the numbers are one -- bottom row
    (0, 0, 0, 1), or a perspective bottom row (0, 0, +-1, 0), in either
    layout (column-major wins a tie); ``on``: always, column-major unless
    only row-major fits; ``off``: never; a layout name: always that layout.
    A 3x4 or 3x3 array has no bottom row to tell: ``auto`` takes it when its
    3x3 columns are orthogonal and none is zero (a rotation and a scale,
    without shear) -- the 3x4 row by row; the 3x3 in the one layout that
    fits, and when both do (a rotation with a uniform scale, whose two
    readings are inverses) only if it is symmetric; ``on`` takes it always.
    """
    if mode == "off":
        return None
    if mode in (COLUMN_MAJOR, ROW_MAJOR):
        return mode
    if len(values) == 12:
        rows = (values[0:3], values[4:7], values[8:11])
        fits = _orthogonal_columns([[row[c] for row in rows] for c in range(3)], tolerance)
        return ROW_MAJOR if fits or mode == "on" else None
    if len(values) == 9:
        as_columns = _orthogonal_columns((values[0:3], values[3:6], values[6:9]), tolerance)
        as_rows = _orthogonal_columns((values[0::3], values[1::3], values[2::3]), tolerance)
        if as_columns and as_rows:
            # a rotation times a uniform scale fits both, and the readings are each other's
            # inverse: only a symmetric one (the same either way) is shown unasked
            symmetric = all(abs(values[3 * r + c] - values[3 * c + r]) <= tolerance * (
                abs(values[3 * r + c]) + abs(values[3 * c + r]) + tolerance)
                for r, c in ((0, 1), (0, 2), (1, 2)))
            return COLUMN_MAJOR if symmetric or mode == "on" else None
        if as_columns or as_rows:
            return COLUMN_MAJOR if as_columns else ROW_MAJOR
        return COLUMN_MAJOR if mode == "on" else None
    for layout, bottom in ((COLUMN_MAJOR, (values[3], values[7], values[11], values[15])),
                           (ROW_MAJOR, tuple(values[12:16]))):
        if _is_transform_bottom_row(bottom, tolerance):
            return layout
    return COLUMN_MAJOR if mode == "on" else None


def _orthogonal_columns(columns, tolerance):
    """True when the three columns are finite, none is zero, and each pair is orthogonal."""
    norms = []
    for column in columns:
        norm = math.sqrt(sum(value * value for value in column))
        if not norm or norm - norm != 0.0:
            return False
        norms.append(norm)
    for i, j in ((0, 1), (0, 2), (1, 2)):
        dot = sum(a * b for a, b in zip(columns[i], columns[j]))
        if not abs(dot) <= tolerance * norms[i] * norms[j]:
            return False
    return True


def _is_transform_bottom_row(bottom, tolerance):
    x, y, z, w = bottom
    if abs(x) > tolerance or abs(y) > tolerance:
        return False
    affine = abs(z) <= tolerance and abs(w - 1.0) <= tolerance
    perspective = abs(abs(z) - 1.0) <= tolerance and abs(w) <= tolerance
    return affine or perspective
