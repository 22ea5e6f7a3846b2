"""Taking a 4x4 transform apart: M = T . R . H . S.

The canonical matrix M acts on column vectors (p' = M . p).  Its parts:

* T -- translation, the last column ("Taking matrices apart"'s step one);
* S -- scale, the lengths of the three basis columns.  If the determinant
  is negative exactly one scale is negative ("the determinant is your
  friend"); the minus goes on the axis that leaves the smallest rotation,
  so ``glm::scale(1, 1, -1)`` reads S=(1, 1, -1) with no rotation.  Ties go
  to X, as "Taking matrices apart" does;
* H -- shear, unit upper triangular, found by Gram--Schmidt in x, y, z order
  (Graphics Gems II "unmatrix"); factors within rounding are exactly 0;
* R -- a proper rotation, reported as Euler angles in any of the 24
  conventions (see ``euler``), and as a quaternion and an axis--angle.

Which numbers are zero (the precision rules).  Every stored number carries
the rounding of its storage type, ``u`` = 2^-24 for float32 and 2^-53 for
float64.  A part is treated as zero only when it is within ``tolerance``
(float32: 16 u, about 9.5e-7; float64: 1e-13) of the magnitudes that entered
it -- never of the largest number in the matrix:

* a scale: the part of its column left after Gram--Schmidt, relative to that
  column's own length (so S=(1000, 1000, 0.01) and T=(100000, 1, 0.5) keep
  every component, and only truly dependent columns are ``degenerate``);
* a shear factor: relative to its column's length over its scale;
* a translation component: within 2 u of the length of the translation
  (rotating a stored translation by a quarter or half turn leaves up to
  1.5 u: cos(pi/2) and sin(pi) are not 0 in float -- about one step of the
  numbers at that length, so a real one-step component cannot be told from
  it; two steps and more show);
* an angle: ``tolerance`` radians; the bottom row: ``tolerance`` absolute.

Float64 data whose every number is exactly a float32 (a float matrix
converted to double) carries float32 noise, so it is read at float32
precision (``read_as`` says so).  Angles are put in their ranges after that
rounding: an outer angle within rounding of -180 degrees reads 180.

Magnitudes: any finite input decomposes.  Columns are scaled by powers of
two before any product when they would overflow, and the determinant's sign
comes from the orthonormalised columns, so 1e300 entries keep their mirror
(a scale longer than the largest double is ``inf`` with a note).

Axes with zero scale are rebuilt by cyclic cross products so R stays a
proper rotation; the result is then ``degenerate``.  A bottom row other than
(0, 0, 0, 1) is never taken apart as if affine: (0, 0, 0, w) is homogeneous
scale (divided by w, flagged ``w=``), projections are decoded (see
``projection``), all zeros read ``zero matrix``, others are ``projective``.
NaN or infinity anywhere gives ``non-finite`` and nothing else is computed.

A turn of 30 degrees about z, built from its cosine and sine (column-major):

>>> c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
>>> found = decompose([c, s, 0, 0,  -s, c, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1])
>>> found.summary()
'T=(0, 0, 0) R[xyz]=(0°, 0°, 30°) S=(1, 1, 1)'
>>> [round(angle, 9) + 0.0 for angle in found.rotation]
[0.0, 0.0, 30.0]

x negated is a mirror, read as a negative x scale:

>>> decompose([-1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]).summary()
'T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(-1, 1, 1) mirrored'
"""

from __future__ import annotations

import math
from collections import namedtuple
from math import hypot

from . import document, euler, formatting, projection
from .kinds import AFFINE, DEGENERATE, NON_FINITE, PROJECTIVE, SHAPE_COUNTS
from .layout import COLUMN_MAJOR, canonical_rows, flatten, memory_order, normalize_layout

TYPE_CHECKING = False  # typing for the type checker only (see layout)
if TYPE_CHECKING:
    from typing import Any, Iterable, List, Optional, Sequence, Tuple

    from .layout import Numbers

_new = tuple.__new__
_READERS = euler.READERS_BY_CHOICE
_DEGREES = 180.0 / math.pi



class Precision(namedtuple("Precision",
                           "name tolerance lock_tolerance digits roundoff summary_shear")):
    """How noisy numbers of one storage type are.

    ``tolerance`` (relative to the magnitudes that entered a part, see the
    module docstring) decides zero scale, zero shear, zero translation
    components and angles, and the bottom row; ``lock_tolerance`` when the
    middle Euler angle counts as at its pole (pinning the first angle there
    moves the matrix by at most this much); ``digits`` caps printed
    precision; ``roundoff`` is the unit roundoff of one stored number;
    ``summary_shear`` the largest shear factor the one-line summary leaves out (the
    report shows every one).
    """


