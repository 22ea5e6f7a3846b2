"""Taking a 4x4 transform apart: M = T . R . H . S.

The canonical matrix M acts on column vectors (p' = M . p).  Its parts:

* T -- translation, the last column (the seed article's step one);
* S -- scale, the lengths of the three basis columns.  If the determinant
  is negative exactly one scale is negative ("the determinant is your
  friend"); the minus goes on the axis that leaves the smallest rotation,
  so ``glm::scale(1, 1, -1)`` reads S=(1, 1, -1) with no rotation.  Ties go
  to X, as the seed article does;
* H -- shear, unit upper triangular, found by Gram--Schmidt in x, y, z order
  (Graphics Gems II "unmatrix"); factors within tolerance are exactly 0;
* R -- a proper rotation, reported as Euler angles in any of the 24
  conventions (see ``euler``), and as a quaternion and an axis--angle.

Axes with zero scale (relative to the largest column, never an absolute
threshold) are rebuilt by cyclic cross products so R stays a proper
rotation; the result is then ``degenerate``.  A bottom row other than
(0, 0, 0, 1) is never taken apart as if affine: standard perspective
matrices are decoded (see ``projection``), others are just ``projective``.
NaN or infinity anywhere gives ``non-finite`` and nothing else is computed.

Tolerances follow the data's precision: float32 memory carries about 1e-7
relative noise, up to 1e-6 after chained products, and still reads clean.
"""

import math
from collections import namedtuple
from math import hypot

from . import euler, projection
from .layout import COLUMN_MAJOR, canonical_rows, flatten, memory_index, memory_order, \
    normalize_layout

_new = tuple.__new__
_angles_from_matrix = euler.angles_from_matrix
_DEGREES = 180.0 / math.pi

AFFINE, DEGENERATE, PROJECTIVE, NON_FINITE = "affine", "degenerate", "projective", "non-finite"


class Precision(namedtuple("Precision", "name tolerance lock_tolerance digits roundoff")):
    """How noisy numbers of one storage type are.

    ``tolerance`` (relative) decides zero scale, zero shear, the bottom row
    and which printed values are 0; ``lock_tolerance`` when the middle Euler
    angle counts as exactly at its pole; ``digits`` caps printed precision;
    ``roundoff`` is the unit roundoff of one stored number.
    """


PRECISIONS = {
    # float64 keeps a scale of 1e-6 beside 1e6 (ratio 1e-12): zeroing it would break the
    # 1e-12 round trip; rounding noise of float64 data is ~1e-16, far below either
    "float64": Precision("float64", 1e-13, 1e-13, 17, 2.0 ** -53),
    "float32": Precision("float32", 1e-5, 4e-6, 6, 2.0 ** -24),
}
_FLOAT64 = PRECISIONS["float64"]
_PLAIN_SEQUENCES = (list, tuple)


def precision_for(dtype, values=None):
    """Return the Precision for ``dtype`` (None: float32 if ``values`` is a float32 array)."""
    if dtype is None:
        dtype = "float32" if str(getattr(values, "dtype", "")) == "float32" else "float64"
    name = {"float": "float32", "single": "float32", "f4": "float32",
            "double": "float64", "f8": "float64"}.get(dtype, dtype)
    try:
        return PRECISIONS[name]
    except KeyError:
        raise ValueError("unknown dtype %r (expected float32 or float64)" % (dtype,)) from None


_FIELDS = ("kind translation scale rotation order shear mirrored gimbal_lock determinant "
           "projection warnings dtype layout shape values rotation_matrix bad_element")


