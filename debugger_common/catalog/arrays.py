"""Plain arrays: which C arrays and std::arrays may hold a transform, and in which layout
their numbers read as one (an array's type says nothing of its layout: the numbers decide).
"""

from __future__ import annotations

import math
import re

from matrix_decompose.kinds import SHAPE_COUNTS
from matrix_decompose.layout import COLUMN_MAJOR, ROW_MAJOR

from .model import SCALAR_SIZES, MatrixType

TYPE_CHECKING = False  # typing for the type checker only (see model)
if TYPE_CHECKING:
    from typing import Iterable, Optional, Sequence, Tuple, Union

ARRAY_FAMILY = "arrays"
ARRAY_BASES = ("std::array", "std::__1::array")
ARRAY_CLASS_PATTERNS = tuple("^" + re.escape(base) + "<.+>$" for base in ARRAY_BASES)

# plain C array dimensions that may hold a transform -> its shape: float[3][4] is the 3x4
# affine stored row by row (Vulkan's VkTransformMatrixKHR), float[3][3] a 3x3
ARRAY_SHAPES = {(16,): (4, 4), (4, 4): (4, 4), (3, 4): (3, 4), (3, 3): (3, 3)}
ARRAY_RANK = max(len(dimensions) for dimensions in ARRAY_SHAPES)  # dimensions an adapter reads


def decayed_array_dimensions(inner: Iterable[int]) -> Optional[Tuple[int, ...]]:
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
                          r"(GLfloat|GLdouble|FLOAT|DOUBLE|real|Real|Scalar|scalar|value_type|"
                          r"float32_t|float64_t|f32|f64)")
# every shape for the plain scalars and the usual typedefs (Direct3D's FLOAT[3][4], GLfloat[16]);
# a qualified element name only as a 4x4 (osg)
ARRAY_PATTERNS = tuple(_array_pattern("(%s)" % "|".join(SCALAR_SIZES), dimensions)
                       for dimensions in ARRAY_SHAPES) + \
    tuple(_array_pattern(ARRAY_ELEMENT_TYPEDEFS[1], dimensions) for dimensions in ARRAY_SHAPES) + \
    (_array_pattern(ARRAY_ELEMENT_TYPEDEFS[0], (4, 4)),) + ARRAY_CLASS_PATTERNS


def array_type(scalar: Optional[str], dimensions: Union[int, Sequence[int]]) -> Optional[MatrixType]:
    """The MatrixType for a plain C array of float or double, or None.

    ``dimensions``: the array's, e.g. (4, 4) or (16,) (16 alone means (16,)).
    """
    if dimensions == 16:
        dimensions = (16,)
    shape = ARRAY_SHAPES.get(tuple(dimensions))  # type: ignore[arg-type]  # 16 is (16,) now
    if scalar not in SCALAR_SIZES or shape is None:
        return None
    return MatrixType(ARRAY_FAMILY, scalar, shape, None, 0)


ARRAY_MODES = ("auto", "on", "off", COLUMN_MAJOR, ROW_MAJOR)


def array_layout(values: Sequence[float], mode: str = "auto",
                 tolerance: float = 1e-5) -> Optional[str]:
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
        # one zero column is zero scale on that axis (a D3D12 instance flattened): degenerate
        fits = _orthogonal_columns([[row[c] for row in rows] for c in range(3)], tolerance,
                                   zero_columns=1)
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


def assumed_layout(values: Sequence[float], layout: Optional[str], mode: str = "auto",
                   tolerance: float = 1e-5) -> bool:
    """True when ``layout`` was assumed: the numbers fit the other layout too and read
    differently there (not symmetric), and only the default chose -- the type says nothing
    (a plain array) and ``mode`` names no layout.  A rotation stored row by row (VTK's
    ``double Element[4][4]``) read column-major is its inverse: the summary must say so.

    >>> rotation = [0.0, -1.0, 0.0, 0.0,  1.0, 0.0, 0.0, 0.0,  0.0, 0.0, 1.0, 0.0,  0, 0, 0, 1]
    >>> assumed_layout(rotation, "column-major"), assumed_layout(rotation, "column-major", "row-major")
    (True, False)
    """
    if mode not in ("auto", "on") or layout is None:
        return False
    count = len(values)
    if count == 16:
        both = _is_transform_bottom_row((values[3], values[7], values[11], values[15]), tolerance) \
            and _is_transform_bottom_row(tuple(values[12:16]), tolerance)
        size = 4
    elif count == 9:
        both = _orthogonal_columns((values[0:3], values[3:6], values[6:9]), tolerance) and \
            _orthogonal_columns((values[0::3], values[1::3], values[2::3]), tolerance)
        size = 3
    else:
        return False
    if not both:
        return False
    return any(not abs(values[size * r + c] - values[size * c + r]) <= tolerance * (
        abs(values[size * r + c]) + abs(values[size * c + r]) + tolerance)
        for r in range(size) for c in range(r + 1, size))


def _orthogonal_columns(columns, tolerance, zero_columns=0):
    """True when the three columns are finite, at most ``zero_columns`` of them zero, and
    each pair is orthogonal."""
    norms = []
    for column in columns:
        norm = math.sqrt(sum(value * value for value in column))
        if norm - norm != 0.0:
            return False
        norms.append(norm)
    if norms.count(0.0) > zero_columns:
        return False
    for i, j in ((0, 1), (0, 2), (1, 2)):
        if not norms[i] or not norms[j]:
            continue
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