PRECISIONS = {
    # float64 keeps a scale of 1e-6 beside 1e6 (ratio 1e-12): zeroing it would break the
    # 1e-12 round trip; rounding noise of float64 data is ~1e-16, far below either
    #
    # The summary's shear floor for float64 is float32's tolerance, 16 float32 units: libraries
    # build double transforms through float32 steps (OpenCV's Affine3<T>::rotate(Vec3) goes
    # through Affine3f), which leave a non-orthogonality of a few float32 units -- measured
    # 1.5e-9 to 3.5e-8 in cv::Affine3d -- far above float64's own rounding (1e-16), so
    # float64's tolerance would print it as a shear nobody built.  Below the floor a shear is
    # not told from such a step; it is below the summary's six printed digits too.
    "float64": Precision("float64", 1e-13, 16 * 2.0 ** -53, 17, 2.0 ** -53, 16 * 2.0 ** -24),
    # glm float chains (translate . rotate . scale, rotate . translate) measured here: shear
    # and Gram--Schmidt noise <= 3 u.  The middle angle is at its pole within tolerance, as
    # any angle is zero: poles built through glm's float quaternions (mat4_cast) leave
    # cos(middle) up to 6 u (glm::rotate and eulerAngle*: 0.73 u), and one float step off the
    # pole adds 2 u; lock_tolerance 16 u covers both twice over, in float64 too (6.2 u
    # measured).  Pinning then moves the matrix by at most about the band
    "float32": Precision("float32", 16 * 2.0 ** -24, 16 * 2.0 ** -24, 6, 2.0 ** -24,
                         16 * 2.0 ** -24),
}
_FLOAT64 = PRECISIONS["float64"]
_FLOAT32 = PRECISIONS["float32"]
_PLAIN_SEQUENCES = (list, tuple)
_FLOAT32_MAX = 3.4028234663852886e38
_FLOAT32_SPLIT = 2.0 ** 29 + 1.0  # Veltkamp: keeps the top 24 of a double's 53 bits
# columns beyond this may overflow in products; scaled by powers of two first
_HUGE = 2.0 ** 500
# Gram--Schmidt projects a column again when the first pass left less than this of it
_CANCELLED = 1e-3
# an outer angle below this (within 1e-6 of -pi) is checked against -pi's rounding
_NEAR_MINUS_PI = -math.pi + 1e-6


def is_float32_exact(values: Iterable[float]) -> bool:
    """True when every number of ``values`` is exactly a float32 (a float read as double)."""
    for value in values:
        split = value * _FLOAT32_SPLIT
        if split - (split - value) != value or not -_FLOAT32_MAX <= value <= _FLOAT32_MAX:
            return False
    return True


def precision_for(dtype: Optional[str], values: Any = None) -> Precision:
    """Return the Precision for ``dtype`` (None: float32 if ``values`` is a float32 array)."""
    if dtype is None:
        dtype = "float32" if str(getattr(values, "dtype", "")) == "float32" else "float64"
    name = {"float": "float32", "single": "float32", "f4": "float32",
            "double": "float64", "f8": "float64"}.get(dtype, dtype)
    try:
        return PRECISIONS[name]
    except KeyError:
        raise ValueError("unknown dtype %r (expected float32 or float64)" % (dtype,)) from None