class Decomposition(namedtuple("Decomposition", _FIELDS)):
    """The parts of one matrix; immutable.

    ``translation``, ``scale``, ``shear`` (xy, xz, yz) and ``rotation``
    (degrees, in ``order``) are None for projective and non-finite input.
    ``values`` are the numbers as given, in memory order of ``layout``;
    ``matrix`` is the canonical 4x4 as rows; ``rotation_matrix`` the proper
    3x3 rotation R.  ``bad_element`` is the memory index of the first
    non-finite number.
    """

    __slots__ = ()

    @property
    def matrix(self):
        """The canonical 4x4 (column vectors) as rows."""
        return tuple(tuple(row) for row in canonical_rows(self.values, self.layout))

    @property
    def quaternion(self):
        """(w, x, y, z), unit, w >= 0; None when there is no rotation."""
        if self.rotation_matrix is None:
            return None
        return euler.quaternion_from_matrix(self.rotation_matrix)

    @property
    def axis_angle(self):
        """((x, y, z), angle in degrees in [0, 180]); None when there is no rotation."""
        if self.rotation_matrix is None:
            return None
        axis, angle = euler.axis_angle_from_quaternion(self.quaternion)
        return axis, math.degrees(angle)

    @property
    def precision(self):
        return PRECISIONS[self.dtype]

    @property
    def residual(self):
        """||M - compose(parts)|| / ||M|| (Frobenius); None for non-finite input."""
        if self.kind == NON_FINITE:
            return None
        if self.kind == PROJECTIVE:
            if self.projection is None:
                return None
            rebuilt = projection.perspective_rows(**_perspective_arguments(self.projection))
        else:
            rebuilt = canonical_rows(compose(self.translation, self.rotation, self.scale,
                                             self.order, self.shear, COLUMN_MAJOR), COLUMN_MAJOR)
        matrix = self.matrix
        difference = sum((a - b) ** 2 for row, other in zip(matrix, rebuilt)
                         for a, b in zip(row, other))
        norm = sum(a * a for row in matrix for a in row)
        return math.sqrt(difference / norm) if norm else math.sqrt(difference)

    @property
    def is_affine(self):
        return self.kind in (AFFINE, DEGENERATE)

    def summary(self, precision=6, ascii=False):
        """The one-line summary shown by every debugger and the CLI."""
        from .formatting import summary
        return summary(self, precision=precision, ascii=ascii)

    def as_dict(self):
        """A JSON-ready dict of every part."""
        from .formatting import as_dict
        return as_dict(self)


def _perspective_arguments(params):
    return {key: params[key] for key in ("fovy", "aspect", "near", "far", "handedness", "depth",
                                         "reversed_z")}


def _non_finite(flat):
    for index, value in enumerate(flat):
        if value != value or value in (math.inf, -math.inf):
            return index
    return None


