"""The type model: what a MatrixType says about where a transform's numbers are.

Where the scalars are: contiguous from ``offset`` when ``elements`` is None
(the common case, 16/12/9 scalars in ``layout``); otherwise ``elements``
lists the byte offset of every scalar the kind needs, in its order --
element (r, c) of a strided matrix lives at O + r * row_stride + c *
column_stride (glm's aligned mat3: 16-byte columns; Bullet: rows of four
scalars of which three are used), a missing bottom row is implied, and a
basis + origin pair is a 3x4 matrix whose last column lies elsewhere.
``members`` names members instead (("w", 0), ...: member path, bytes after
it), for layouts that only the debug info knows; an adapter turns them into
``elements`` with ``resolve`` and the member offsets of its debugger.  Kinds
and their element order:

``matrix``     the 16/12/9 numbers of M in ``layout`` memory order;
``quaternion`` w, x, y, z (each library's storage order is in ``elements``);
``trs``        translation x, y, z; rotation quaternion w, x, y, z; scale x, y, z (the
               scale may be left out, then the rotation too: 1 and no turn);
``2d``         a 2D affine: m00, m10, m01, m11, m02, m12 (cairo's order), and
               optionally the bottom row m20, m21, m22; or x, y, sin, cos (Box2D);
               or an angle in radians (Eigen's Rotation2D); or a translation x, y;
``sine-cosine`` a 2D rotation alone stored as sin, cos (KDL's Rotation2);
``rotator``    Unreal's FRotator: pitch, yaw, roll in degrees;
``rigid``      a pose: translation x, y, z; rotation quaternion w, x, y, z (scale 1 --
               ROS geometry_msgs' Pose and Transform);
``axis-angle`` axis x, y, z, then the angle in radians (Eigen's AngleAxis);
``dual-quaternion`` a rigid transform as a unit dual quaternion: real w, x, y, z (the
               rotation), then dual w, x, y, z (the translation, t = 2 dual conj(real));
``dynamic``    a matrix whose shape lives in the value (Eigen's Matrix<T, Dynamic, Dynamic>,
               a Map with an outer stride, cv::Mat): ``pointer`` holds (role, member path
               or fixed number) pairs that an adapter reads off the value -- ``data`` (the
               address of the numbers), ``rows``, ``cols``, ``row-major`` (1 or 0),
               optionally ``outer`` (Eigen's outer stride, in scalars; 0: packed),
               ``step`` (bytes from one row to the next), ``flags`` (cv::Mat's type:
               depth and channels), ``dims`` and ``end`` (the address past the last
               number); readout.runtime_type turns them into the
               MatrixType of the numbers at ``data`` (``layout`` None: each value decides);
``incomplete`` a type the debugger knows by name only (no body in the debug info) and whose
               layout the catalog does not fix (see ``declared`` for those it does);
``unresolved`` a registered type that lacks a member its registration names
               (``members`` holds that member's path alone).

Row-vector libraries (Direct3D, DirectXMath, Unreal, OpenSceneGraph,
Irrlicht) store their matrices row by row, which is the memory image of our
``column-major`` layout (translation at indices 12, 13, 14).
"""

from __future__ import annotations

from collections import namedtuple

from matrix_decompose.kinds import SHAPE_COUNTS
from matrix_decompose.layout import COLUMN_MAJOR, ROW_MAJOR

TYPE_CHECKING = False  # typing for the type checker only: the debuggers never import it for us
if TYPE_CHECKING:
    from typing import Callable, Iterable, Optional, Sequence, Tuple

    # the byte offset of a member path ("a.b") from the value's start, or None: an adapter's
    MemberOffset = Callable[[str], Optional[int]]

SCALAR_SIZES = {"float": 4, "double": 8}
MATRIX, QUATERNION, TRS, PLANAR, ROTATOR, INCOMPLETE, UNRESOLVED = (
    "matrix", "quaternion", "trs", "2d", "rotator", "incomplete", "unresolved")