class Decomposition(namedtuple("Decomposition",
                               "kind translation scale rotation order shear mirrored gimbal_lock "
                               "determinant projection warnings dtype layout shape values "
                               "rotation_matrix bad_element read_as")):
    """The parts of one matrix; immutable.

    ``translation``, ``scale``, ``shear`` (xy, xz, yz) and ``rotation``
    (degrees, in ``order``) are None for projective and non-finite input.
    ``values`` are the numbers as given, in memory order of ``layout``;
    ``matrix`` is the canonical 4x4 as rows; ``rotation_matrix`` the proper
    3x3 rotation R.  ``bad_element`` is the memory index of the first
    non-finite number.  ``read_as`` is the precision the numbers were read
    at: ``dtype``, or ``"float32"`` for float64 data that are all float32.
    ``projection`` is a dict whose ``type`` is ``"perspective"``,
    ``"orthographic"``, ``"homogeneous"`` (bottom row (0, 0, 0, w): the
    parts are those of M / w) or ``"zero"``, or None.
    """

    __slots__ = ()
    what = "matrix"  # what messages call a reading of this kind

    @property
    def matrix(self) -> Tuple[Tuple[float, ...], ...]:
        """The canonical 4x4 (column vectors) as rows."""
        return tuple(tuple(row) for row in canonical_rows(self.values, self.layout))

    @property
    def quaternion(self) -> Optional[Tuple[float, float, float, float]]:
        """(w, x, y, z), unit, w >= 0; None when there is no rotation."""
        if self.rotation_matrix is None:
            return None
        return euler.quaternion_from_matrix(self.rotation_matrix)

    @property
    def axis_angle(self) -> Optional[Tuple[Tuple[float, float, float], float]]:
        """((x, y, z), angle in degrees in [0, 180]); None when there is no rotation."""
        quaternion = self.quaternion
        if quaternion is None:
            return None
        axis, angle = euler.axis_angle_from_quaternion(quaternion)
        return axis, math.degrees(angle)

    @property
    def precision(self) -> Precision:
        return PRECISIONS[self.read_as]

    @property
    def residual(self) -> Optional[float]:
        """||M - compose(parts)|| / ||M|| (Frobenius); None for non-finite input."""
        if self.kind == NON_FINITE:
            return None
        params = self.projection
        matrix: Sequence[Sequence[float]] = self.matrix
        if self.kind == PROJECTIVE:
            if params is None:
                return None
            if params["type"] == "zero":
                return 0.0
            if params["type"] == "view-times-projection":
                return None
            rebuilt: Sequence[Sequence[float]] = projection.rebuild(params)
            if params["type"] == "inverse-perspective":
                # a decoded frustum is never singular (det = sx sy B h, none of them 0)
                rebuilt = projection.invert(rebuilt)  # type: ignore[assignment]
            if params["type"] == "view-projection":
                rebuilt = projection.multiply(rebuilt, params["view"])
            return _relative_difference(matrix, rebuilt)
        scale = self.scale
        weights = [1.0, 1.0, 1.0, 1.0]
        if not all(-math.inf < s < math.inf for s in scale):
            # a column longer than the largest double: compare every column scaled by 2^-e
            weights = [_power_of_two_below(max(abs(matrix[r][c]) for r in range(3)))
                       for c in range(3)] + [1.0]
            scale = [s * w for s, w in zip(scale, weights)]
        rebuilt = canonical_rows(compose(self.translation, self.rotation, scale, self.order,
                                         self.shear, COLUMN_MAJOR), COLUMN_MAJOR)
        w = params["w"] if params is not None and params["type"] == "homogeneous" else 1.0
        rebuilt = [[value * w for value in row] for row in rebuilt]
        matrix = [[value * weight for value, weight in zip(row, weights)] for row in matrix]
        return _relative_difference(matrix, rebuilt)

    @property
    def is_affine(self) -> bool:
        return self.kind in (AFFINE, DEGENERATE)

    # the reading protocol every kind answers: summary(precision, ascii), report(precision,
    # ascii), children() and, for a matrix, as_dict() -- each written in formatting
    summary = formatting.summary
    report = formatting.report
    children = formatting.children
    as_dict = formatting.as_dict
    document = document.matrix_document


def _power_of_two_below(value):
    """2^-e with value * 2^-e in [0.5, 1) (1 for 0; at most 2^1022 for subnormals): an exact
    rescaling."""
    return 1.0 if value == 0.0 or value != value or value == math.inf else \
        math.ldexp(1.0, min(1022, -math.frexp(value)[1]))


def _relative_difference(matrix, rebuilt):
    """Frobenius ||matrix - rebuilt|| / ||matrix||, scaled first so no square overflows."""
    largest = max(max(abs(v) for v in row) for row in matrix)
    factor = _power_of_two_below(largest)
    difference = norm = 0.0
    for row, other in zip(matrix, rebuilt):
        for a, b in zip(row, other):
            a, d = a * factor, (a - b) * factor
            difference += d * d
            norm += a * a
    return math.sqrt(difference / norm) if norm else math.sqrt(difference)


def _non_finite_result(flat, order, dtype, layout, shape):
    """The ``non-finite`` Decomposition of ``flat`` if a number is NaN or infinite, else None."""
    total = sum(flat)
    if total - total == 0.0:
        return None
    for index, value in enumerate(flat):
        if value != value or value in (math.inf, -math.inf):
            return _result(NON_FINITE, order, dtype, layout, shape, flat, dtype,
                           bad_element=index)
    return None  # only the sum overflowed


def _result(kind, order, dtype, layout, shape, flat, read_as, translation=None, scale=None,
            rotation=None, shear=None, mirrored=False, gimbal_lock=False, determinant=None,
            projection=None, warnings=(), rotation_matrix=None, bad_element=None):
    """A Decomposition built by keyword, for the rare paths."""
    return _new(Decomposition, (kind, translation, scale, rotation, order, shear, mirrored,
                                gimbal_lock, determinant, projection, warnings, dtype,
                                layout, shape, flat, rotation_matrix, bad_element, read_as))


