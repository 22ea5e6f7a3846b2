"""Perspective projection matrices: recognising and decoding them.

A standard (symmetric) perspective matrix, in the canonical column-vector
form, is::

    | sx  0   0   0 |        sx = 1 / (aspect * tan(fovy / 2))
    | 0   sy  0   0 |        sy = 1 / tan(fovy / 2)
    | 0   0   A   B |
    | 0   0   h   0 |        h = -1 right-handed (camera looks down -z), +1 left-handed

as written by glm's ``perspective*`` family, ``gluPerspective`` and, once
transposed, ``D3DXMatrixPerspectiveFov*``.  A and B encode near and far, and
how they do depends on the clip-space depth range:

* ``gl``  -- OpenGL, depth in [-1, 1]: A = -(f+n)/(f-n), B = -2fn/(f-n);
* ``d3d`` -- Direct3D and Vulkan, depth in [0, 1]: A = f/(n-f), B = fn/(n-f)

(right-handed; a left-handed matrix negates A).

One matrix cannot tell the two apart, so the caller chooses (default ``gl``)
and the result says which was assumed.  Reversed-Z (near and far swapped)
and an infinite far plane are recognised under either.
"""

import math

DEPTH_RANGES = {"gl": "OpenGL depth [-1, 1]", "d3d": "Direct3D/Vulkan depth [0, 1]"}


def normalize_depth(name):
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


def decode_perspective(rows, depth="gl", tolerance=1e-9, roundoff=2.0 ** -53):
    """Return the decoded parameters of a standard perspective matrix, or None.

    ``rows`` is the canonical 4x4.  The dict has ``fovy`` (degrees),
    ``aspect``, ``near``, ``far`` (``math.inf`` for an infinite far plane),
    ``handedness`` (``"right"``/``"left"``), ``depth`` (as assumed),
    ``reversed_z`` and ``infinite_far``, and ``near_digits`` / ``far_digits``:
    the significant digits the stored numbers can carry for each plane
    (``roundoff`` is their unit roundoff; far planes of float32 matrices are
    ill-conditioned: A + 1 is small, so few of far's digits are real).
    """
    (sx, m01, m02, m03), (m10, sy, m12, m13), (m20, m21, a, b), (m30, m31, h, m33) = rows
    scale = max(abs(sx), abs(sy), abs(a), abs(b), 1.0)
    limit = tolerance * scale
    if max(abs(m01), abs(m02), abs(m03), abs(m10), abs(m12), abs(m13),
           abs(m20), abs(m21), abs(m30), abs(m31), abs(m33)) > limit:
        return None
    if abs(abs(h) - 1.0) > tolerance or sx <= 0.0 or sy <= 0.0 or b == 0.0:
        return None
    handedness = "right" if h < 0.0 else "left"
    a_rh = a if h < 0.0 else -a
    # an infinite plane shows as A within rounding of its limit; snap it
    if depth == "gl" and abs(abs(a_rh) - 1.0) <= tolerance:
        a_rh = math.copysign(1.0, a_rh)
    elif depth == "d3d" and abs(a_rh + 1.0) <= tolerance:
        a_rh = -1.0
    elif depth == "d3d" and abs(a_rh) <= tolerance:
        a_rh = 0.0
    near, far = _planes(a_rh, b, depth)
    near_digits, far_digits = _plane_digits(a_rh, depth, roundoff)
    reversed_z = near > far
    if reversed_z:
        near, far = far, near
        near_digits, far_digits = far_digits, near_digits
    if not (near > 0.0 and far > 0.0) or near == far:
        return None
    return {
        "fovy": math.degrees(2.0 * math.atan(1.0 / sy)),
        "aspect": sy / sx,
        "near": near,
        "far": far,
        "handedness": handedness,
        "depth": depth,
        "reversed_z": reversed_z,
        "infinite_far": math.isinf(far),
        "near_digits": near_digits,
        "far_digits": far_digits,
    }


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
        digits.append(max(1, min(17, int(-math.log10(relative_error)))))
    return tuple(digits)


def perspective_rows(fovy, aspect, near, far, handedness="right", depth="gl", reversed_z=False):
    """Build the canonical 4x4 perspective matrix (glm's formulas); ``far`` may be inf."""
    focal = 1.0 / math.tan(math.radians(fovy) / 2.0)
    if reversed_z:
        near, far = far, near
    if depth == "gl":
        if math.isinf(far):
            a_rh, b = -1.0, -2.0 * near
        elif math.isinf(near):
            a_rh, b = 1.0, 2.0 * far
        else:
            a_rh, b = -(far + near) / (far - near), -2.0 * far * near / (far - near)
    else:
        if math.isinf(far):
            a_rh, b = -1.0, -near
        elif math.isinf(near):
            a_rh, b = 0.0, far
        else:
            a_rh, b = far / (near - far), far * near / (near - far)
    h = -1.0 if handedness == "right" else 1.0
    a = a_rh if h < 0.0 else -a_rh
    return [[focal / aspect, 0.0, 0.0, 0.0],
            [0.0, focal, 0.0, 0.0],
            [0.0, 0.0, a, b],
            [0.0, 0.0, h, 0.0]]
