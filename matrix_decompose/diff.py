"""``matrix diff A B``: the transform that takes A to B.

Two ways to say it: B . A^-1 is the change in the parent's frame (B = D . A),
A^-1 . B the change in A's own frame (B = A . D).  Each is taken apart by
``decompose`` like any matrix, its rotation also given as one angle about one
axis; the largest element difference B - A follows.  A and B may be any
two catalog types of the same shape (4x4 and Eigen's 3x4 AffineCompact both
read as the canonical 4x4); the precision of the coarser one applies.
"""

from __future__ import annotations

from .decomposition import PRECISIONS, Decomposition, decompose
from .formatting import degree_sign, display_tolerances, number, summary, triple
from .layout import COLUMN_MAJOR, memory_order
from .projection import invert, multiply

TYPE_CHECKING = False  # typing for the type checker only (see layout)
if TYPE_CHECKING:
    from typing import Any, Sequence


# an entry of a product carries the rounding of the stored numbers that entered it,
# sum_k |left[r][k]| |right[k][c]| times a few units: a change smaller than that is noise
_PRODUCT_ROUNDING_UNITS = 16


def _change(left, right, roundoff):
    """left . right, with entries within their inputs' rounding of the identity set to it.

    The product of A^-1 with a B equal to A up to float32 rounding is the identity
    plus noise of the size of A's entries' rounding; decomposing that noise would
    show a change that is not there.
    """
    product = multiply(left, right)
    for r in range(4):
        for c in range(4):
            identity = 1.0 if r == c else 0.0
            bound = _PRODUCT_ROUNDING_UNITS * roundoff * sum(
                abs(left[r][k] * right[k][c]) for k in range(4))
            if abs(product[r][c] - identity) <= bound:
                product[r][c] = identity
    return product


def _coarser(first, second):
    return first if PRECISIONS[first].tolerance >= PRECISIONS[second].tolerance else second


def _canonical_shape(result):
    return "3x3" if result.shape == (3, 3) else "4x4"


def diff_report(a: Any, b: Any, names: Sequence[str] = ("A", "B"), precision: int = 6,
                ascii: bool = False, order: str = "xyz", angles: str = "smallest") -> str:
    """The text of ``matrix diff`` for the Decompositions ``a`` and ``b``.

    Only affine A and B are multiplied, and products of affine matrices are
    affine: no depth range applies to them.
    """
    name_a, name_b = names
    refusal = _refusal(a, b, names)
    if refusal is not None:
        return refusal
    dtype = _coarser(a.dtype, b.dtype)
    digits = min(int(precision), PRECISIONS[dtype].digits)
    lines = ["matrix diff %s %s (%s, %s)" % (name_a, name_b, _canonical_shape(a), dtype),
             "  %s: %s" % (name_a, summary(a, precision, ascii)),
             "  %s: %s" % (name_b, summary(b, precision, ascii))]
    scale = max(abs(v) for row in a.matrix for v in row) or 1.0
    inverse = invert(a.matrix, 1e-12 * scale) if a.is_affine and b.is_affine else None
    if not (a.is_affine and b.is_affine):
        lines.append("  no transform between them: %s is %s" % (
            (name_a, a.kind) if not a.is_affine else (name_b, b.kind)))
    elif inverse is None:
        lines.append("  no transform between them: %s is singular (%s)" % (name_a, a.kind))
    else:
        lines += _changes(a, b, inverse, names, dtype, precision, ascii, order, angles)
    largest, (row, column) = _largest_difference(a.matrix, b.matrix)
    lines.append("  largest element difference: %s at row %d, column %d (%s - %s)" % (
        number(largest, digits), row, column, name_b, name_a))
    return "\n".join(lines)


def _refusal(a, b, names):
    """The marker when ``a`` and ``b`` cannot be compared (not two matrices of one shape)."""
    for name, reading in zip(names, (a, b)):
        if getattr(reading, "what", None) != Decomposition.what:
            return "<matrix: matrix diff takes two matrices: %s is a %s>" % (
                name, getattr(reading, "what", "reading of another kind"))
    if _canonical_shape(a) != _canonical_shape(b):
        return "<matrix: %s is %s and %s is %s: no diff between different shapes>" % (
            names[0], _canonical_shape(a), names[1], _canonical_shape(b))
    return None


def _largest_difference(rows_a, rows_b):
    """(the largest |b - a| of one element, (row, column)); a NaN difference wins."""
    largest, where = -1.0, (0, 0)
    for r in range(4):
        for c in range(4):
            difference = abs(rows_b[r][c] - rows_a[r][c])
            if difference != difference:
                return difference, (r, c)
            if difference > largest:
                largest, where = difference, (r, c)
    return largest, where


def _changes(a, b, inverse, names, dtype, precision, ascii, order, angles):
    """The report's lines for B A^-1 (in the parent's frame) and A^-1 B (in A's)."""
    name_a, name_b = names
    digits = min(int(precision), PRECISIONS[dtype].digits)
    lines = []
    for label, rows in (("%s*%s^-1 (parent frame)" % (name_b, name_a),
                         _change(b.matrix, inverse, PRECISIONS[dtype].roundoff)),
                        ("%s^-1*%s (%s's frame)" % (name_a, name_b, name_a),
                         _change(inverse, b.matrix, PRECISIONS[dtype].roundoff))):
        if _canonical_shape(a) == "3x3":
            values = [rows[r][c] for c in range(3) for r in range(3)]
        else:
            values = memory_order(rows, COLUMN_MAJOR)
        part = decompose(values, COLUMN_MAJOR, order, dtype, angles=angles)
        lines.append("  %-26s %s" % (label + ":", summary(part, precision, ascii)))
        if part.is_affine:
            axis, angle = part.axis_angle
            lines.append("  %-26s %s%s about %s" % (
                "", number(angle, digits, display_tolerances(part)[2]), degree_sign(ascii),
                triple(axis, digits, part.precision.tolerance)))
    return lines