def decompose(values: Numbers, layout: str = COLUMN_MAJOR, order: str = "xyz",
              dtype: Optional[str] = None, depth: str = "gl",
              angles: str = "smallest") -> Decomposition:
    """Take ``values`` apart into translation, rotation, scale and shear.

    ``values``: 16 numbers (4x4), 12 (Eigen's AffineCompact 3x4) or 9 (3x3),
    flat or nested, list, tuple or numpy array, in memory order of
    ``layout``.  ``dtype`` is ``"float32"`` when the numbers came from
    float32 memory (None: float32 for a float32 numpy array, else float64).
    ``depth`` is the clip-space depth range assumed for projection
    matrices, ``"gl"`` or ``"d3d"`` (used only where both readings are valid).
    ``angles`` is which of the two equivalent Euler triples to show: ``"smallest"`` (the
    smaller sum of absolute angles; a tie keeps the classic one) or ``"classic"`` (the
    middle angle in [-90, 90] or [0, 180]), see ``euler``.  The module's docstring has
    more examples.

    >>> decompose([2, 0, 0, 0,  0, 3, 0, 0,  0, 0, 4, 0,  1, 2, 3, 1]).summary()
    'T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(2, 3, 4)'
    """
    if layout != COLUMN_MAJOR:
        layout = normalize_layout(layout)
    if depth != "gl" and depth != "d3d":  # a spelling to check
        return _decompose_depth_spelled(values, layout, order, dtype, depth, angles)
    precision = _FLOAT64 if dtype is None and type(values) in _PLAIN_SEQUENCES else \
        _precision(values, dtype)
    try:
        read_angles = _READERS[angles][order]
    except KeyError:
        read_angles = euler.reader(order, euler.angle_choice(angles))  # raises with the reason
    try:  # inline: the call costs 3% of a decomposition
        flat = tuple(map(float, values))
    except TypeError:
        flat = tuple(flatten(values))
    if len(flat) == 16 and layout == COLUMN_MAJOR:  # the most common: glm, OpenGL
        shape = (4, 4)
        (m00, m10, m20, m30, m01, m11, m21, m31,
         m02, m12, m22, m32, m03, m13, m23, m33) = flat
    else:
        shape, entries = _shape_and_entries(flat, layout)
        (m00, m01, m02, m03, m10, m11, m12, m13,
         m20, m21, m22, m23, m30, m31, m32, m33) = entries
    # NaN and infinity are caught where they would show: in the bottom row, a column's
    # length, the translation (before any result but non-finite is built)
    read_as = stored = precision.name
    split = m00 * _FLOAT32_SPLIT  # a float matrix converted to double: m00 is the quick reject
    if split - (split - m00) == m00 and read_as == "float64" and is_float32_exact(flat):
        read_as, precision = "float32", _FLOAT32
    tolerance = precision.tolerance
    if not (m30 == 0.0 and m31 == 0.0 and m32 == 0.0 and m33 == 1.0) \
            and not _near_affine_row(m30, m31, m32, m33, tolerance):
        return _non_finite_result(flat, order, stored, layout, shape) or \
            _not_affine(flat, layout, order, depth, precision, shape, stored, read_as, angles)
    norm_x, norm_y, norm_z = hypot(m00, m10, m20), hypot(m01, m11, m21), hypot(m02, m12, m22)
    if not norm_x + norm_y + norm_z < _HUGE:
        return _non_finite_result(flat, order, stored, layout, shape) or \
            _huge_columns(flat, layout, order, depth, precision, stored, read_as, angles)
    total = m03 + m13 + m23
    if total - total != 0.0:  # NaN or infinity (or an overflowing sum)
        non_finite = _non_finite_result(flat, order, stored, layout, shape)
        if non_finite is not None:
            return non_finite
    x, y, z, scale, shear = _gram_schmidt(m00, m01, m02, m10, m11, m12, m20, m21, m22,
                                          norm_x, norm_y, norm_z, tolerance)
    kind, (x, y, z), scale, shear, mirrored, determinant, warnings = _rotation_and_scale(
        x, y, z, scale, shear, tolerance)
    x0, x1, x2 = x
    y0, y1, y2 = y
    z0, z1, z2 = z
    a, b, c, locked = read_angles((x0, y0, z0, x1, y1, z1, x2, y2, z2),
                                  precision.lock_tolerance, tolerance)
    # the range (-180, 180] after rounding: an outer angle within rounding of -180 reads 180
    if a < _NEAR_MINUS_PI or c < _NEAR_MINUS_PI:
        a, c = _into_range(a, tolerance), _into_range(c, tolerance)
    projected = None
    if m01 == m02 == m10 == m12 == m20 == m21 == 0.0 and len(flat) == 16:
        projected = _diagonal_projection(flat, layout, depth, precision, m00, m11, m22)
    degrees = _DEGREES
    return _new(Decomposition, (kind, (m03, m13, m23), scale,
                                (a * degrees, b * degrees, c * degrees), order, shear,
                                mirrored, locked, determinant, projected, warnings, stored,
                                layout, shape, flat,
                                ((x0, y0, z0), (x1, y1, z1), (x2, y2, z2)), None, read_as))


