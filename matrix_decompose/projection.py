"""Projection matrices: recognising and decoding them.

A perspective frustum (glm's ``perspective*``, ``frustum*``,
``gluPerspective``, and once transposed ``D3DXMatrixPerspective*``), in the
canonical column-vector form, is::

    | sx  0   ox  0 |        sx = 2n / (r - l),  ox = -h (r + l) / (r - l)
    | 0   sy  oy  0 |        sy = 2n / (t - b),  oy = -h (t + b) / (t - b)
    | 0   0   A   B |
    | 0   0   h   0 |        h = -1 right-handed (camera looks down -z), +1 left-handed

with l, r, b, t the window at the near plane; symmetric ones (ox = oy = 0)
also read as ``fovy`` = 2 atan(1 / sy) and ``aspect`` = sy / sx.  A
negative sy is Vulkan's y flip (``proj[1][1] *= -1``), decoded and flagged
``y-flipped``.  A and B encode near and far, and how they do depends on the
clip-space depth range:

* ``gl``  -- OpenGL, depth in [-1, 1]: A = -(f+n)/(f-n), B = -2fn/(f-n);
* ``d3d`` -- Direct3D and Vulkan, depth in [0, 1]: A = f/(n-f), B = fn/(n-f)

(right-handed; a left-handed matrix negates A).  Reversed-Z swaps n and f
in A and B.  Both readings are tried: when only one gives a valid frustum
(0 < near < far, far possibly infinite) it is the result, whatever depth is
set; when both do, the set depth is used and the result says it was
assumed.  A far plane is infinite only when A is within its own rounding of
the infinite limit; otherwise it is finite and printed with the digits the
stored numbers carry (``near_digits``/``far_digits``).
"""

from __future__ import annotations

import math

TYPE_CHECKING = False  # typing for the type checker only (see layout)
if TYPE_CHECKING:
    from typing import Any, Dict, List, Optional

    from .layout import Rows

    # decoded parameters: "type" and, by type, the numbers and flags ``decode`` lists
    Parameters = Dict[str, Any]

DEPTH_RANGES = {"gl": "OpenGL depth [-1, 1]", "d3d": "Direct3D/Vulkan depth [0, 1]"}


def normalize_depth(name: object) -> str:
    """Return ``"gl"`` or ``"d3d"`` for ``name``; raise ValueError if unknown."""
    key = str(name).strip().lower()
    key = {"opengl": "gl", "no": "gl", "directx": "d3d", "vulkan": "d3d", "zo": "d3d",
           "dx": "d3d"}.get(key, key)
    if key not in DEPTH_RANGES:
        raise ValueError("unknown depth range %r (expected gl or d3d)" % (name,))
    return key


def _planes(a_rh, b, depth):
    """Near and far as the formulas give them, before any reversed-Z swap (inf allowed)."""
    if depth == "gl":
        # A = -(f+n)/(f-n), B = -2fn/(f-n)  =>  n = B/(A-1), f = B/(A+1)
        near_den, far_den = a_rh - 1.0, a_rh + 1.0
    else:
        # A = f/(n-f), B = fn/(n-f)  =>  n = B/A, f = B/(A+1)
        near_den, far_den = a_rh, a_rh + 1.0
    # a zero denominator is the limit of a plane moving out to infinity
    near = b / near_den if near_den != 0.0 else math.inf
    far = b / far_den if far_den != 0.0 else math.inf
    return near, far


def _depth_reading(a_rh, b, depth, roundoff):
    """(near, far, reversed_z, near_digits, far_digits) of one depth reading, or None when it
    is no frustum (0 < near < far, far may be infinite)."""
    # an infinite plane shows as A within its own rounding of the limit; snap it
    if depth == "gl" and abs(abs(a_rh) - 1.0) <= 2.0 * roundoff:
        a_rh = math.copysign(1.0, a_rh)
    elif depth == "d3d" and abs(a_rh + 1.0) <= 2.0 * roundoff:
        a_rh = -1.0
    near, far = _planes(a_rh, b, depth)
    near_digits, far_digits = _plane_digits(a_rh, depth, roundoff)
    reversed_z = near > far
    if reversed_z:
        near, far = far, near
        near_digits, far_digits = far_digits, near_digits
    if not (0.0 < near < far) or math.isinf(near):
        return None
    return near, far, reversed_z, near_digits, far_digits


