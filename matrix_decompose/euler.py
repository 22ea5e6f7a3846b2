"""Euler angle conventions: all 24 of them, in scipy's notation.

A convention is three axis letters.  Lowercase means extrinsic (rotations
about the fixed axes), uppercase intrinsic (about the rotating axes).  With
angles (a, b, c):

* extrinsic ``"xyz"`` is R = Rz(c) . Ry(b) . Rx(a): about X first, then Y,
  then Z, all fixed -- "Taking matrices apart"'s "XYZ order" (its row-vector product
  Rx.Ry.Rz, transposed to our column vectors);
* intrinsic ``"XYZ"`` is R = Rx(a) . Ry(b) . Rz(c), the same as extrinsic
  ``"zyx"`` with the angles reversed.

Twelve are Tait--Bryan (three different axes) and twelve proper Euler (first
axis repeated).  Every rotation away from the poles has two triples in each
convention: (a, b, c) and (a + 180, 180 - b, c + 180) for Tait--Bryan,
(a + 180, -b, c + 180) for proper Euler (outer angles wrapped).  Which one is
shown is the ``angles`` choice:

* ``"smallest"`` (the default, as Blender's ``mat3_normalized_to_eulO``): the
  triple with the smaller sum of absolute angles, so a turn about one axis
  reads as that one angle in every order -- a turn of 120 degrees about Y
  reads (0, 120, 0), not (180, 60, 180).  The middle angle is then in
  (-180, 180].  Sums within ``tolerance`` of each other are a tie, and a tie
  keeps the classic triple (a half turn about (1, 1, 0) reads (180, 0, 90) in
  ``xyz``, never (0, 180, -90));
* ``"classic"``: the middle angle in [-90, 90] (Tait--Bryan) or [0, 180]
  (proper Euler), the range of scipy and transforms3d.

First and third angles lie in (-180, 180] either way.

Every convention reduces to one of two canonical extrinsic ones, ``xyz`` or
``xyx``, by relabelling the axes (Shoemake's encoding: first axis, parity,
repetition, frame).  An odd relabelling is a reflection, which flips the sign
of every angle.

Gimbal lock (Tait--Bryan middle angle at +-90 degrees, proper Euler middle
angle at 0 or 180) leaves only the sum or difference of the outer angles
defined.  The user's first angle is then pinned to 0 and the whole turn is
carried by the third, as "Taking matrices apart" pins X.  The third angle is always
computed from the matrix with the first angle already removed, so the three
angles recompose the matrix to rounding error at, near and far from the
poles; the lock test only decides when to pin, and its tolerance is a few
units of the data's own precision, not a loose margin such as 0.999.
"""

from __future__ import annotations

import math
from math import atan2, hypot

TYPE_CHECKING = False  # typing for the type checker only (see layout)
if TYPE_CHECKING:
    from typing import Callable, Optional, Sequence, Tuple

    # (a, b, c, gimbal_lock) in radians from a rotation's nine entries flat by rows, the lock
    # tolerance and the tie tolerance: see ``_reader``
    AngleReader = Callable[[Tuple[float, ...], float, float], Tuple[float, float, float, bool]]
    Matrix3 = Tuple[Tuple[float, ...], ...]

_PI = math.pi
# the sum |a| + |b| + |c| of a Tait--Bryan triple above which its other triple's, 3 pi less
# that sum, is smaller
_HALF_OF_THREE_PI = 1.5 * math.pi

SMALLEST, CLASSIC = "smallest", "classic"
ANGLE_CHOICES = (SMALLEST, CLASSIC)


def angle_choice(name: object) -> str:
    """``name`` as one of ANGLE_CHOICES; raise ValueError if it is none."""
    text = str(name).strip().lower()
    if text not in ANGLE_CHOICES:
        raise ValueError("angles must be one of %s, got %r" % (", ".join(ANGLE_CHOICES), name))
    return text

AXIS_INDEX = {"x": 0, "y": 1, "z": 2}
_EVEN_PERMUTATIONS = {(0, 1, 2), (1, 2, 0), (2, 0, 1)}


