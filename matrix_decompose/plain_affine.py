"""The summary of the commonest matrix, written without building its reading.

A debugger prints a std::vector of 10 000 glm::mat4 as 10 000 summary lines,
and most matrices are plain: a 4x4 whose bottom row is exactly (0, 0, 0, 1),
finite, neither mirrored nor sheared nor degenerate, away from gimbal lock and
from the diagonal matrices that may read as orthographic projections.  Their
line carries no flag, and ``plain_summary`` writes it from the same steps
``decomposition.decompose`` takes (its Gram--Schmidt and its Euler-angle
readers), leaving out what the line does not print -- the Decomposition, the
determinant, the rotation matrix, the rare branches -- at about a third of the
cost of decompose then ``formatting.summary`` (issue 21.8).  Every other
matrix gets None, and the caller takes that path: a matrix either reads here
exactly as there or not here at all (tests/core/test_plain_affine.py checks
both write the same line, character for character).
"""

from __future__ import annotations

import math
from math import hypot

from .decomposition import (_HUGE, _NEAR_MINUS_PI, PRECISIONS, _gram_schmidt,
                            is_float32_exact)
from .euler import READERS_BY_CHOICE
from .formatting import degree_sign, parts_line, summary_digits

TYPE_CHECKING = False  # typing for the type checker only: the debuggers never import it for us
if TYPE_CHECKING:
    from typing import Optional, Sequence

_FLOAT32 = PRECISIONS["float32"]
_FLOAT64 = PRECISIONS["float64"]
_DEGREES = 180.0 / math.pi


def plain_summary(entries: Sequence[float], dtype: str, order: str = "xyz",
                  angles: str = "smallest", depth: str = "gl", precision: int = 6,
                  ascii: bool = False) -> Optional[str]:
    """``decompose(...).summary(precision, ascii)`` of the 4x4 whose 16 ``entries`` are
    given column by column (m00, m10, m20, m30, m01, ...: column-major memory order) when
    that reading is plain (see the module); None for any other matrix.

    ``dtype`` is "float32" or "float64"; ``order``, ``angles`` and ``depth`` are
    decompose's.

    >>> plain_summary((2, 0, 0, 0,  0, 3, 0, 0,  0, 0, 4, 0,  1, 2, 3, 1), "float32")
    'T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(2, 3, 4)'
    >>> plain_summary((-1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1), "float32") is None
    True
    """
    (m00, m10, m20, m30, m01, m11, m21, m31,
     m02, m12, m22, m32, m03, m13, m23, m33) = entries
    if m30 != 0.0 or m31 != 0.0 or m32 != 0.0 or m33 != 1.0:
        return None  # projective, homogeneous, non-finite, or (0, 0, 0, 1) within rounding
    diagonal = m01 == 0.0 and m02 == 0.0 and m10 == 0.0 and m12 == 0.0 and m20 == 0.0 and \
        m21 == 0.0
    if diagonal and (m22 < 0.0 or depth != "gl") or depth != "gl" and depth != "d3d":
        return None  # may read as an orthographic projection; a depth decompose checks
    try:
        read_angles = READERS_BY_CHOICE[angles][order]
    except KeyError:
        return None  # decompose says what is wrong with the order or the choice
    precision_of = _FLOAT32 if dtype == "float32" else _FLOAT64
    if precision_of is _FLOAT64 and is_float32_exact(entries):
        precision_of = _FLOAT32  # a float matrix converted to double: read as float32
    norm_x, norm_y, norm_z = hypot(m00, m10, m20), hypot(m01, m11, m21), hypot(m02, m12, m22)
    total = m03 + m13 + m23
    if not norm_x + norm_y + norm_z < _HUGE or total - total != 0.0:
        return None  # non-finite, or columns long enough to overflow a product
    if diagonal and m00 > 0.0 and m11 > 0.0 and m22 > 0.0 and order[0] != order[2]:
        # translate . scale (or the identity): Gram--Schmidt keeps each column's direction
        # and length, and a Tait--Bryan reader reads no turn from the identity
        scale, rotation = (norm_x, norm_y, norm_z), (0.0, 0.0, 0.0)
    else:
        found = _scale_and_rotation(m00, m01, m02, m10, m11, m12, m20, m21, m22, norm_x,
                                    norm_y, norm_z, precision_of, read_angles)
        if found is None:
            return None
        scale, rotation = found
    return parts_line((m03, m13, m23), rotation, scale, order, False, precision_of,
                      summary_digits(precision_of, precision), degree_sign(ascii))


def _scale_and_rotation(m00, m01, m02, m10, m11, m12, m20, m21, m22, norm_x, norm_y, norm_z,
                        precision, read_angles):
    """(the scale, the Euler angles in degrees) of the linear part m (its columns' lengths
    ``norm_*``) as decompose reads them, when they are plain; None when the reading has a
    flag (degenerate, mirrored, sheared, gimbal lock) or an outer angle within rounding of
    -180 degrees."""
    tolerance = precision.tolerance
    x, y, z, scale, shear = _gram_schmidt(m00, m01, m02, m10, m11, m12, m20, m21, m22,
                                          norm_x, norm_y, norm_z, tolerance)
    if x is None or y is None or z is None:
        return None  # degenerate
    x0, x1, x2 = x
    y0, y1, y2 = y
    z0, z1, z2 = z
    if x0 * (y1 * z2 - y2 * z1) - y0 * (x1 * z2 - x2 * z1) + z0 * (x1 * y2 - x2 * y1) < 0.0:
        return None  # mirrored
    floor = precision.summary_shear
    shear_xy, shear_xz, shear_yz = shear
    if not (-floor <= shear_xy <= floor and -floor <= shear_xz <= floor and
            -floor <= shear_yz <= floor):
        return None  # sheared
    a, b, c, locked = read_angles((x0, y0, z0, x1, y1, z1, x2, y2, z2),
                                  precision.lock_tolerance, tolerance)
    if locked or a < _NEAR_MINUS_PI or c < _NEAR_MINUS_PI:
        return None  # gimbal lock, or an outer angle within rounding of -180
    return scale, (a * _DEGREES, b * _DEGREES, c * _DEGREES)