def decode(rows: Rows, depth: str = "gl", tolerance: float = 1e-9,
           roundoff: float = 2.0 ** -53) -> Optional[Parameters]:
    """Return the decoded parameters of a perspective frustum, or None.

    ``rows`` is the canonical 4x4.  The dict has ``type`` ("perspective"),
    ``left``, ``right``, ``bottom``, ``top`` (the window at the near plane),
    ``near``, ``far`` (``math.inf`` for an infinite far plane), ``fovy``
    (degrees) when it is symmetric in y and ``aspect`` when symmetric in
    both (else None), ``handedness`` (``"right"``/``"left"``), ``depth`` and
    ``depth_assumed`` (True when the other depth range reads a valid frustum
    too), ``reversed_z``, ``infinite_far``, ``y_flipped``, and
    ``near_digits`` / ``far_digits``: the significant digits the stored
    numbers can carry for each plane (``roundoff`` is their unit roundoff;
    far planes of float32 matrices are ill-conditioned: A + 1 is small, so
    few of far's digits are real).
    """
    (sx, m01, ox, m03), (m10, sy, oy, m13), (m20, m21, a, b), (m30, m31, h, m33) = rows
    scale = max(abs(sx), abs(sy), abs(a), abs(b), 1.0)
    limit = tolerance * scale
    if max(abs(m01), abs(m03), abs(m10), abs(m13), abs(m20), abs(m21), abs(m30), abs(m31),
           abs(m33)) > limit:
        return None
    if abs(abs(h) - 1.0) > tolerance or sx <= 0.0 or sy == 0.0 or b == 0.0:
        return None
    handedness = "right" if h < 0.0 else "left"
    sign = -1.0 if h < 0.0 else 1.0
    chosen = _chosen_depth(a if h < 0.0 else -a, b, depth, roundoff)
    if chosen is None:
        return None
    depth, assumed, (near, far, reversed_z, near_digits, far_digits) = chosen
    y_flipped = sy < 0.0
    if y_flipped:
        sy = -sy
    ox = 0.0 if -tolerance <= ox <= tolerance else -sign * ox
    oy = 0.0 if -tolerance <= oy <= tolerance else -sign * oy
    symmetric_y = oy == 0.0
    left, right = (ox - 1.0) * near / sx, (ox + 1.0) * near / sx
    bottom, top = (oy - 1.0) * near / sy, (oy + 1.0) * near / sy
    if not (-math.inf < left < right < math.inf and -math.inf < bottom < top < math.inf):
        return None  # a window beyond the float range (or none): not a frustum to show
    return {
        "type": "perspective",
        "left": left,
        "right": right,
        "bottom": bottom,
        "top": top,
        "fovy": math.degrees(2.0 * math.atan(1.0 / sy)) if symmetric_y else None,
        "aspect": sy / sx if symmetric_y and ox == 0.0 else None,
        "near": near,
        "far": far,
        "handedness": handedness,
        "depth": depth,
        "depth_assumed": assumed,
        "reversed_z": reversed_z,
        "infinite_far": math.isinf(far),
        "y_flipped": y_flipped,
        "near_digits": near_digits,
        "far_digits": far_digits,
    }


def _chosen_depth(a_rh, b, depth, roundoff):
    """(the depth range read, whether it is assumed, its reading) of a frustum whose
    right-handed depth row is ``a_rh``, ``b``: ``depth`` where it reads a valid frustum (then
    assumed when the other range does too), else the other range; None where neither does."""
    readings = {name: _depth_reading(a_rh, b, name, roundoff) for name in DEPTH_RANGES}
    other = "d3d" if depth == "gl" else "gl"
    if readings[depth] is None:
        return None if readings[other] is None else (other, False, readings[other])
    return depth, readings[other] is not None, readings[depth]


def _plane_digits(a_rh, depth, roundoff):
    """Significant digits of (near, far) that survive A's rounding, as the formulas divide by
    A - 1 and A + 1 (gl) or A and A + 1 (d3d)."""
    denominators = (a_rh - 1.0, a_rh + 1.0) if depth == "gl" else (a_rh, a_rh + 1.0)
    digits = []
    for denominator in denominators:
        if denominator == 0.0:
            digits.append(17)  # an infinite plane, snapped exactly
            continue
        relative_error = roundoff * (2.0 + abs(a_rh) / abs(denominator))
        digits.append(max(1, min(17, int(-math.log10(relative_error))))
                      if relative_error < math.inf else 1)
    return tuple(digits)


def _depth_terms(near, far, depth, reversed_z):
    """(A, B) of a right-handed frustum (glm's formulas); ``far`` may be inf."""
    if reversed_z:
        near, far = far, near
    if depth == "gl":
        if math.isinf(far):
            return -1.0, -2.0 * near
        if math.isinf(near):
            return 1.0, 2.0 * far
        return -(far + near) / (far - near), -2.0 * far * near / (far - near)
    if math.isinf(far):
        return -1.0, -near
    if math.isinf(near):
        return 0.0, far
    return far / (near - far), far * near / (near - far)