class Convention(tuple):
    """A parsed Euler convention: (name, axes, extrinsic, proper, relabel, odd)."""

    __slots__ = ()

    name = property(lambda self: self[0])
    axes = property(lambda self: self[1])
    is_extrinsic = property(lambda self: self[2])
    is_proper_euler = property(lambda self: self[3])
    # axis permutation taking the canonical convention's axes to this one's,
    # for the extrinsic sequence this convention reduces to
    relabel = property(lambda self: self[4])
    is_odd = property(lambda self: self[5])


def _parse(name):
    if not isinstance(name, str) or len(name) != 3 or not (name.islower() or name.isupper()):
        raise ValueError("unknown Euler convention %r: use three of x, y, z, "
                         "lowercase for extrinsic, uppercase for intrinsic" % (name,))
    extrinsic = name.islower()
    try:
        axes = tuple(AXIS_INDEX[letter] for letter in name.lower())
    except KeyError:
        raise ValueError("unknown Euler convention %r: axes must be x, y, z" % (name,)) from None
    if axes[0] == axes[1] or axes[1] == axes[2]:
        raise ValueError("unknown Euler convention %r: consecutive axes must differ" % (name,))
    proper = axes[0] == axes[2]
    # the extrinsic sequence, in the order the rotations are applied
    sequence = axes if extrinsic else axes[::-1]
    first, middle = sequence[0], sequence[1]
    third = 3 - first - middle
    relabel = (first, middle, third)
    odd = relabel not in _EVEN_PERMUTATIONS
    return Convention((name, axes, extrinsic, proper, relabel, odd))


CONVENTIONS = {}
for _a in "xyz":
    for _b in "xyz":
        for _c in "xyz":
            if _a != _b and _b != _c:
                for _name in (_a + _b + _c, (_a + _b + _c).upper()):
                    CONVENTIONS[_name] = _parse(_name)
del _a, _b, _c, _name

TAIT_BRYAN = tuple(n for n, c in CONVENTIONS.items() if not c.is_proper_euler)
PROPER_EULER = tuple(n for n, c in CONVENTIONS.items() if c.is_proper_euler)


def convention(name: str) -> Convention:
    """Return the Convention for ``name``; raise ValueError if there is none."""
    try:
        return CONVENTIONS[name]
    except (KeyError, TypeError):
        return _parse(name)


def _wrap(angle):
    """Map an angle in radians into (-pi, pi]."""
    if angle <= -math.pi:
        angle += 2.0 * math.pi
    elif angle > math.pi:
        angle -= 2.0 * math.pi
    return angle


# How the angles come out of the canonical convention's matrix r (entries r[3 * row + column]),
# per (proper Euler, first angle pinned), as (index, sign) pairs; the extrinsic first angle or
# the intrinsic third (the user's first) is the pinned one:
#   pinned = atan2(P, Q) with (s, c) = (P, Q) / |(P, Q)|, gimbal lock when |(P, Q)| is tiny;
#   middle = atan2(-r[M], hypot(r[M1], r[M2])) for Tait--Bryan, atan2(|(P, Q)|, r[M]) for proper;
#   other = atan2(N * (s * A - c * B), c * C - s * D)  (N = -1 keeps -(x + y)'s signed zero).
# Tait--Bryan is canonical extrinsic xyz, R = Rz(c) Ry(b) Rx(a); proper Euler xyx, Rx Ry Rx.
_SOLUTIONS = {
    # (proper, pin_first): (P, Q), (M, M1, M2), N, (A, B, C, D)
    (False, True): (((7, 1.0), (8, 1.0)), (6, 0, 3), 1.0,
                    ((2, 1.0), (1, 1.0), (4, 1.0), (5, 1.0))),
    (False, False): (((3, 1.0), (0, 1.0)), (6, 7, 8), 1.0,
                     ((2, 1.0), (5, 1.0), (4, 1.0), (1, 1.0))),
    (True, True): (((1, 1.0), (2, 1.0)), (0, None, None), 1.0,
                   ((8, -1.0), (7, -1.0), (4, 1.0), (5, 1.0))),
    (True, False): (((3, 1.0), (6, -1.0)), (0, None, None), -1.0,
                    ((8, 1.0), (5, -1.0), (4, 1.0), (7, -1.0))),
}


