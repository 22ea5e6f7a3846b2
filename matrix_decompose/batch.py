"""Many matrices at once: a vectorised ``decompose`` for the bulk of a scan.

numpy is imported only by ``numpy_or_reason`` and handed in as ``np``: the
package never needs it.  ``decompose_batch`` takes apart the
well-conditioned majority of a batch; every element for which any of
decompose's decisions (bottom row, zero scale, zero shear, mirror, gimbal
lock, uniform scale) lies within a factor ``MARGIN`` of its threshold, or
that is non-affine, is left ``sure=False`` for the pure-Python
``decompose`` itself, so decisions near a tolerance are always its own.
``kind_and_flags`` gives one Decomposition's kind and flags by the same
definitions.
"""

from __future__ import annotations

import math

from . import euler
from .decomposition import PRECISIONS
from .kinds import (FLAG_BITS, FLAGS, GIMBAL, MIRRORED, NON_UNIFORM, PERSPECTIVE,  # noqa: F401
                    SHEARED, kind_and_flags)

TYPE_CHECKING = False  # typing for the type checker only (see layout)
if TYPE_CHECKING:
    from typing import Any, Optional, Sequence, Tuple, Union

    # numpy and its arrays: numpy is optional (imported only by numpy_or_reason), so its
    # module and arrays go untyped here
    Array = Any

MARGIN = 8.0  # how far from a threshold the vectorised path decides alone

# the flags, and kind_and_flags (one element the pure-Python way), are in kinds: re-exported here


def numpy_or_reason() -> Tuple[Any, Optional[str]]:
    """(numpy module, None) where it imports, else (None, the one-line reason)."""
    try:
        import numpy
        numpy.frombuffer(b"\0" * 8, dtype=numpy.float64)
        return numpy, None
    except Exception as error:  # missing, or broken for this interpreter
        return None, "%s: %s" % (type(error).__name__, error)


# -- the vectorised decomposition ---------------------------------------------------

class Batch:
    """What ``decompose_batch`` found: ``sure`` elements are affine, with these parts."""

    def __init__(self, sure: Array, translation: Array, scale: Array, rotation: Array,
                 shear: Array, flags: Array) -> None:
        self.sure = sure                # bool (n,)
        self.translation = translation  # (3, n)
        self.scale = scale              # (3, n)
        self.rotation = rotation        # (3, n) degrees
        self.shear = shear              # (3, n)
        self.flags = flags              # int (n,), bits of FLAGS


def _decide(values, threshold, sure):
    """values > threshold, and clear sure where it is within MARGIN of it."""
    near = (values > threshold / MARGIN) & (values <= threshold * MARGIN)
    sure &= ~near
    return values > threshold


# norms by sqrt(a*a + b*b + c*c), which over- and underflows where decompose's hypot does
# not: elements with a column norm outside these bounds are left to decompose
_NORM_RANGE = (1e-150, 1e150)


