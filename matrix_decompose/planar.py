"""Taking a 2D affine transform apart: M = T . R(theta) . H . S.

The canonical 3x3 acts on column vectors, (x', y', 1) = M . (x, y, 1)::

    | m00 m01 m02 |     m02, m12: translation
    | m10 m11 m12 |     columns 0 and 1: the images of the x and y axes
    | m20 m21 m22 |     (0, 0, 1) for an affine transform

Parts, as for 3D (see ``decomposition``): the x scale is the length of the
first column, theta its angle from +x, the shear H = [[1, h], [0, 1]] is
what Gram--Schmidt takes out of the second column, and the y scale is
det / sx, so a mirror puts its minus on y -- or, when that leaves a turn no
larger, on x (``scale(-1, 1)`` reads S=(-1, 1), not a 180-degree turn).  At
+-90 degrees both leave the same turn and the tie goes to x, the first axis,
as the 3D decomposition reads the same transform: swapping x and y reads
R=-90 S=(-1, 1).  A
zero x axis, or a zero y scale, makes the transform ``degenerate``.  A
bottom row other than (0, 0, 1) is ``projective`` and is not taken apart.

Input orders (the catalog's): six numbers m00, m10, m01, m11, m02, m12
(cairo's xx, yx, xy, yy, x0, y0; Qt's m11, m12, m21, m22, dx, dy), nine
with the bottom row m20, m21, m22 after them, four: x, y, sin, cos
(Box2D's b2Transform), one: an angle in radians (Eigen's Rotation2D), or two: a
translation x, y (Eigen's Translation2).
"""

from __future__ import annotations

import math
from collections import namedtuple

from . import document, formatting
from .decomposition import PRECISIONS
from .kinds import AFFINE, DEGENERATE, NON_FINITE, PROJECTIVE
from .readings import Reading

TYPE_CHECKING = False  # typing for the type checker only (see layout)
if TYPE_CHECKING:
    from typing import Iterable, Sequence, Tuple

    Rows3 = Tuple[Tuple[float, float, float], Tuple[float, float, float], Tuple[float, ...]]

_DEGREES = 180.0 / math.pi


class PlanarDecomposition(Reading, namedtuple("PlanarDecomposition",
                                              "kind values matrix translation rotation scale "
                                              "shear mirrored dtype")):
    """The parts of one 2D transform; ``rotation`` is (theta in degrees,), ``shear`` (h,).

    ``matrix``: the canonical 3x3 as rows.  Parts are None when projective or non-finite.
    """

    __slots__ = ()
    what = "2D transform"

    @property
    def is_affine(self) -> bool:
        return self.kind in (AFFINE, DEGENERATE)

    @property
    def determinant(self) -> float:
        (a, c, _), (b, d, _), _ = self.matrix
        return a * d - b * c

    summary = formatting.planar_summary
    report = formatting.planar_report
    children = formatting.planar_children
    document = document.planar_document


def canonical(values: Sequence[float]) -> Rows3:
    """The 3x3 rows of M from the 1, 2, 4, 6 or 9 numbers of a 2D transform (see the module
    doc)."""
    if len(values) == 1:  # an angle in radians
        angle = values[0]
        cosine, sine = (math.cos(angle), math.sin(angle)) if angle - angle == 0.0 else \
            (angle - angle, angle - angle)  # (inf has no cosine: NaN, read as non-finite)
        return ((cosine, -sine, 0.0), (sine, cosine, 0.0), (0.0, 0.0, 1.0))
    if len(values) == 2:  # a translation
        return ((1.0, 0.0, values[0]), (0.0, 1.0, values[1]), (0.0, 0.0, 1.0))
    if len(values) == 4:
        x, y, sine, cosine = values
        return ((cosine, -sine, x), (sine, cosine, y), (0.0, 0.0, 1.0))
    if len(values) in (6, 9):
        m00, m10, m01, m11, m02, m12 = values[:6]
        bottom = tuple(values[6:9]) if len(values) == 9 else (0.0, 0.0, 1.0)
        return ((m00, m01, m02), (m10, m11, m12), bottom)
    raise ValueError("expected 1, 2, 4, 6 or 9 numbers, got %d" % len(values))


def decompose_planar(values: Iterable[float], dtype: str = "float64") -> PlanarDecomposition:
    """Take the 2D transform ``values`` apart (see the module doc for their order)."""
    precision = PRECISIONS[dtype]
    values = tuple(float(value) for value in values)
    rows = canonical(values)
    total = sum(values)
    if total - total != 0.0 and not all(value - value == 0.0 for value in values):
        return PlanarDecomposition(NON_FINITE, values, rows, None, None, None, None, False,
                                   dtype)
    tolerance = precision.tolerance
    (a, c, tx), (b, d, ty), (p, q, w) = rows
    if not (abs(p) <= tolerance and abs(q) <= tolerance and abs(w - 1.0) <= tolerance):
        return PlanarDecomposition(PROJECTIVE, values, rows, None, None, None, None, False,
                                   dtype)
    largest = max(math.hypot(a, b), math.hypot(c, d))
    scale_x = math.hypot(a, b)
    if scale_x <= tolerance * largest or largest == 0.0:
        # no x axis: the turn is arbitrary; read y as it stands
        return PlanarDecomposition(DEGENERATE, values, rows, (tx, ty), (0.0,),
                                   (0.0, math.hypot(c, d)), (0.0,), False, dtype)
    ux, uy = a / scale_x, b / scale_x
    along = ux * c + uy * d                 # h * sy
    scale_y = (a * d - b * c) / scale_x     # signed: negative for a mirror
    kind = AFFINE if abs(scale_y) > tolerance * largest else DEGENERATE
    shear = along / scale_y if kind == AFFINE else 0.0
    if abs(shear) <= tolerance:
        shear = 0.0
    theta = math.atan2(uy, ux)
    mirrored = kind == AFFINE and scale_y < 0.0
    if mirrored:
        flipped = math.atan2(-uy, -ux)  # the minus on x instead: a half turn less
        if abs(flipped) <= abs(theta):  # a tie (+-90 degrees) to x, as in 3D
            theta, scale_x, scale_y = flipped, -scale_x, -scale_y
    return PlanarDecomposition(kind, values, rows, (tx, ty), (theta * _DEGREES,),
                               (scale_x, scale_y), (shear,), mirrored, dtype)
