"""Reading rotations stored as quaternions, and rigid transforms stored as parts.

A quaternion q = (w, x, y, z) -- in whatever order a library stores it; the
catalog hands the components over as w, x, y, z -- is a rotation once
normalised.  Its reading is the rotation in the current Euler order (the
same angles a matrix with that rotation reads), the unit quaternion with
w >= 0 and the axis-angle.  A quaternion whose norm differs from 1 by more
than its data's rounding (16 units of float32's, 9.5e-7; 1e-13 for float64) is
flagged ``norm=N``, its rotation still shown, normalised; the zero
quaternion has no rotation and says so.

An axis and an angle (Eigen's AngleAxis) read as their quaternion.

A TRS struct (translation, rotation quaternion, scale as separate members:
Unreal's FTransform, glTF-style nodes) reads straight from its parts,
M = T . R(q) . S: nothing is recomputed from a product.  FRotator-style
structs store Euler angles in degrees already (Unreal: pitch about Y,
yaw about Z, roll about X, applied roll, pitch, yaw).
"""

from __future__ import annotations

import math
from collections import namedtuple

from . import document, euler, formatting
from .decomposition import PRECISIONS
from .readings import Reading

TYPE_CHECKING = False  # typing for the type checker only (see layout)
if TYPE_CHECKING:
    from typing import Iterable, Optional, Sequence, Tuple

    from .euler import Matrix3

ROTATION, ZERO, NON_FINITE = "rotation", "zero quaternion", "non-finite"
_DEGREES = 180.0 / math.pi


class QuaternionReading(Reading, namedtuple("QuaternionReading",
                                            "kind values quaternion norm rotation order "
                                            "gimbal_lock dtype translation scale")):
    """One quaternion (or TRS struct) read.

    ``values``: the numbers as given (w, x, y, z; for TRS, T then q then S);
    ``quaternion``: unit, w >= 0 (None for the zero or a non-finite one);
    ``norm``: the stored quaternion's length; ``rotation``: degrees in
    ``order``; ``translation``/``scale``: a TRS struct's parts, else None.
    """

    __slots__ = ()
    what = "quaternion"

    @property
    def is_unit(self) -> bool:
        return self.norm is not None and abs(self.norm - 1.0) <= self.precision.tolerance

    @property
    def axis_angle(self) -> Optional[Tuple[Tuple[float, float, float], float]]:
        """((x, y, z), angle in degrees in [0, 180]); None without a rotation."""
        if self.quaternion is None:
            return None
        axis, angle = euler.axis_angle_from_quaternion(self.quaternion)
        return axis, angle * _DEGREES

    @property
    def mirrored(self) -> bool:
        return self.scale is not None and self.scale[0] * self.scale[1] * self.scale[2] < 0.0

    @property
    def determinant(self) -> Optional[float]:
        if self.scale is None:
            return None
        return self.scale[0] * self.scale[1] * self.scale[2]

    @property
    def matrix(self) -> Optional[Tuple[Tuple[float, ...], ...]]:
        """The 4x4 T . R . S it stands for (rows, column vectors; no T or S: none); None
        without a rotation."""
        if self.quaternion is None:
            return None
        rows = rotation_matrix(self.quaternion)
        scale = self.scale or (1.0, 1.0, 1.0)
        translation = self.translation or (0.0, 0.0, 0.0)
        return tuple(tuple(rows[row][column] * scale[column] for column in range(3)) +
                     (translation[row],) for row in range(3)) + ((0.0, 0.0, 0.0, 1.0),)

    @property
    def bad_component(self) -> Optional[Tuple[str, float]]:
        """(the name of the first non-finite number, that number), or None."""
        names = ("w", "x", "y", "z") if self.translation is None else \
            ("translation.x", "translation.y", "translation.z", "rotation.w", "rotation.x",
             "rotation.y", "rotation.z", "scale.x", "scale.y", "scale.z")
        for name, value in zip(names, self.values):
            if value - value != 0.0:
                return name, value
        return None

    summary = formatting.quaternion_summary
    report = formatting.quaternion_report
    children = formatting.quaternion_children
    document = document.quaternion_document


def rotation_matrix(quaternion: Sequence[float]) -> Matrix3:
    """The 3x3 rotation (rows, column vectors) of a unit quaternion (w, x, y, z)."""
    w, x, y, z = quaternion
    return ((1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y)),
            (2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x)),
            (2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)))


def _finite(values):
    total = sum(values)
    return total - total == 0.0 or all(value - value == 0.0 for value in values)