def decompose_batch(np: Any, canonical: Sequence[Union[Array, float]], dtype: str, order: str,
                    angles: str = euler.SMALLEST) -> Batch:
    """Take ``canonical`` apart as ``decompose`` does: 16 entries, those of M in column-major
    order, each an (n,) float64 array (that entry of every element) or a float constant;
    ``angles`` the Euler triple to show (see ``euler``).

    Elements not ``sure`` (non-finite, projective, degenerate, mirrored,
    gimbal-locked, or any decision within MARGIN of its tolerance) have no
    parts here: the caller takes them apart with ``decompose``.
    """
    precision = PRECISIONS[dtype]
    tolerance, lock_tolerance = precision.tolerance, precision.lock_tolerance
    (m00, m10, m20, m30, m01, m11, m21, m31,
     m02, m12, m22, m32, m03, m13, m23, m33) = canonical
    absolute, maximum = np.abs, np.maximum
    arrays = [entry for entry in canonical if not isinstance(entry, float)]
    with np.errstate(all="ignore"):
        sure = np.isfinite(arrays[0])
        for entry in arrays[1:]:
            sure &= np.isfinite(entry)
        bottom = maximum(maximum(absolute(m30), absolute(m31)),
                         maximum(absolute(m32), absolute(m33 - 1.0)))
        sure &= bottom <= tolerance / MARGIN
        (x0, y0, z0), (x1, y1, z1), (x2, y2, z2), (norm_x, scale_y, scale_z), \
            (u_xy, u_xz, u_yz), sure = _gram_schmidt_batch(
                np, (m00, m10, m20), (m01, m11, m21), (m02, m12, m22), tolerance, sure)
        shears = []
        sheared = np.zeros(sure.shape, dtype=bool)
        for value in (u_xy / scale_y, u_xz / scale_z, u_yz / scale_z):
            nonzero = _decide(absolute(value), tolerance, sure)
            sheared |= nonzero
            shears.append(np.where(nonzero, value, 0.0))
        determinant = (m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20)
                       + m02 * (m10 * m21 - m11 * m20))
        sure &= determinant > 0.0  # mirrored: decompose picks the axis
        rotation = ((x0, y0, z0), (x1, y1, z1), (x2, y2, z2))
        triple = _angles_batch(np, rotation, order, euler.angle_choice(angles),
                               lock_tolerance, tolerance, sure)
        low = np.minimum(np.minimum(norm_x, scale_y), scale_z)  # all positive where sure
        high = maximum(maximum(norm_x, scale_y), scale_z)
        non_uniform = _decide((high - low) / high, tolerance, sure)
        flags = sheared * FLAG_BITS[SHEARED] | non_uniform * FLAG_BITS[NON_UNIFORM]
    translation = [entry if not isinstance(entry, float) else np.full(sure.shape, entry)
                   for entry in (m03, m13, m23)]
    return Batch(sure, np.stack(translation), np.stack([norm_x, scale_y, scale_z]),
                 np.degrees(np.stack(triple)), np.stack(shears), flags)


def _gram_schmidt_batch(np, x, y, z, tolerance, sure):
    """The columns ``x``, ``y``, ``z`` of every element made orthonormal, as ``decompose``'s
    Gram--Schmidt does: (rows of Q, scales, projections (xy, xz, yz), ``sure`` less the
    elements whose largest column is out of range or any column within MARGIN of zero)."""
    sqrt, maximum = np.sqrt, np.maximum
    (m00, m10, m20), (m01, m11, m21), (m02, m12, m22) = x, y, z
    norm_x = sqrt(m00 * m00 + m10 * m10 + m20 * m20)
    norm_y = sqrt(m01 * m01 + m11 * m11 + m21 * m21)
    norm_z = sqrt(m02 * m02 + m12 * m12 + m22 * m22)
    largest = maximum(maximum(norm_x, norm_y), norm_z)
    sure = sure & (largest > _NORM_RANGE[0]) & (largest < _NORM_RANGE[1])
    zero_limit = (tolerance * MARGIN) * largest
    sure &= norm_x > zero_limit
    x0, x1, x2 = m00 / norm_x, m10 / norm_x, m20 / norm_x
    u_xy = x0 * m01 + x1 * m11 + x2 * m21
    y0, y1, y2 = m01 - u_xy * x0, m11 - u_xy * x1, m21 - u_xy * x2
    u_xz = x0 * m02 + x1 * m12 + x2 * m22
    z0, z1, z2 = m02 - u_xz * x0, m12 - u_xz * x1, m22 - u_xz * x2
    scale_y = sqrt(y0 * y0 + y1 * y1 + y2 * y2)
    sure &= scale_y > zero_limit
    y0, y1, y2 = y0 / scale_y, y1 / scale_y, y2 / scale_y
    u_yz = y0 * z0 + y1 * z1 + y2 * z2
    z0, z1, z2 = z0 - u_yz * y0, z1 - u_yz * y1, z2 - u_yz * y2
    scale_z = sqrt(z0 * z0 + z1 * z1 + z2 * z2)
    sure &= scale_z > zero_limit
    z0, z1, z2 = z0 / scale_z, z1 / scale_z, z2 / scale_z
    return ((x0, y0, z0), (x1, y1, z1), (x2, y2, z2), (norm_x, scale_y, scale_z),
            (u_xy, u_xz, u_yz), sure)