DUAL_QUATERNION = "dual-quaternion"  # real w, x, y, z, then dual w, x, y, z
RIGID = "rigid"  # translation x, y, z, then rotation w, x, y, z
DYNAMIC = "dynamic"  # the shape lives in the value: see the module
AXIS_ANGLE = "axis-angle"  # axis x, y, z, angle in radians
SINE_COSINE = "sine-cosine"  # a 2D rotation stored as its sine, then its cosine
# clip-space depth of the projections each family's own builders write
DEFAULT_DEPTH = {"directx": "d3d", "unreal": "d3d", "irrlicht": "d3d"}
USER = "user"  # the family of user registrations (registry.USER_FAMILY)


class Declared(namedtuple("Declared", "size libraries")):
    """The catalog's layout of a type the debug info has by name only (clang's default
    -fno-standalone-debug): ``size``, the type's byte size (an array's element stride), and
    ``libraries``, the shared objects (file name stems: "libosg.so") one of which a process
    must have loaded for a class that library defines to be taken for the catalog's
    (empty for a header-only template, whose name and arguments fix its layout)."""

    __slots__ = ()

    def trusted(self, loaded: Iterable[Optional[str]]) -> bool:
        """Whether the layout holds in a process whose loaded files are ``loaded`` (paths).

        >>> Declared(64, ("libosg.so",)).trusted(["/usr/lib/libosg.so.161"])
        True
        >>> Declared(64, ("libosg.so",)).trusted(["/usr/lib/libosgDB.so.161"])
        False
        """
        if not self.libraries:
            return True
        for path in loaded:
            name = str(path or "").replace("\\", "/").rsplit("/", 1)[-1]
            if any(name == stem or name.startswith(stem + ".") for stem in self.libraries):
                return True
        return False


class MatrixType(namedtuple("MatrixType",
                            "family scalar shape layout offset kind elements members pointer "
                            "rule declared", defaults=(MATRIX, None, None, None, None, None))):
    """Where a transform's numbers are: ``layout`` None means "decide from the numbers" (arrays).

    ``family``: the catalog family that reads it (its sub-printer's name);
    ``elements``: byte offsets of the scalars (None: contiguous from ``offset``);
    ``members``: (member path, bytes after it) per scalar, still to be resolved;
    ``pointer``: the member holding the address the scalars live at (Eigen::Map's
    m_data; an adapter may replace the name by the member's byte offset), read
    there in one read, else None (the scalars are in the value);
    ``rule``: for a type recognised by its structure (debugger_common.structure), the rule
    that matched, said in the ``matrix`` report; such a type with a ``layout`` is shown only
    when its numbers form a transform (structure.forms_transform), else None;
    ``declared``: for a type the debug info has by name only, the catalog's Declared layout
    it is read by (at the value's address, with the catalog's size), else None.
    """

    __slots__ = ()

    @property
    def count(self) -> int:  # type: ignore[override]  # the scalars', not tuple.count
        if self.elements is not None:
            return len(self.elements)
        if self.members is not None:
            return len(self.members)
        return SHAPE_COUNTS[self.shape]

    @property
    def byte_size(self) -> int:
        """Bytes from ``offset`` to the end of the last scalar."""
        size = SCALAR_SIZES[self.scalar]
        if self.elements is not None:
            return max(self.elements) + size - self.offset
        return self.count * size

    @property
    def bytes_needed(self) -> int:
        """Bytes from the value's start to the end of its last scalar: what a read must hold."""
        return self.offset + self.byte_size

    @property
    def struct_format(self) -> str:
        return "=%d%s" % (self.count, "f" if self.scalar == "float" else "d")

    @property
    def depth(self) -> str:
        """The depth range this family's projections use ("gl" or "d3d")."""
        return DEFAULT_DEPTH.get(self.family, "gl")

    @property
    def dtype(self) -> str:
        return "float32" if self.scalar == "float" else "float64"


def grid(rows: int, columns: int, layout: str, row_stride: int, column_stride: int,
         start: int = 0) -> Tuple[int, ...]:
    """Byte offsets of a rows x columns matrix's elements in ``layout`` memory order.

    Element (r, c) lives at start + r * row_stride + c * column_stride.

    >>> grid(2, 2, "column-major", 4, 16)
    (0, 4, 16, 20)
    """
    if layout == COLUMN_MAJOR:
        return tuple(start + r * row_stride + c * column_stride
                     for c in range(columns) for r in range(rows))
    return tuple(start + r * row_stride + c * column_stride
                 for r in range(rows) for c in range(columns))