def _decompose_depth_spelled(values, layout, order, dtype, depth, angles):
    """``decompose`` with a depth range spelled other than "gl" or "d3d": non-finite input
    reads ``non-finite`` whatever the depth, else the spelling is checked (ValueError)."""
    if not hasattr(values, "dtype"):  # read once: an iterator is used up
        values = _numbers(values)
    found = decompose(values, layout, order, dtype, "gl", angles)
    if found.kind == NON_FINITE:
        return found
    return decompose(values, layout, order, dtype, projection.normalize_depth(depth), angles)


def _precision(values, dtype):
    """The Precision of ``values`` stored as ``dtype`` (None: float32 for a float32 numpy
    array, else float64)."""
    if dtype is None and (type(values) in _PLAIN_SEQUENCES or not hasattr(values, "dtype")):
        return _FLOAT64
    return PRECISIONS[dtype] if dtype in PRECISIONS else precision_for(dtype, values)


def _numbers(values):
    """``values``, flat or nested, as a tuple of floats."""
    try:
        return tuple(map(float, values))
    except TypeError:
        return tuple(flatten(values))


def _near_affine_row(m30, m31, m32, m33, tolerance):
    """The bottom row is (0, 0, 0, 1) within ``tolerance``."""
    return (-tolerance <= m30 <= tolerance and -tolerance <= m31 <= tolerance
            and -tolerance <= m32 <= tolerance and -tolerance <= m33 - 1.0 <= tolerance)


def _rotation_and_scale(x, y, z, scale, shear, tolerance):
    """From Gram--Schmidt's unit columns ``x, y, z`` (None where lost), ``scale`` and
    ``shear``: (kind, the rotation's columns, scale, shear, mirrored, determinant,
    warnings).  A mirror moves into the scale of one axis; a lost axis (zero scale) is
    rebuilt from the others and the kind is degenerate."""
    if x is None or y is None or z is None:
        columns, scale, warnings = _degenerate((x, y, z), scale)
        return DEGENERATE, columns, scale, shear, False, 0.0, warnings
    x0, x1, x2 = x
    y0, y1, y2 = y
    z0, z1, z2 = z
    # det M = det Q . sx sy sz: its sign from the orthonormal columns never overflows
    orientation = x0 * (y1 * z2 - y2 * z1) - y0 * (x1 * z2 - x2 * z1) + z0 * (x1 * y2 - x2 * y1)
    determinant = orientation * scale[0] * scale[1] * scale[2]
    if orientation < 0.0:
        x, y, z, scale, shear = _mirror_axis(x, y, z, scale, shear, tolerance)
        return AFFINE, (x, y, z), scale, shear, True, determinant, ()
    return AFFINE, (x, y, z), scale, shear, False, determinant, ()


def _diagonal_projection(flat, layout, depth, precision, m00, m11, m22):
    """The orthographic reading of a 4x4 whose linear part is diagonal, or None: a
    right-handed one (glm::ortho: z flipped) always; Direct3D's left-handed one
    (D3DXMatrixOrthoLH: an unmirrored T . S) under the d3d depth range."""
    if m22 < 0.0 and m00 > 0.0 and m11 != 0.0 and not m00 == abs(m11) == -m22 == 1.0:
        return _orthographic(flat, layout, "right", depth, precision, m11 > 0.0)
    if depth == "d3d" and m22 > 0.0 and m00 > 0.0 and m11 > 0.0 and not m00 == m11 == m22:
        return _orthographic(flat, layout, "left", depth, precision, True)
    return None


def _orthographic(flat, layout, handedness, depth, precision, translate_scale):
    """The orthographic reading of a diagonal-and-translation matrix, and which reading the
    summary shows (``reading``): a right-handed one reads as the projection, a left-handed
    one (any positive diagonal fits it) as the T . S it equally is.  ``translate_scale``: the
    matrix is also a rotation-free T . S (mirrored when right-handed), which the summary
    names as the other reading."""
    params = projection.decode_orthographic(canonical_rows(flat, layout), handedness, depth,
                                            precision.roundoff)
    params["reading"] = "orthographic" if handedness == "right" else "affine"
    params["also_translate_scale"] = translate_scale
    return params


def _shape_and_entries(flat, layout):
    """(the shape, M's 16 entries row by row -- a 3x4's or 3x3's missing ones those of the
    identity) of the numbers ``flat`` in ``layout``; ValueError for another count."""
    count = len(flat)
    if count == 16:
        if layout != COLUMN_MAJOR:
            return (4, 4), flat
        return (4, 4), tuple(flat[4 * column + row] for row in range(4) for column in range(4))
    if count in (12, 9):
        entries = tuple(value for row in canonical_rows(flat, layout) for value in row)
        return (3, 4) if count == 12 else (3, 3), entries
    raise ValueError("expected 16, 12 or 9 numbers, got %d" % count)