def frustum_rows(left: float, right: float, bottom: float, top: float, near: float, far: float,
                 handedness: str = "right", depth: str = "gl", reversed_z: bool = False,
                 y_flipped: bool = False) -> List[List[float]]:
    """Build the canonical 4x4 frustum (glm's ``frustum`` formulas); ``far`` may be inf."""
    h = -1.0 if handedness == "right" else 1.0
    a_rh, b = _depth_terms(near, far, depth, reversed_z)
    sy = 2.0 * near / (top - bottom)
    return [[2.0 * near / (right - left), 0.0, -h * (right + left) / (right - left), 0.0],
            [0.0, -sy if y_flipped else sy, -h * (top + bottom) / (top - bottom), 0.0],
            [0.0, 0.0, a_rh if h < 0.0 else -a_rh, b],
            [0.0, 0.0, h, 0.0]]


def rebuild(params: Parameters) -> List[List[float]]:
    """The canonical 4x4 of decoded parameters (as ``decode`` returns them)."""
    return frustum_rows(params["left"], params["right"], params["bottom"], params["top"],
                        params["near"], params["far"], params["handedness"], params["depth"],
                        params["reversed_z"], params["y_flipped"])


def decode_orthographic(rows: Rows, handedness: str, depth: str,
                        roundoff: float = 2.0 ** -53) -> Parameters:
    """The parameters of an orthographic matrix (glm's ``ortho*``, ``D3DXMatrixOrtho*``):
    diagonal linear part, m00 = 2/(r-l), m03 = -(r+l)/(r-l), m11 = 2/(t-b), m13 likewise, and
    in depth ``gl`` m22 = -+2/(f-n), m23 = -(f+n)/(f-n); in ``d3d`` m22 = -+1/(f-n),
    m23 = -n/(f-n) (minus right-handed).  Returns the dict, ``type`` "orthographic", with
    ``near_digits``/``far_digits`` as ``decode`` gives them."""
    (m00, _, _, m03), (_, m11, _, m13), (_, _, m22, m23), _ = rows
    depth_span = (2.0 if depth == "gl" else 1.0) / abs(m22)  # f - n
    if depth == "gl":
        near = depth_span * (-m23 - 1.0) / 2.0
        conditions = (abs(m23) / max(abs(m23 + 1.0), 1e-300),
                      abs(m23) / max(abs(m23 - 1.0), 1e-300))
    else:
        near = -m23 * depth_span
        conditions = (1.0, (abs(near) + depth_span) / max(abs(near + depth_span), 1e-300))
    near_digits, far_digits = (max(1, min(17, int(-math.log10(roundoff * (2.0 + condition)))))
                               for condition in conditions)
    return {"type": "orthographic", "near_digits": near_digits, "far_digits": far_digits,
            "left": (-m03 - 1.0) / m00, "right": (1.0 - m03) / m00,
            "bottom": (-m13 - 1.0) / m11, "top": (1.0 - m13) / m11, "near": near,
            "far": near + depth_span, "handedness": handedness, "depth": depth,
            "depth_assumed": True}


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _length(a):
    return math.sqrt(_dot(a, a))


def decode_view_projection(rows: Rows, depth: str = "gl", tolerance: float = 1e-9,
                           roundoff: float = 2.0 ** -53) -> Optional[Parameters]:
    """M = P . V with P a frustum (as ``decode`` reads) and V a rigid view matrix [R | t]:
    the dict of P's parameters with ``type`` "view-projection" and the camera's ``eye``
    (-R^T t), ``forward`` (where it looks, world space) and ``up`` -- or None.

    P . V has bottom row h (R's third row, t_z) with |R's third row| = 1, rows 0 and 1
    sx R0 + ox R2 and sy R1 + oy R2, row 2 A R2 (+ B in the corner).
    """
    bottom = rows[3]
    for h in (-1.0, 1.0):
        third = [value / h for value in bottom[:3]]
        if abs(_length(third) - 1.0) > 8.0 * tolerance:
            return None
        split = _view_rows(rows, third, tolerance)
        if split is None:
            return None
        (ox, sx, first), (oy, sy, second), a = split
        cross = (first[1] * second[2] - first[2] * second[1],
                 first[2] * second[0] - first[0] * second[2],
                 first[0] * second[1] - first[1] * second[0])
        if _dot(cross, third) < 0.0:
            continue  # the other handedness makes R proper
        t_z = bottom[3] / h
        t_x = (rows[0][3] - ox * t_z) / sx
        t_y = (rows[1][3] - oy * t_z) / sy
        b = rows[2][3] - a * t_z
        if b == 0.0 or not all(-math.inf < v < math.inf for v in (a, b, t_x, t_y, t_z, sx, sy)):
            return None
        # A and B are sums of products of stored numbers: their rounding grows with the
        # cancellation in B = m23 - A t_z (and a few units for the products)
        derived = 4.0 * roundoff * max(1.0, (abs(rows[2][3]) + abs(a * t_z)) / abs(b))
        params = decode([[sx, 0.0, ox, 0.0], [0.0, sy, oy, 0.0], [0.0, 0.0, a, b],
                         [0.0, 0.0, h, 0.0]], depth, tolerance, derived)
        if params is None:
            return None
        eye = tuple(-(first[i] * t_x + second[i] * t_y + third[i] * t_z) for i in range(3))
        forward = tuple(h * value for value in third)  # -R2 right-handed, +R2 left-handed
        params.update(type="view-projection", eye=eye, forward=forward, up=tuple(second),
                      view=[first + [t_x], second + [t_y], third + [t_z], [0.0, 0.0, 0.0, 1.0]])
        return params
    return None