def decompose(values, layout=COLUMN_MAJOR, order="xyz", dtype=None, depth="gl"):
    """Take ``values`` apart into translation, rotation, scale and shear.

    ``values``: 16 numbers (4x4), 12 (Eigen's AffineCompact 3x4) or 9 (3x3),
    flat or nested, list, tuple or numpy array, in memory order of
    ``layout``.  ``dtype`` is ``"float32"`` when the numbers came from
    float32 memory (None: float32 for a float32 numpy array, else float64).
    ``depth`` is the clip-space depth range assumed for perspective
    matrices, ``"gl"`` or ``"d3d"``.

    >>> decompose([2, 0, 0, 0,  0, 3, 0, 0,  0, 0, 4, 0,  1, 2, 3, 1]).summary()
    'T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(2, 3, 4)'
    """
    if layout != COLUMN_MAJOR:
        layout = normalize_layout(layout)
    if dtype is None and (type(values) in _PLAIN_SEQUENCES or not hasattr(values, "dtype")):
        precision = _FLOAT64
    else:
        precision = PRECISIONS[dtype] if dtype in PRECISIONS else precision_for(dtype, values)
    if order not in euler.CONVENTIONS:
        euler.convention(order)  # raises with the reason
    try:
        flat = tuple(map(float, values))
    except TypeError:
        flat = tuple(flatten(values))
    count = len(flat)
    if count == 16:
        shape = (4, 4)
        if layout == COLUMN_MAJOR:
            (m00, m10, m20, m30, m01, m11, m21, m31,
             m02, m12, m22, m32, m03, m13, m23, m33) = flat
        else:
            (m00, m01, m02, m03, m10, m11, m12, m13,
             m20, m21, m22, m23, m30, m31, m32, m33) = flat
    elif count in (12, 9):
        shape = (3, 4) if count == 12 else (3, 3)
        (m00, m01, m02, m03), (m10, m11, m12, m13), (m20, m21, m22, m23), \
            (m30, m31, m32, m33) = canonical_rows(flat, layout)
    else:
        raise ValueError("expected 16, 12 or 9 numbers, got %d" % count)
    total = sum(flat)
    if total - total != 0.0:  # NaN or infinity somewhere (or an overflowing sum)
        bad = _non_finite(flat)
        if bad is not None:
            return _new(Decomposition, (NON_FINITE, None, None, None, order, None, False, False,
                                        None, None, (), precision.name, layout, shape, flat,
                                        None, bad))
    if depth != "gl":
        depth = projection.normalize_depth(depth)
    tolerance = precision.tolerance
    if not (-tolerance <= m30 <= tolerance and -tolerance <= m31 <= tolerance
            and -tolerance <= m32 <= tolerance and -tolerance <= m33 - 1.0 <= tolerance):
        rows = canonical_rows(flat, layout)
        params = projection.decode_perspective(rows, depth, tolerance, precision.roundoff)
        warnings = ("bottom row is not (0, 0, 0, 1): not an affine transform",) if params is None \
            else ("depth range assumed: " + projection.DEPTH_RANGES[depth],)
        return _new(Decomposition, (PROJECTIVE, None, None, None, order, None, False, False,
                                    _determinant4(rows), params, warnings, precision.name,
                                    layout, shape, flat, None, None))

    determinant = (m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20)
                   + m02 * (m10 * m21 - m11 * m20))
    norm_x = hypot(m00, m10, m20)
    norm_y = hypot(m01, m11, m21)
    norm_z = hypot(m02, m12, m22)
    largest = norm_x if norm_x > norm_y else norm_y
    if norm_z > largest:
        largest = norm_z
    zero_limit = tolerance * largest
    warnings = ()
    # Modified Gram--Schmidt, x then y then z: columns = Q . U with U = H . S.
    has_x = norm_x > zero_limit
    if has_x:
        scale_x = norm_x
        x0, x1, x2 = m00 / norm_x, m10 / norm_x, m20 / norm_x
        u_xy = x0 * m01 + x1 * m11 + x2 * m21
        y0, y1, y2 = m01 - u_xy * x0, m11 - u_xy * x1, m21 - u_xy * x2
        u_xz = x0 * m02 + x1 * m12 + x2 * m22
        z0, z1, z2 = m02 - u_xz * x0, m12 - u_xz * x1, m22 - u_xz * x2
    else:
        scale_x = u_xy = u_xz = 0.0
        x0 = x1 = x2 = 0.0
        y0, y1, y2, z0, z1, z2 = m01, m11, m21, m02, m12, m22
    scale_y = hypot(y0, y1, y2)
    has_y = scale_y > zero_limit
    if has_y:
        y0, y1, y2 = y0 / scale_y, y1 / scale_y, y2 / scale_y
        u_yz = y0 * z0 + y1 * z1 + y2 * z2
        z0, z1, z2 = z0 - u_yz * y0, z1 - u_yz * y1, z2 - u_yz * y2
    else:
        scale_y = u_xy = u_yz = 0.0
    scale_z = hypot(z0, z1, z2)
    has_z = scale_z > zero_limit
    if has_z:
        z0, z1, z2 = z0 / scale_z, z1 / scale_z, z2 / scale_z
    else:
        scale_z = u_xz = u_yz = 0.0

    shear_xy = u_xy / scale_y if scale_y else 0.0
    shear_xz = u_xz / scale_z if scale_z else 0.0
    shear_yz = u_yz / scale_z if scale_z else 0.0
    if -tolerance <= shear_xy <= tolerance:
        shear_xy = 0.0
    if -tolerance <= shear_xz <= tolerance:
        shear_xz = 0.0
    if -tolerance <= shear_yz <= tolerance:
        shear_yz = 0.0

    mirrored = False
    if has_x and has_y and has_z:
        kind = AFFINE
        if determinant < 0.0:
            # Q has det -1: negate the axis whose diagonal entry is smallest,
            # which leaves the largest trace, i.e. the smallest rotation angle.
            mirrored = True
            axis = 0
            if y1 < x0 - tolerance:
                axis = 1
            if z2 < (x0, y1)[axis] - tolerance:
                axis = 2
            if axis == 0:
                x0, x1, x2, scale_x = -x0, -x1, -x2, -scale_x
                shear_xy, shear_xz = -shear_xy, -shear_xz
            elif axis == 1:
                y0, y1, y2, scale_y = -y0, -y1, -y2, -scale_y
                shear_xy, shear_yz = -shear_xy, -shear_yz
            else:
                z0, z1, z2, scale_z = -z0, -z1, -z2, -scale_z
                shear_xz, shear_yz = -shear_xz, -shear_yz
        scale = (scale_x, scale_y, scale_z)
    else:
        kind = DEGENERATE
        scale = [scale_x, scale_y, scale_z]
        (x0, x1, x2), (y0, y1, y2), (z0, z1, z2) = _rebuild_basis(
            [(x0, x1, x2) if has_x else None, (y0, y1, y2) if has_y else None,
             (z0, z1, z2) if has_z else None], scale)
        scale = tuple(scale)
        missing = [axis for axis, present in zip("xyz", (has_x, has_y, has_z)) if not present]
        if len(missing) == 1:
            warnings = ("zero scale on axis %s: its direction is rebuilt from the other two"
                        % missing[0],)
        else:
            warnings = ("zero scale on axes %s: the turn about the remaining axis is arbitrary"
                        % " and ".join(missing),)
    rotation_matrix = ((x0, y0, z0), (x1, y1, z1), (x2, y2, z2))
    (a, b, c), locked = _angles_from_matrix(rotation_matrix, order, precision.lock_tolerance)
    rotation = (a * _DEGREES, b * _DEGREES, c * _DEGREES)
    return _new(Decomposition, (kind, (m03, m13, m23), scale, rotation, order,
                                (shear_xy, shear_xz, shear_yz), mirrored, locked, determinant,
                                None, warnings, precision.name, layout, shape, flat,
                                rotation_matrix, None))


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
    (a, b, c, d), (e, f, g, h), (i, j, k, l), (m, n, o, p) = rows
    return (a * (f * (k * p - l * o) - g * (j * p - l * n) + h * (j * o - k * n))
            - b * (e * (k * p - l * o) - g * (i * p - l * m) + h * (i * o - k * m))
            + c * (e * (j * p - l * n) - f * (i * p - l * m) + h * (i * n - j * m))
            - d * (e * (j * o - k * n) - f * (i * o - k * m) + g * (i * n - j * m)))


def compose(translation, rotation, scale, order="xyz", shear=(0.0, 0.0, 0.0),
            layout=COLUMN_MAJOR):
    """Return the 16 floats, in ``layout`` memory order, of M = T . R . H . S.

    ``rotation`` is three angles in degrees in ``order``; ``shear`` is
    (xy, xz, yz), the upper triangle of H.  The exact inverse of decompose.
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


def first_bad_element(result):
    """(memory index, row, column, value) of the first non-finite number, or None."""
    if result.bad_element is None:
        return None
    count = {(4, 4): 16, (3, 4): 12, (3, 3): 9}[result.shape]
    for row in range(4):
        for column in range(4):
            if memory_index(row, column, result.layout, count) == result.bad_element:
                return result.bad_element, row, column, result.matrix[row][column]
    return None