def _gram_schmidt(m00, m01, m02, m10, m11, m12, m20, m21, m22, norm_x, norm_y, norm_z,
                  tolerance):
    """Modified Gram--Schmidt on the columns of the linear part m (their lengths ``norm_*``),
    x then y then z: columns = Q . U with U = H . S.  Returns Q's columns x, y, z (None for
    each that is zero within rounding of its length), the scale, and the shear factors xy,
    xz, yz (those within rounding 0)."""
    has_x = norm_x > 0.0
    if has_x:
        x0, x1, x2 = m00 / norm_x, m10 / norm_x, m20 / norm_x
        u_xy = x0 * m01 + x1 * m11 + x2 * m21
        y0, y1, y2 = m01 - u_xy * x0, m11 - u_xy * x1, m21 - u_xy * x2
        u_xz = x0 * m02 + x1 * m12 + x2 * m22
        z0, z1, z2 = m02 - u_xz * x0, m12 - u_xz * x1, m22 - u_xz * x2
    else:
        u_xy = u_xz = x0 = x1 = x2 = 0.0
        y0, y1, y2, z0, z1, z2 = m01, m11, m21, m02, m12, m22
    scale_y = hypot(y0, y1, y2)
    if scale_y < _CANCELLED * norm_y:  # project again ("twice is enough"; x may be 0)
        y0, y1, y2, u_xy = _project_out(y0, y1, y2, u_xy, x0, x1, x2)
        scale_y = hypot(y0, y1, y2)
    limit_y = tolerance * norm_y
    has_y = scale_y > limit_y
    if has_y:
        y0, y1, y2 = y0 / scale_y, y1 / scale_y, y2 / scale_y
        u_yz = y0 * z0 + y1 * z1 + y2 * z2
        z0, z1, z2 = z0 - u_yz * y0, z1 - u_yz * y1, z2 - u_yz * y2
    else:
        scale_y = u_xy = u_yz = 0.0
    scale_z = hypot(z0, z1, z2)
    if scale_z < _CANCELLED * norm_z:
        z0, z1, z2, u_xz = _project_out(z0, z1, z2, u_xz, x0, x1, x2)  # x may be 0
        if has_y:
            z0, z1, z2, u_yz = _project_out(z0, z1, z2, u_yz, y0, y1, y2)
        scale_z = hypot(z0, z1, z2)
    limit_z = tolerance * norm_z
    has_z = scale_z > limit_z
    if has_z:
        z0, z1, z2 = z0 / scale_z, z1 / scale_z, z2 / scale_z
    else:
        scale_z = u_xz = u_yz = 0.0
    # a shear factor u / s is zero within rounding of its column: |u| <= tol * |column|
    shear = (u_xy / scale_y if u_xy > limit_y or u_xy < -limit_y else 0.0,
             u_xz / scale_z if u_xz > limit_z or u_xz < -limit_z else 0.0,
             u_yz / scale_z if u_yz > limit_z or u_yz < -limit_z else 0.0)
    return ((x0, x1, x2) if has_x else None, (y0, y1, y2) if has_y else None,
            (z0, z1, z2) if has_z else None, (norm_x if has_x else 0.0, scale_y, scale_z), shear)


def _project_out(v0, v1, v2, u, a0, a1, a2):
    """Gram--Schmidt's second pass where the first cancelled: v less its part along the unit
    a, and that part added to the factor u."""
    again = a0 * v0 + a1 * v1 + a2 * v2
    return v0 - again * a0, v1 - again * a1, v2 - again * a2, u + again


def _into_range(angle, tolerance):
    return math.pi if angle <= -math.pi + tolerance else angle


def _mirror_axis(x, y, z, scale, shear, tolerance):
    """Q has det -1: negate the axis whose diagonal entry is smallest, which leaves the
    largest trace, i.e. the smallest rotation angle.  Returns the new x, y, z, scale, shear."""
    shear_xy, shear_xz, shear_yz = shear
    scale_x, scale_y, scale_z = scale
    axis = 0
    if y[1] < x[0] - tolerance:
        axis = 1
    if z[2] < (x[0], y[1])[axis] - tolerance:
        axis = 2
    if axis == 0:
        x, scale_x = tuple(-v for v in x), -scale_x
        shear_xy, shear_xz = -shear_xy, -shear_xz
    elif axis == 1:
        y, scale_y = tuple(-v for v in y), -scale_y
        shear_xy, shear_yz = -shear_xy, -shear_yz
    else:
        z, scale_z = tuple(-v for v in z), -scale_z
        shear_xz, shear_yz = -shear_xz, -shear_yz
    return x, y, z, (scale_x, scale_y, scale_z), (shear_xy, shear_xz, shear_yz)


def _degenerate(axes, scale):
    """Zero scale on the axes that are None: (the proper rotation's columns rebuilt from the
    orthonormal ``axes`` left, the scale, the warning that says which)."""
    scale = list(scale)
    basis = _rebuild_basis(axes, scale)
    missing = [name for name, axis in zip("xyz", axes) if axis is None]
    if len(missing) == 1:
        warning = "zero scale on axis %s: its direction is rebuilt from the other two" % missing[0]
    else:
        warning = ("zero scale on axes %s: the turn about the remaining axis is arbitrary"
                   % " and ".join(missing))
    return basis, tuple(scale), (warning,)