def _view_rows(rows, third, tolerance):
    """P . V's first three rows taken apart along V's unit third row ``third``:
    ((ox, sx, R0), (oy, sy, R1), A), with R0 and R1 unit and orthogonal to ``third`` and
    each other, and row 2 A R2 -- or None where they are not."""
    parts = []
    for index in (0, 1):
        row = rows[index][:3]
        offset = _dot(row, third)
        rest = [a - offset * b for a, b in zip(row, third)]
        size = _length(rest)
        if size == 0.0:
            return None
        parts.append((offset, size, [v / size for v in rest]))
    (_, _, first), (_, _, second) = parts
    depth_row = rows[2][:3]
    a = _dot(depth_row, third)
    scale = max(abs(a), 1.0)
    if abs(_dot(first, second)) > 8.0 * tolerance or any(
            abs(value - a * axis) > 8.0 * tolerance * scale
            for value, axis in zip(depth_row, third)):
        return None
    return parts[0], parts[1], a


def decode_swapped_product(rows: Rows, tolerance: float = 1e-9) -> Optional[Parameters]:
    """M = V . P (the order swapped: projection applied first): bottom row (0, 0, +-1, 0),
    columns 0, 1 and 3 of the upper 3x4 mutually orthogonal (sx R0, sy R1, B R2).  Returns
    {"type": "view-times-projection", "fovy", "aspect"} (near and far mix with V's
    translation and are not recovered) or None."""
    columns = [[rows[r][c] for r in range(3)] for c in range(4)]
    c0, c1, c3 = columns[0], columns[1], columns[3]
    sx, sy = _length(c0), _length(c1)
    if sx == 0.0 or sy == 0.0 or _length(c3) == 0.0:
        return None
    limit = 8.0 * tolerance
    if abs(_dot(c0, c1)) > limit * sx * sy or abs(_dot(c0, c3)) > limit * sx * _length(c3) \
            or abs(_dot(c1, c3)) > limit * sy * _length(c3):
        return None
    return {"type": "view-times-projection", "fovy": math.degrees(2.0 * math.atan(1.0 / sy)),
            "aspect": sy / sx}


def multiply(left: Rows, right: Rows) -> List[List[float]]:
    """The product of two 4x4s (rows)."""
    return [[sum(left[r][k] * right[k][c] for k in range(4)) for c in range(4)]
            for r in range(4)]


def invert(rows: Rows, singular_below: float = 0.0) -> Optional[List[List[float]]]:
    """The inverse of a 4x4 (Gauss--Jordan, partial pivoting), or None if it is singular:
    a pivot of magnitude at most ``singular_below`` (0: only an exact zero)."""
    work = [list(map(float, row)) + [1.0 if r == c else 0.0 for c in range(4)]
            for r, row in enumerate(rows)]
    for column in range(4):
        pivot = max(range(column, 4), key=lambda r: abs(work[r][column]))
        if abs(work[pivot][column]) <= singular_below:
            return None
        work[column], work[pivot] = work[pivot], work[column]
        lead = work[column][column]
        work[column] = [value / lead for value in work[column]]
        for r in range(4):
            if r != column and work[r][column] != 0.0:
                factor = work[r][column]
                work[r] = [a - factor * b for a, b in zip(work[r], work[column])]
    return [row[4:] for row in work]


def decode_inverse(rows: Rows, depth: str = "gl", tolerance: float = 1e-9,
                   roundoff: float = 2.0 ** -53) -> Optional[Parameters]:
    """inverse(P), as used to unproject: its third row is (0, 0, 0, 1/h) with h = +-1 (view z
    depends on clip w alone).  The dict of P's parameters with ``type`` "inverse-perspective",
    or None."""
    (m20, m21, m22, m23) = rows[2]
    if max(abs(m20), abs(m21), abs(m22)) > tolerance or abs(abs(m23) - 1.0) > tolerance:
        return None
    inverse = invert(rows)
    if inverse is None:
        return None
    # the inverse's own rounding: a few units of the stored numbers' per operation
    params = decode(inverse, depth, 16.0 * tolerance, 8.0 * roundoff)
    if params is not None:
        params["type"] = "inverse-perspective"
    return params