def _angles_batch(np, rotation, order, choice, lock_tolerance, tolerance, sure):
    """``euler.angles_from_matrix`` on arrays, the triple ``choice`` picks and the angles put
    in range as ``decompose`` does; clears ``sure`` near gimbal lock, near that range's
    rounding edge and near a tie between the two triples."""
    plan = euler.solution(order)
    sign_n, _, is_proper, is_extrinsic, is_odd = plan[9:]
    entries = rotation[0] + rotation[1] + rotation[2]
    p, q, middle, middle_1, middle_2, num_a, num_b, den_c, den_d = (  # 9 + n: entry n negated
        None if index is None else entries[index] if index < 9 else -entries[index - 9]
        for index in plan[:9])
    cos_b = np.sqrt(p * p + q * q)  # entries of a rotation: no overflow to guard against
    pinned, s, c = np.arctan2(p, q), p / cos_b, q / cos_b
    b = np.arctan2(cos_b, middle) if is_proper else \
        np.arctan2(-middle, np.sqrt(middle_1 * middle_1 + middle_2 * middle_2))
    other = np.arctan2(sign_n * (s * num_a - c * num_b), c * den_c - s * den_d)
    a, c = (pinned, other) if is_extrinsic else (other, pinned)
    sure &= cos_b > lock_tolerance * MARGIN  # near the pole: decompose decides
    if is_odd:
        a, b, c = -a, -b, -c
        if is_proper:
            flip = b < 0.0
            b = np.where(flip, -b, b)
            a = np.where(flip, a + math.pi, a)
            c = np.where(flip, c + math.pi, c)
    a, c = _wrap(np, a), _wrap(np, c)
    if choice == euler.SMALLEST:
        a, b, c = _smallest_batch(np, a, b, c, is_proper, tolerance, sure)
    a = _half_turn(np, a, tolerance, sure)
    c = _half_turn(np, c, tolerance, sure)
    return (a, b, c) if is_extrinsic else (c, b, a)


def _smallest_batch(np, a, b, c, is_proper, tolerance, sure):
    """The triple of smaller sum of absolute angles, as ``euler``'s reader picks it (a sum
    within ``tolerance`` of the tie keeps the classic triple); near that edge, and where the
    other triple's middle angle is within rounding of -pi, not sure."""
    absolute = np.abs
    if is_proper:
        past_tie = absolute(a) + absolute(c) - (math.pi + tolerance)
    else:
        past_tie = absolute(a) + absolute(b) + absolute(c) - (1.5 * math.pi + tolerance)
    sure &= ~(absolute(past_tie) <= tolerance * MARGIN)
    other = past_tie > 0.0
    if is_proper:
        other_b = -b
    else:
        other_b = np.where(b >= 0.0, math.pi - b, -math.pi - b)
        other_b = _half_turn(np, other_b, tolerance, sure, other)
    return (np.where(other, np.where(a > 0.0, a - math.pi, a + math.pi), a),
            np.where(other, other_b, b),
            np.where(other, np.where(c > 0.0, c - math.pi, c + math.pi), c))


def _half_turn(np, angle, tolerance, sure, where=True):
    """An angle within rounding of -pi reads pi, as in ``decompose``; near that edge the
    element is not sure (only ``where`` it is used)."""
    past_minus_pi = angle + math.pi
    sure &= ~((past_minus_pi > tolerance / MARGIN) & (past_minus_pi <= tolerance * MARGIN)
              & where)
    angle[past_minus_pi <= tolerance] = math.pi
    return angle


def _wrap(np, angle):
    """Into (-pi, pi], in place (atan2's -pi, and pi + pi from a proper Euler flip)."""
    angle[angle <= -math.pi] += 2.0 * math.pi
    angle[angle > math.pi] -= 2.0 * math.pi
    return angle