_SHAPES = {count: shape for shape, count in SHAPE_COUNTS.items()}


def _affine_part(rows, order, precision, depth, angles):
    """The decomposition of the affine matrix whose top three rows are ``rows``."""
    return decompose(memory_order(list(rows) + [[0.0, 0.0, 0.0, 1.0]], COLUMN_MAJOR),
                     order=order, dtype=precision.name, depth=depth, angles=angles)


def _as_given(part, flat, layout, stored, read_as, **parts):
    """``part``, taken from a matrix derived from ``flat``, reported as ``flat``'s."""
    return part._replace(values=flat, layout=layout, shape=_SHAPES[len(flat)], dtype=stored,
                         read_as=read_as, **parts)


def _huge_columns(flat, layout, order, depth, precision, stored, read_as, angles):
    """Columns long enough to overflow a product: take apart M . D with D = 2^-e per column
    (exact), whose shear and rotation are M's; only the scales take D back."""
    rows = canonical_rows(flat, layout)
    weights = [_power_of_two_below(max(abs(rows[r][c]) for r in range(3))) for c in range(3)]
    scaled = [[rows[r][c] * weights[c] for c in range(3)] + [rows[r][3]] for r in range(3)]
    part = _affine_part(scaled, order, precision, depth, angles)
    scale = tuple(s / w for s, w in zip(part.scale, weights))
    determinant = part.determinant
    for weight in weights:
        determinant /= weight
    warnings = part.warnings
    overflowing = [axis for axis, s in zip("xyz", scale) if s in (math.inf, -math.inf)]
    if overflowing:
        warnings += ("scale on axis %s is beyond the largest double (shown as inf)"
                     % " and ".join(overflowing),)
    params = part.projection
    if params is not None and params["type"] == "orthographic":
        params = dict(params, **projection.decode_orthographic(rows, params["handedness"], depth,
                                                               precision.roundoff))
    return _as_given(part, flat, layout, stored, read_as, scale=scale, determinant=determinant,
                     warnings=warnings, projection=params)


def _not_affine(flat, layout, order, depth, precision, shape, stored, read_as, angles):
    """A bottom row other than (0, 0, 0, 1): homogeneous scale, a projection, all zeros, or
    just projective."""
    rows = canonical_rows(flat, layout)
    tolerance = precision.tolerance
    (m30, m31, m32, m33) = rows[3]
    homogeneous = _homogeneous(rows, flat, layout, order, depth, precision, stored, read_as,
                               angles)
    if homogeneous is not None:
        return homogeneous
    if not any(flat):
        return _result(PROJECTIVE, order, stored, layout, shape, flat, read_as,
                       determinant=0.0, projection={"type": "zero"},
                       warnings=("every number is 0",))
    params = projection.decode(rows, depth, tolerance, precision.roundoff)
    if params is None:
        params = projection.decode_view_projection(rows, depth, tolerance, precision.roundoff)
    if params is None:
        params = projection.decode_inverse(rows, depth, tolerance, precision.roundoff)
    if params is None and abs(m30) <= tolerance and abs(m31) <= tolerance and \
            abs(abs(m32) - 1.0) <= tolerance and abs(m33) <= tolerance:
        params = projection.decode_swapped_product(rows, tolerance)
        if params is not None:
            return _result(PROJECTIVE, order, stored, layout, shape, flat, read_as,
                           determinant=_determinant4(rows), projection=params,
                           warnings=("looks like view . projection: projection . view is the "
                                     "product that maps world to clip space",))
    if params is None:
        warnings = ("bottom row is not (0, 0, 0, 1): not an affine transform",)
    elif params["depth_assumed"]:
        warnings = ("depth range assumed: " + projection.DEPTH_RANGES[params["depth"]],)
    else:
        warnings = ("depth range %s: the only reading with 0 < near < far"
                    % projection.DEPTH_RANGES[params["depth"]],)
    return _result(PROJECTIVE, order, stored, layout, shape, flat, read_as,
                   determinant=_determinant4(rows), projection=params, warnings=warnings)