class Solution(tuple):
    """How to read one convention's angles from a rotation's nine entries, flat by rows
    (the canonical relabelling folded into the indices; index 9 + n is entry n negated):
    see ``_SOLUTIONS``."""

    __slots__ = ()

    def __new__(cls, conv: Convention) -> Solution:
        relabel = conv.relabel

        def actual(index: Optional[int], sign: float = 1.0) -> Optional[int]:
            # the canonical entry's place in the convention's matrix
            if index is None:
                return None
            place = 3 * relabel[index // 3] + relabel[index % 3]
            return place if sign > 0.0 else 9 + place

        (p, q), middle, sign_n, (a, b, c, d) = _SOLUTIONS[conv.is_proper_euler, conv.is_extrinsic]
        places = (actual(*p), actual(*q), actual(middle[0]), actual(middle[1]), actual(middle[2]),
                  actual(*a), actual(*b), actual(*c), actual(*d))
        return tuple.__new__(cls, places + (
            sign_n, any(place is not None and place >= 9 for place in places),
            conv.is_proper_euler, conv.is_extrinsic, conv.is_odd))


SOLUTIONS = {name: Solution(conv) for name, conv in CONVENTIONS.items()}


def solution(order: str) -> Solution:
    """The Solution for convention ``order``; raise ValueError if there is none."""
    return SOLUTIONS.get(order) or Solution(convention(order))


def _reader(plan: Solution, choice: str = SMALLEST) -> AngleReader:
    """The function ``angles(r, lock_tolerance, tolerance) -> (a, b, c, gimbal_lock)``
    (radians, in the user's order) for one convention's Solution ``plan`` and angle
    ``choice``; ``r`` is the rotation's nine entries flat by rows, ``tolerance`` how close
    two sums of absolute angles are a tie (see the module docstring).

    The plan is unpacked once into the closure, so a call does no look-ups: it is
    decompose's measured hot path.  The pinned angle is always the user's first (the
    extrinsic first, the intrinsic first, which is the extrinsic sequence's last), and the
    odd relabelling and the wrap treat the first and third alike: the frame only chose the
    plan's entries.  At gimbal lock the pinned triple is kept whatever the choice.
    """
    (pole_p, pole_q, middle, middle_1, middle_2, num_a, num_b, den_c, den_d,
     sign_n, negated, is_proper, _, is_odd) = plan
    smallest = angle_choice(choice) == SMALLEST

    def angles(r, lock_tolerance, tolerance):
        if negated:
            r += tuple([-value for value in r])
        p, q = r[pole_p], r[pole_q]
        norm = hypot(p, q)
        locked = norm <= lock_tolerance
        if locked:
            a, sine, cosine = 0.0, 0.0, 1.0
        else:
            a, sine, cosine = atan2(p, q), p / norm, q / norm
        if is_proper:
            b = atan2(norm, r[middle])
        else:
            b = atan2(-r[middle], hypot(r[middle_1], r[middle_2]))
        c = atan2(sign_n * (sine * r[num_a] - cosine * r[num_b]),
                  cosine * r[den_c] - sine * r[den_d])
        if is_odd:
            a, b, c = -a, -b, -c
            if is_proper and b < 0.0:
                b = -b
                if not locked:
                    # R_i(c) R_j(-b) R_i(a) == R_i(c + pi) R_j(b) R_i(a + pi)
                    a += _PI
                    c += _PI
        if a <= -_PI or a > _PI:
            a = _wrap(a)
        if c <= -_PI or c > _PI:
            c = _wrap(c)
        if smallest and not locked:
            return _smaller_triple(a, b, c, is_proper, tolerance)
        return a, b, c, locked

    return angles


def _smaller_triple(a, b, c, is_proper, tolerance):
    """(a, b, c, False), or the other triple of the same rotation where its sum of absolute
    angles is smaller by more than ``tolerance``: (a + pi, pi - b, c + pi) for Tait--Bryan
    and (a + pi, -b, c + pi) for proper Euler (in range), which sums 3 pi less this one's
    sum, or 2 pi - 2 (|a| + |c|) more: only the sum decides."""
    outer = (a if a >= 0.0 else -a) + (c if c >= 0.0 else -c)
    if is_proper:
        if outer <= _PI + tolerance:
            return a, b, c, False
        b = -b
    elif outer + (b if b >= 0.0 else -b) > _HALF_OF_THREE_PI + tolerance:
        b = _PI - b if b >= 0.0 else -_PI - b
        if b <= -_PI + tolerance:  # within rounding of -pi reads pi, as a and c do
            b = _PI
    else:
        return a, b, c, False
    return a - _PI if a > 0.0 else a + _PI, b, c - _PI if c > 0.0 else c + _PI, False


READERS = {name: _reader(plan) for name, plan in SOLUTIONS.items()}
CLASSIC_READERS = {name: _reader(plan, CLASSIC) for name, plan in SOLUTIONS.items()}
READERS_BY_CHOICE = {SMALLEST: READERS, CLASSIC: CLASSIC_READERS}


def reader(order: str, choice: str = SMALLEST) -> AngleReader:
    """The angle reader (see ``_reader``) of convention ``order`` and angle ``choice``; raise
    ValueError if there is none."""
    found = READERS_BY_CHOICE.get(choice, {}).get(order)
    return found or _reader(solution(order), choice)


def angles_from_matrix(rotation: Sequence[Tuple[float, ...]], order: str, lock_tolerance: float,
                       tolerance: float = 0.0,
                       choice: str = SMALLEST) -> Tuple[Tuple[float, float, float], bool]:
    """Return ((a, b, c) in radians, gimbal_lock) for the proper rotation ``rotation``.

    ``rotation`` is 3x3, rows of the canonical (column-vector) matrix.  One body for every
    convention, read through its Solution (see ``_reader``).

    >>> c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    >>> (a, b, c), locked = angles_from_matrix(((c, -s, 0), (s, c, 0), (0, 0, 1)), "xyz", 1e-9)
    >>> [round(math.degrees(angle), 9) + 0.0 for angle in (a, b, c)], locked
    ([0.0, 0.0, 30.0], False)

    At the pole (y turned 90 degrees) only the sum of x and z is defined: x is pinned to 0.

    >>> rotation = matrix_from_angles([math.radians(20), math.radians(90), math.radians(10)],
    ...                               "xyz")
    >>> (a, b, c), locked = angles_from_matrix(rotation, "xyz", 1e-7)
    >>> [round(math.degrees(angle), 6) + 0.0 for angle in (a, b, c)], locked
    ([0.0, 90.0, -10.0], True)
    """
    a, b, c, locked = reader(order, choice)(rotation[0] + rotation[1] + rotation[2],
                                            lock_tolerance, tolerance)
    return (a, b, c), locked


def other_angles(rotation: Sequence[float], order: str) -> Tuple[float, float, float]:
    """The other triple, in degrees, of the rotation whose angles ``rotation`` are in
    degrees in ``order``, not at gimbal lock: (a + 180, 180 - b, c + 180) for Tait--Bryan,
    (a + 180, -b, c + 180) for proper Euler, each in (-180, 180].

    >>> other_angles((180.0, 60.0, 180.0), "xyz")
    (0.0, 120.0, 0.0)
    """
    a, b, c = rotation
    if (CONVENTIONS.get(order) or convention(order)).is_proper_euler:
        b = -b
    else:
        b = 180.0 - b if b >= 0.0 else -180.0 - b
    if b <= -180.0:
        b = 180.0
    return a - 180.0 if a > 0.0 else a + 180.0, b, c - 180.0 if c > 0.0 else c + 180.0


def _axis_rotation(axis, angle):
    cos, sin = math.cos(angle), math.sin(angle)
    if axis == 0:
        return ((1.0, 0.0, 0.0), (0.0, cos, -sin), (0.0, sin, cos))
    if axis == 1:
        return ((cos, 0.0, sin), (0.0, 1.0, 0.0), (-sin, 0.0, cos))
    return ((cos, -sin, 0.0), (sin, cos, 0.0), (0.0, 0.0, 1.0))


def matmul3(left: Sequence[Sequence[float]], right: Sequence[Sequence[float]]) -> Matrix3:
    """Product of two 3x3 matrices given as rows."""
    return tuple(
        tuple(left[r][0] * right[0][c] + left[r][1] * right[1][c] + left[r][2] * right[2][c]
              for c in range(3))
        for r in range(3))


def matrix_from_angles(angles: Sequence[float], order: str) -> Matrix3:
    """Return the 3x3 rotation (rows, column-vector convention) for ``angles`` in radians.

    A quarter turn about x takes y to z and z to -y:

    >>> rows = matrix_from_angles([math.pi / 2, 0.0, 0.0], "xyz")
    >>> [[round(value, 12) + 0.0 for value in row] for row in rows]
    [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]
    """
    conv = CONVENTIONS.get(order) or convention(order)
    first, second, third = (_axis_rotation(axis, angle) for axis, angle in zip(conv.axes, angles))
    if conv.is_extrinsic:
        return matmul3(third, matmul3(second, first))
    return matmul3(first, matmul3(second, third))


def quaternion_from_matrix(rotation: Sequence[Sequence[float]]
                           ) -> Tuple[float, float, float, float]:
    """Return the unit quaternion (w, x, y, z), w >= 0, of a proper rotation (Shepperd's method).

    A turn of 30 degrees about z is (cos 15, 0, 0, sin 15):

    >>> c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    >>> w, x, y, z = quaternion_from_matrix(((c, -s, 0), (s, c, 0), (0, 0, 1)))
    >>> half = math.radians(15)
    >>> abs(w - math.cos(half)) < 1e-15, (x, y), abs(z - math.sin(half)) < 1e-15
    (True, (0.0, 0.0), True)
    """
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = rotation
    trace = r00 + r11 + r22
    if trace >= r00 and trace >= r11 and trace >= r22:
        s = 2.0 * math.sqrt(max(1.0 + trace, 0.0))
        w, x, y, z = 0.25 * s, (r21 - r12) / s, (r02 - r20) / s, (r10 - r01) / s
    elif r00 >= r11 and r00 >= r22:
        s = 2.0 * math.sqrt(max(1.0 + r00 - r11 - r22, 0.0))
        w, x, y, z = (r21 - r12) / s, 0.25 * s, (r01 + r10) / s, (r02 + r20) / s
    elif r11 >= r22:
        s = 2.0 * math.sqrt(max(1.0 + r11 - r00 - r22, 0.0))
        w, x, y, z = (r02 - r20) / s, (r01 + r10) / s, 0.25 * s, (r12 + r21) / s
    else:
        s = 2.0 * math.sqrt(max(1.0 + r22 - r00 - r11, 0.0))
        w, x, y, z = (r10 - r01) / s, (r02 + r20) / s, (r12 + r21) / s, 0.25 * s
    if w < 0.0:
        w, x, y, z = -w, -x, -y, -z
    norm = math.sqrt(w * w + x * x + y * y + z * z)
    return (w / norm, x / norm, y / norm, z / norm)


def axis_angle_from_quaternion(quaternion: Sequence[float]
                               ) -> Tuple[Tuple[float, float, float], float]:
    """Return ((x, y, z) unit axis, angle in radians in [0, pi]); the X axis for no rotation.

    >>> half = math.radians(15)
    >>> axis, angle = axis_angle_from_quaternion((math.cos(half), 0.0, 0.0, math.sin(half)))
    >>> axis, round(math.degrees(angle), 9)
    ((0.0, 0.0, 1.0), 30.0)
    >>> axis_angle_from_quaternion((1.0, 0.0, 0.0, 0.0))
    ((1.0, 0.0, 0.0), 0.0)
    """
    w, x, y, z = quaternion
    sine = math.sqrt(x * x + y * y + z * z)
    if sine == 0.0:
        return (1.0, 0.0, 0.0), 0.0
    return (x / sine, y / sine, z / sine), 2.0 * math.atan2(sine, w)