def read_quaternion(values: Iterable[float], order: str = "xyz", dtype: str = "float64",
                    translation: Optional[Sequence[float]] = None,
                    scale: Optional[Sequence[float]] = None,
                    angles: str = "smallest") -> QuaternionReading:
    """Read ``values`` = (w, x, y, z) as a rotation in Euler ``order``, the triple ``angles``
    chooses (see ``euler``).

    A turn of 30 degrees about z is (cos 15, 0, 0, sin 15), the half angle's:

    >>> half = math.radians(15)
    >>> found = read_quaternion((math.cos(half), 0.0, 0.0, math.sin(half)))
    >>> found.summary(), [round(angle, 9) + 0.0 for angle in found.rotation]
    ('R[xyz]=(0°, 0°, 30°)', [0.0, 0.0, 30.0])

    Not of length 1: flagged with its norm, the rotation read normalised.

    >>> read_quaternion((2.0, 0.0, 0.0, 0.0)).summary()
    'R[xyz]=(0°, 0°, 0°) norm=2'
    >>> read_quaternion((0.0, 0.0, 0.0, 0.0)).summary()
    'zero quaternion: no rotation'
    """
    if order not in euler.CONVENTIONS:
        euler.convention(order)  # raises with the reason
    precision = PRECISIONS[dtype]
    values = tuple(float(value) for value in values)
    # a TRS struct's scale comes with its translation (read_trs gives both)
    stored = values if translation is None else \
        tuple(translation) + values + tuple(scale)  # type: ignore[arg-type]
    if not _finite(stored):
        return QuaternionReading(NON_FINITE, stored, None, None, None, order, False, dtype,
                                 translation, scale)
    w, x, y, z = values
    largest = max(abs(w), abs(x), abs(y), abs(z))
    if largest == 0.0:
        return QuaternionReading(ZERO, stored, None, 0.0, None, order, False, dtype,
                                 translation, scale)
    # scaled first: no overflow or underflow for any finite components
    w, x, y, z = w / largest, x / largest, y / largest, z / largest
    length = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / length, x / length, y / length, z / length
    if w < 0.0:
        w, x, y, z = -w, -x, -y, -z
    unit = (w, x, y, z)
    (a, b, c), locked = euler.angles_from_matrix(rotation_matrix(unit), order,
                                                 precision.lock_tolerance,
                                                 precision.tolerance, angles)
    return QuaternionReading(ROTATION, stored, unit, length * largest,
                             (a * _DEGREES, b * _DEGREES, c * _DEGREES), order, locked, dtype,
                             translation, scale)


def read_trs(values: Iterable[float], order: str = "xyz", dtype: str = "float64",
             angles: str = "smallest") -> QuaternionReading:
    """Read ``values`` = translation x, y, z, quaternion w, x, y, z, scale x, y, z; without
    the scale (a pose: seven numbers) the scale is 1; a translation alone (three numbers,
    Eigen's Translation3) has the rotation (1, 0, 0, 0) too.

    >>> read_trs((1, 2, 3,  1, 0, 0, 0,  2, 2, 2)).summary()
    'T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(2, 2, 2)'
    >>> read_trs((1, 2, 3,  1, 0, 0, 0)).summary()
    'T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)'
    """
    values = tuple(float(value) for value in values)
    scale = values[7:10] if len(values) > 7 else (1.0, 1.0, 1.0)
    rotation = values[3:7] if len(values) > 3 else (1.0, 0.0, 0.0, 0.0)
    return read_quaternion(rotation, order, dtype, values[:3], scale, angles)


def read_axis_angle(values: Iterable[float], order: str = "xyz", dtype: str = "float64",
                    angles: str = "smallest") -> QuaternionReading:
    """Read ``values`` = axis x, y, z, angle in radians (Eigen's AngleAxis) as the quaternion
    (cos a/2, sin a/2 axis): an axis whose length is not 1 shows in its norm flag.

    >>> read_axis_angle((0, 0, 1, math.pi / 6)).summary()
    'R[xyz]=(0°, 0°, 30°)'
    """
    x, y, z, angle = (float(value) for value in values)
    if angle - angle != 0.0:
        return read_quaternion((angle, x, y, z), order, dtype, angles=angles)  # non-finite
    half_sine = math.sin(angle / 2.0)
    return read_quaternion((math.cos(angle / 2.0), half_sine * x, half_sine * y, half_sine * z),
                           order, dtype, angles=angles)


def read_dual_quaternion(values: Iterable[float], order: str = "xyz", dtype: str = "float64",
                         angles: str = "smallest") -> QuaternionReading:
    """Read a rigid transform stored as a dual quaternion: ``values`` = real w, x, y, z (the
    rotation), then dual w, x, y, z.  The translation is the vector part of
    2 dual conj(real) / |real|^2 (glm and the others build dual = t real / 2); it reads as a
    TRS of scale 1, with the real part's norm flagged as a quaternion's is.

    >>> read_dual_quaternion((1, 0, 0, 0,  0, 0.5, 1, 1.5)).summary()
    'T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)'
    """
    real_w, real_x, real_y, real_z, dual_w, dual_x, dual_y, dual_z = (float(v) for v in values)
    norm2 = real_w * real_w + real_x * real_x + real_y * real_y + real_z * real_z
    scale = 2.0 / norm2 if norm2 else 0.0
    # dual conj(real) = (dw, D)(rw, -R): its vector part rw D - dw R - D x R
    translation = (
        scale * (real_w * dual_x - dual_w * real_x - (dual_y * real_z - dual_z * real_y)),
        scale * (real_w * dual_y - dual_w * real_y - (dual_z * real_x - dual_x * real_z)),
        scale * (real_w * dual_z - dual_w * real_z - (dual_x * real_y - dual_y * real_x)))
    return read_trs(translation + (real_w, real_x, real_y, real_z) + (1.0, 1.0, 1.0), order,
                    dtype, angles)


def read_rotator(values: Iterable[float], dtype: str = "float64") -> RotatorReading:
    """Unreal's FRotator: (pitch, yaw, roll) in degrees, as stored."""
    return RotatorReading(tuple(float(value) for value in values), dtype)


class RotatorReading(namedtuple("RotatorReading", "values dtype")):
    """Euler angles stored in degrees: shown as they are, in the library's own order."""

    __slots__ = ()
    what = "rotator"
    kind = "rotator"
    translation = scale = determinant = None
    NAMES = ("pitch", "yaw", "roll")

    @property
    def rotation(self) -> Tuple[float, ...]:
        return self.values

    summary = formatting.rotator_summary
    report = formatting.rotator_report
    children = formatting.rotator_children
    document = document.rotator_document