def _homogeneous(rows, flat, layout, order, depth, precision, stored, read_as, angles):
    """Bottom row (0, 0, 0, w), w not 0: the parts of M / w, flagged ``w=``; None when M / w
    is not affine or the bottom row is another."""
    tolerance = precision.tolerance
    m30, m31, m32, m33 = rows[3]
    if not (-tolerance <= m30 <= tolerance and -tolerance <= m31 <= tolerance
            and -tolerance <= m32 <= tolerance) or m33 == 0.0:
        return None
    part = _affine_part([[value / m33 for value in row] for row in rows[:3]], order, precision,
                        depth, angles)
    if not part.is_affine:
        return None
    return _as_given(part, flat, layout, stored, read_as,
                     projection={"type": "homogeneous", "w": m33},
                     determinant=None if part.determinant is None else _determinant4(rows))


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _rebuild_basis(axes, scale):
    """Complete the orthonormal axes that survived into a proper rotation (columns).

    One missing axis is the cross product of the other two in cyclic order.
    With two missing, R is the shortest turn taking the surviving axis from
    its own coordinate axis; if that turn would exceed 90 degrees the axis
    is flipped and its scale made negative instead (with zero scale on two
    axes the sign cannot be told from the matrix).  With none, R = I.
    """
    present = [index for index, axis in enumerate(axes) if axis is not None]
    if not present:
        return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    basis = [list(axis) if axis is not None else None for axis in axes]
    if len(present) == 1:
        index = present[0]
        axis = basis[index]
        if axis[index] < 0.0:
            axis = basis[index] = [-v for v in axis]
            scale[index] = -scale[index]
        return _shortest_turn(index, axis)
    missing = 3 - present[0] - present[1]
    basis[missing] = _cross(basis[(missing + 1) % 3], basis[(missing + 2) % 3])
    return basis


def _shortest_turn(index, axis):
    """Columns of the rotation taking coordinate axis ``index`` to the unit ``axis``.

    Rodrigues' formula with v = e x axis, cos = e . axis (here >= 0):
    R = I + [v]x + (v v^T - |v|^2 I) / (1 + cos).
    """
    unit = [0.0, 0.0, 0.0]
    unit[index] = 1.0
    vx, vy, vz = _cross(unit, axis)
    k = 1.0 / (1.0 + axis[index])
    skew = ((0.0, -vz, vy), (vz, 0.0, -vx), (-vy, vx, 0.0))
    v, norm2 = (vx, vy, vz), vx * vx + vy * vy + vz * vz
    rows = [[(1.0 - k * norm2 if r == c else 0.0) + skew[r][c] + k * v[r] * v[c]
             for c in range(3)] for r in range(3)]
    return [[rows[0][c], rows[1][c], rows[2][c]] for c in range(3)]


def _determinant4(rows):
    """det of the 4x4 ``rows``, each row scaled by a power of two first so no product
    overflows; the result may be +-inf but keeps its sign."""
    weights = [_power_of_two_below(max(abs(v) for v in row)) for row in rows]
    (a, b, c, d), (e, f, g, h), (i, j, k, l), (m, n, o, p) = [  # noqa: E741 -- the letters of the cofactor formula
        [v * w for v in row] for row, w in zip(rows, weights)]
    determinant = (a * (f * (k * p - l * o) - g * (j * p - l * n) + h * (j * o - k * n))
                   - b * (e * (k * p - l * o) - g * (i * p - l * m) + h * (i * o - k * m))
                   + c * (e * (j * p - l * n) - f * (i * p - l * m) + h * (i * n - j * m))
                   - d * (e * (j * o - k * n) - f * (i * o - k * m) + g * (i * n - j * m)))
    for weight in weights:
        if determinant == 0.0 or determinant in (math.inf, -math.inf):
            break
        determinant /= weight
    return determinant


def compose(translation: Sequence[float], rotation: Sequence[float], scale: Sequence[float],
            order: str = "xyz", shear: Sequence[float] = (0.0, 0.0, 0.0),
            layout: str = COLUMN_MAJOR) -> List[float]:
    """Return the 16 floats, in ``layout`` memory order, of M = T . R . H . S.

    ``rotation`` is three angles in degrees in ``order``; ``shear`` is
    (xy, xz, yz), the upper triangle of H.  The exact inverse of decompose.

    A quarter turn about z takes x to y and y to -x; scale 2, then the translation last
    (rounded: cos 90 degrees is 6e-17 in floating point):

    >>> [round(value, 12) + 0.0 for value in compose((1, 2, 3), (0, 0, 90), (2, 2, 2))]
    [0.0, 2.0, 0.0, 0.0, -2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 1.0, 2.0, 3.0, 1.0]
    """
    layout = normalize_layout(layout)
    radians = [math.radians(angle) for angle in rotation]
    r = euler.matrix_from_angles(radians, order)
    shear_xy, shear_xz, shear_yz = shear
    sx, sy, sz = scale
    # columns of H . S
    hs = ((sx, 0.0, 0.0), (shear_xy * sy, sy, 0.0), (shear_xz * sz, shear_yz * sz, sz))
    rows = [[r[row][0] * col[0] + r[row][1] * col[1] + r[row][2] * col[2] for col in hs]
            + [float(translation[row])] for row in range(3)]
    rows.append([0.0, 0.0, 0.0, 1.0])
    return memory_order(rows, layout)