def strided(family: Optional[str], scalar: str, shape: Sequence[int], layout: str,
            row_stride: int, column_stride: int, start: int = 0) -> MatrixType:
    """A matrix whose rows or columns are padded; contiguous ones keep ``elements`` None."""
    rows, columns = shape
    size = SCALAR_SIZES[scalar]
    packed = (row_stride, column_stride) == ((size, rows * size) if layout == COLUMN_MAJOR
                                             else (columns * size, size))
    elements = None if packed else grid(rows, columns, layout, row_stride, column_stride, start)
    return MatrixType(family, scalar, shape, layout, start, MATRIX, elements)


# PLANAR's element order: (row, column) of m00, m10, m01, m11, m02, m12, then m20, m21, m22
PLANAR_PLACES = ((0, 0), (1, 0), (0, 1), (1, 1), (0, 2), (1, 2), (2, 0), (2, 1), (2, 2))


def planar_elements(scalar: str, rows: int, layout: str, start: int = 0) -> Tuple[int, ...]:
    """Byte offsets, in PLANAR's order, of a 2D affine stored as ``rows`` x 3 in ``layout``
    (2: six scalars, the bottom row (0, 0, 1) implied; 3: all nine).

    >>> planar_elements("float", 2, "column-major")
    (0, 4, 8, 12, 16, 20)
    """
    size = SCALAR_SIZES[scalar]
    if layout == COLUMN_MAJOR:
        return tuple(start + (column * rows + row) * size
                     for row, column in PLANAR_PLACES[:3 * rows])
    return tuple(start + (row * 3 + column) * size for row, column in PLANAR_PLACES[:3 * rows])


def quaternion_elements(order: str, scalar: str, start: int = 0) -> Tuple[int, ...]:
    """Byte offsets of (w, x, y, z) for components stored in ``order`` ("xyzw" or "wxyz").

    >>> quaternion_elements("xyzw", "float")
    (12, 0, 4, 8)
    """
    size = SCALAR_SIZES[scalar]
    return tuple(start + order.index(axis) * size for axis in "wxyz")


def resolve(matrix_type: Optional[MatrixType],
            member_offset: MemberOffset) -> Optional[MatrixType]:
    """``matrix_type`` with its ``members`` turned into ``elements``, or, when a member is
    missing: None for a catalog type (a name it knows, with another body), the
    ``unresolved`` marker type naming the member for a user registration (whose
    summary says which member the type lacks).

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
            return unresolved(matrix_type, path) if matrix_type.family == USER else None
        elements.append(offsets[path] + extra)
    return matrix_type._replace(elements=tuple(elements), members=None)


def missing_member(matrix_type: MatrixType, member_offset: MemberOffset) -> Optional[str]:
    """The first member path of ``matrix_type`` that ``member_offset`` does not find, or None."""
    for path in dict.fromkeys(path for path, _ in matrix_type.members or ()):
        if member_offset(path) is None:
            return path
    return None


def unresolved(matrix_type: MatrixType, path: str) -> MatrixType:
    """The marker type for a registration naming the member ``path`` that its type lacks."""
    return MatrixType(matrix_type.family, matrix_type.scalar, None, COLUMN_MAJOR, 0, UNRESOLVED,
                      None, ((path, 0),))


def incomplete(matrix_type: MatrixType) -> MatrixType:
    """The marker type for a catalog type whose body the debug info lacks."""
    return MatrixType(matrix_type.family, matrix_type.scalar or "float", None, COLUMN_MAJOR, 0,
                      INCOMPLETE)


__all__ = ["Declared", "SCALAR_SIZES", "MATRIX", "QUATERNION", "TRS", "PLANAR", "ROTATOR", "INCOMPLETE",
           "DUAL_QUATERNION", "RIGID", "DYNAMIC", "AXIS_ANGLE", "SINE_COSINE",
           "UNRESOLVED", "DEFAULT_DEPTH", "MatrixType", "grid", "strided", "quaternion_elements",
           "PLANAR_PLACES", "planar_elements",
           "resolve", "missing_member", "unresolved", "incomplete", "COLUMN_MAJOR", "ROW_MAJOR",
           "USER"]
