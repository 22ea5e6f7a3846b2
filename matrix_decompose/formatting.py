"""The one summary format, shared by GDB, LLDB, IDE views and the CLI.

    T=(1, 2, 3) R[xyz]=(10°, 20°, 30°) S=(2, 3, 4)

In that order; up to ``precision`` significant digits (6 by default, and
never more than the data's own precision allows: float32 data prints at
most 6); -0 and values within rounding of 0 (the rules are in
``decomposition``) print as 0, and an angle that rounds to -180 prints 180.
Flags follow only when they apply: ``mirrored``, ``shear=(xy, xz, yz)``,
``gimbal-lock``, ``degenerate``, ``w=…`` (homogeneous scale).  A 3x3 matrix
has no T.  Perspective matrices read ``perspective fovy=60° aspect=1.5
near=0.1 far=100``, off-centre ones ``perspective left=… right=… bottom=…
top=… near=… far=…``, with the conventions found and any one assumed;
near and far show only the digits the data carries, never in exponent form
below 1e16.  All zeros read ``zero matrix``; other projective matrices and
non-finite ones get a short message.  With ``ascii`` the degree sign is
written ``deg``.
"""

from __future__ import annotations

import math
from math import hypot

from . import kinds as _kinds
from .euler import other_angles
from .projection import DEPTH_RANGES

TYPE_CHECKING = False  # typing for the type checker only: the debuggers never import it for us
if TYPE_CHECKING:
    # a reading (Decomposition, QuaternionReading, RotatorReading, PlanarDecomposition) is Any:
    # each module's class names the methods these functions stand for
    from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple, Union


def number(value: float, digits: int = 6, zero_below: float = 0.0) -> str:
    """``value`` with up to ``digits`` significant digits; 0 for -0 and |value| <= zero_below.

    >>> number(1 / 3), number(-0.0), number(1e-20, zero_below=1e-12), number(float("inf"))
    ('0.333333', '0', '0', 'inf')
    """
    if -zero_below <= value <= zero_below:
        return "0"
    return "%.*g" % (digits, value)  # also "nan", "inf", "-inf"


def triple(values: Sequence[float], digits: int = 6, zero_below: float = 0.0,
           unit: str = "") -> str:
    """``(a, b, c)`` with every number formatted by ``number`` and followed by ``unit``.

    >>> triple((1.0, 2.5, -0.0), unit="deg")
    '(1deg, 2.5deg, 0deg)'
    """
    if len(values) != 3:
        return "(" + ", ".join(number(v, digits, zero_below) + unit for v in values) + ")"
    a, b, c = values
    return "(%s%s, %s%s, %s%s)" % (
        "0" if -zero_below <= a <= zero_below else "%.*g" % (digits, a), unit,
        "0" if -zero_below <= b <= zero_below else "%.*g" % (digits, b), unit,
        "0" if -zero_below <= c <= zero_below else "%.*g" % (digits, c), unit)


# -- how many digits the data carries ------------------------------------------------------
#
# First order: the entries of a rotation, a shear and a unit quaternion (unit-size numbers)
# are each known to NOISE u, u the data's unit roundoff (glm float chains measured here leave
# at most 3 u, see decomposition.PRECISIONS), so an angle is known to NOISE u radians, a shear
# factor and a quaternion component to NOISE u; an outer Euler angle to NOISE u over the
# cosine of the middle angle (its sine in a proper Euler order), which tends to 0 at gimbal
# lock; a scale to NOISE u of itself; an axis component to NOISE u over the sine of half the
# angle.  A translation is read as stored, so every digit of it is the data's; which
# components are 0 is decided as before (within 2 u of the translation's length).  A number
# prints no digit whose place is finer than what it is known to, and is 0 when it is no
# larger than that.
NOISE = 4.0


def known_digits(value: float, uncertainty: float, digits: int) -> int:
    """The significant digits of ``value`` whose places are at least ``uncertainty`` (at
    most ``digits``, at least 1); 0 when |value| <= uncertainty (it reads as 0).

    >>> known_digits(0.00999439, 1.4e-5, 6), known_digits(179.990005, 1.4e-5, 6)
    (2, 6)
    >>> known_digits(2.79926e-05, 2.4e-7, 6), known_digits(5e-6, 1e-5, 6)
    (2, 0)
    """
    magnitude = abs(value)
    if not 0.0 < uncertainty < _INFINITY or not magnitude < _INFINITY:
        return digits  # also nan
    if magnitude <= uncertainty:
        return 0
    found = math.floor(math.log10(magnitude)) - math.ceil(math.log10(uncertainty)) + 1
    return digits if found >= digits else (found if found > 1 else 1)


def known(value: float, uncertainty: float, digits: int = 6, zero_below: float = 0.0) -> str:
    """``value`` with the digits ``known_digits`` keeps; 0 within ``zero_below`` or its
    uncertainty.

    >>> known(0.00999439, 1.4e-5), known(-7.90056e-06, 2.4e-7), known(30.0000019, 1.4e-5)
    ('0.01', '-8e-06', '30')
    """
    kept = known_digits(value, uncertainty, digits)
    if kept == 0 or -zero_below <= value <= zero_below:
        return "0"
    return "%.*g" % (kept, value)


def known_triple(values: Sequence[float], uncertainties: Sequence[float], digits: int = 6,
                 zero_below: float = 0.0, unit: str = "") -> str:
    """``(a, b, c)`` with every number formatted by ``known`` and followed by ``unit``."""
    return "(" + ", ".join(known(value, uncertainty, digits, zero_below) + unit
                           for value, uncertainty in zip(values, uncertainties)) + ")"


def rounded_to_known(values: Sequence[float], uncertainties: Sequence[float],
                     digits: int) -> Tuple[float, ...]:
    """``values`` as numbers rounded to the digits they carry (for the parts a debugger
    shows itself): 0.0 where they read as 0."""
    found = []
    for value, uncertainty in zip(values, uncertainties):
        kept = known_digits(value, uncertainty, digits)
        found.append(0.0 if kept == 0 else float("%.*g" % (kept, value)))
    return tuple(found)


def angle_uncertainties(result: Any) -> Tuple[float, float, float]:
    """(first, middle, third) angle uncertainties in degrees of a reading's Euler triple."""
    return _angle_uncertainties(result.rotation, result.order, result.gimbal_lock,
                                result.precision.roundoff)


def _angle_uncertainties(rotation, order, gimbal_lock, roundoff):
    """angle_uncertainties of the Euler triple ``rotation`` (degrees, in ``order``) of data
    of unit roundoff ``roundoff``."""
    middle = NOISE * roundoff * _DEGREES_PER_RADIAN
    if gimbal_lock:
        return middle, middle, middle
    outer = _outer_over_middle(rotation[1], order)
    return middle * outer, middle, middle * outer


def _outer_over_middle(middle, order):
    """How much worse the data fixes an outer Euler angle than the ``middle`` one (degrees):
    1 over the middle angle's cosine (sine in a proper Euler order), infinite at the pole
    itself."""
    angle = middle * _RADIANS_PER_DEGREE
    spread = math.sin(angle) if order[0] == order[2] \
        else math.cos(angle)
    return 1.0 / abs(spread) if spread else _INFINITY


def part_uncertainties(result: Any) -> Tuple[Tuple[float, ...], ...]:
    """(translation, scale, shear, quaternion) uncertainties of an affine reading's parts:
    a tuple of three, three, three and four numbers."""
    noise = NOISE * result.precision.roundoff
    return ((0.0,) * 3, tuple(noise * abs(s) for s in result.scale), (noise,) * 3, (noise,) * 4)


def axis_angle_uncertainties(result: Any, angle: float) -> Tuple[float, float]:
    """(uncertainty of each axis component, of the angle in degrees) for an angle in
    degrees."""
    noise = NOISE * result.precision.roundoff
    half = abs(math.sin(math.radians(angle) / 2.0))
    return noise / half if half > 0.0 else _INFINITY, 2.0 * noise * _DEGREES_PER_RADIAN


def degree_sign(ascii: bool) -> str:
    return "deg" if ascii else "\N{DEGREE SIGN}"


def encodes_degree_sign(encoding: Optional[str]) -> bool:
    """Whether text in ``encoding`` can carry the degree sign (False for an unknown one)."""
    try:
        degree_sign(False).encode(encoding)  # type: ignore[arg-type]  # None: TypeError, False
        return True
    except (LookupError, UnicodeError, TypeError, ValueError):
        return False


def display_tolerances(result: Any) -> Tuple[float, float, float]:
    """(translation, scale, angle in degrees) thresholds below which a part prints as 0.

    A translation component is 0 within 2 units of rounding of the translation's length;
    a scale only when it is 0 (zero scale is decided by the decomposition, per column); an
    angle within ``tolerance`` radians.
    """
    return _display_tolerances(result.translation, result.precision)


def _display_tolerances(translation, precision):
    """display_tolerances of a reading's ``translation`` (or None) at ``precision``."""
    length = hypot(*translation) if translation is not None else 0.0
    return 2.0 * precision.roundoff * length, 0.0, precision.tolerance * _DEGREES_PER_RADIAN


_DEGREES_PER_RADIAN = 180.0 / math.pi
_RADIANS_PER_DEGREE = math.pi / 180.0
_INFINITY = math.inf


_ROTATION_SCALE = "R[%s]=(%.*g%s, %.*g%s, %.*g%s) S=(%.*g, %.*g, %.*g)"
_TRANSLATION_ROTATION_SCALE = "T=(%.*g, %.*g, %.*g) " + _ROTATION_SCALE
# the same with no turn, each angle 0 as _known_numbers writes one within its zero (3 numbers
# fewer to format: translation-only and scale-only matrices are common), with and without T
_NO_TURN_LINES = tuple(line.replace("%.*g%s", "0%s") for line in (_TRANSLATION_ROTATION_SCALE,
                                                                 _ROTATION_SCALE))


def summary(result: Any, precision: int = 6, ascii: bool = False) -> str:
    """The one-line summary of a Decomposition.

    >>> from matrix_decompose.decomposition import compose, decompose
    >>> summary(decompose(compose((1, 0, 0), (0, 0, 45), (1, 1, 1))))
    'T=(1, 0, 0) R[xyz]=(0°, 0°, 45°) S=(1, 1, 1)'
    >>> summary(decompose(compose((1, 0, 0), (0, 0, 45), (1, 1, 1))), precision=2, ascii=True)
    'T=(1, 0, 0) R[xyz]=(0deg, 0deg, 45deg) S=(1, 1, 1)'
    """
    digits = summary_digits(result.precision, precision)
    degree = degree_sign(ascii)
    if result.kind == _kinds.NON_FINITE:
        # a non-finite reading always has its first bad element
        index, row, column, value = _kinds.first_bad_element(result)  # type: ignore[misc]
        return "non-finite: %s at [%d] (row %d, column %d)" % (value, index, row, column)
    if result.kind == _kinds.PROJECTIVE:
        return _projective_summary(result, digits, degree)
    params = result.projection
    if params is not None and params["type"] == "orthographic" and \
            params["reading"] == "orthographic":
        text = _orthographic_summary(params, digits)
        if params["also_translate_scale"]:
            text += " (or %s)" % _translate_scale(result, digits)
        return text
    text = parts_line(None if result.shape == (3, 3) else result.translation, result.rotation,
                      result.scale, result.order, result.gimbal_lock, result.precision, digits,
                      degree)
    floor = result.precision.summary_shear
    if (result.mirrored or result.gimbal_lock or _sheared(result.shear, floor)
            or result.kind == _kinds.DEGENERATE or params is not None):
        found = flags(result, digits, floor)
        if params is not None and params["type"] == "orthographic":
            found.append("(or orthographic)")  # left-handed: the report has its box
        text += " " + " ".join(found)
    return text


def summary_digits(precision: Any, asked: int) -> int:
    """The digits a summary prints: ``asked`` (the precision setting), at most the
    Precision ``precision`` carries."""
    digits = precision.digits
    return int(asked) if asked < digits else digits


def parts_line(translation: Optional[Sequence[float]], rotation: Sequence[float],
               scale: Sequence[float], order: str, gimbal_lock: bool, precision: Any,
               digits: int, degree: str) -> str:
    """The summary's ``T=(…) R[order]=(…) S=(…)`` of an affine reading's parts, its flags
    aside (``translation`` None: a 3x3, no T), numbers of Precision ``precision``.

    >>> from matrix_decompose.decomposition import PRECISIONS
    >>> parts_line((1.0, 0.0, -0.0), (0.0, 90.0, 0.0), (2.0, 2.0, 2.0), "xyz", False,
    ...            PRECISIONS["float32"], 6, "deg")
    'T=(1, 0, 0) R[xyz]=(0deg, 90deg, 0deg) S=(2, 2, 2)'
    """
    # one format operation for the nine numbers: this line is printed for
    # every element of a 10 000-matrix vector; 0.0 also turns -0.0 into 0
    zero_translation, zero_scale, zero_angle = _display_tolerances(translation, precision)
    roundoff = precision.roundoff
    rx, ry, rz = rotation
    if -zero_angle <= rx <= zero_angle and -zero_angle <= ry <= zero_angle and \
            -zero_angle <= rz <= zero_angle:  # no turn: each angle reads 0
        line, numbers = _NO_TURN_LINES[translation is None], (degree, degree, degree)  # type: Tuple[str, Tuple[Any, ...]]
    else:
        line = _ROTATION_SCALE if translation is None else _TRANSLATION_ROTATION_SCALE
        numbers = _angle_numbers(rotation, order, gimbal_lock, roundoff, digits, zero_angle,
                                 degree)
    sx, sy, sz = scale
    if NOISE * roundoff * _POWERS_OF_TEN[digits] < 1.0:  # all digits known
        numbers += (digits, 0.0 if -zero_scale <= sx <= zero_scale else sx,
                    digits, 0.0 if -zero_scale <= sy <= zero_scale else sy,
                    digits, 0.0 if -zero_scale <= sz <= zero_scale else sz)
    else:
        noise = NOISE * roundoff
        numbers += _known_numbers(scale, (noise * abs(sx), noise * abs(sy), noise * abs(sz)),
                                  digits)
    if translation is None:
        return line % ((order,) + numbers)
    tx, ty, tz = translation  # read as stored: every digit is the data's
    return line % ((
        digits, 0.0 if -zero_translation <= tx <= zero_translation else tx,
        digits, 0.0 if -zero_translation <= ty <= zero_translation else ty,
        digits, 0.0 if -zero_translation <= tz <= zero_translation else tz,
        order) + numbers)


def _known_numbers(values, uncertainties, digits, zero_below=0.0, unit=None):
    """(digits, number[, unit]) for each of three values, for one ``%.*g`` format: the
    digits each carries, 0.0 for one that reads as 0; an angle that rounds to -180 is 180."""
    found = ()
    full = _POWERS_OF_TEN[digits]
    for index in (0, 1, 2):
        value = values[index]
        uncertainty = uncertainties[index]
        if -zero_below <= value <= zero_below:
            kept, value = 1, 0.0
        elif value >= uncertainty * full or -value >= uncertainty * full:  # without logarithms
            kept = digits
        else:
            kept = known_digits(value, uncertainty, digits)
            if kept == 0:
                kept, value = 1, 0.0
        if value < -179.0 and unit is not None:  # (-180, 180] after rounding
            value = _into_range(value, kept)
        found += (kept, value) if unit is None else (kept, value, unit)
    return found


def _angle_numbers(rotation, order, gimbal_lock, roundoff, digits, zero_angle, degree):
    """``_known_numbers`` of a reading's Euler triple ``rotation``; at once when each angle is
    large enough to keep all ``digits`` (most readings: this runs for every element of a
    vector)."""
    rx, ry, rz = rotation
    middle = NOISE * roundoff * _DEGREES_PER_RADIAN
    limit = middle * _POWERS_OF_TEN[digits]
    if limit > zero_angle and (ry >= limit or ry <= -limit) and rx >= -179.0 and rz >= -179.0:
        if gimbal_lock:
            spread = 1.0
        else:
            spread = math.sin(ry * _RADIANS_PER_DEGREE) if order[0] == order[2] else \
                math.cos(ry * _RADIANS_PER_DEGREE)
            spread = spread if spread >= 0.0 else -spread
        # |angle| >= outer uncertainty * 10**digits, the outer uncertainty middle / spread
        if (rx * spread >= limit or -rx * spread >= limit) and \
                (rz * spread >= limit or -rz * spread >= limit):
            return digits, rx, degree, digits, ry, degree, digits, rz, degree
    return _known_numbers(rotation, _angle_uncertainties(rotation, order, gimbal_lock, roundoff),
                          digits, zero_angle, degree)


_POWERS_OF_TEN = tuple(10.0 ** n for n in range(18))  # digits: at most 17


def _translate_scale(result, digits):
    """``T=(…) S=(…) mirrored``: a diagonal matrix's reading as translate . scale."""
    translation, scale, _, _ = part_uncertainties(result)
    return "T=%s S=%s%s" % (known_triple(result.translation, translation, digits,
                                         display_tolerances(result)[0]),
                            known_triple(result.scale, scale, digits),
                            " mirrored" if result.mirrored else "")


def _sheared(shear, floor):
    """Whether a shear factor is larger than ``floor`` (see Precision.summary_shear)."""
    return shear is not None and any(not -floor <= factor <= floor for factor in shear)


def flags(result: Any, digits: int = 6, shear_floor: float = 0.0) -> List[str]:
    """The short flags that apply, in summary order; a shear only with a factor above
    ``shear_floor`` (the summary's: Precision.summary_shear; the report's: 0)."""
    found = []
    if result.mirrored:
        found.append("mirrored")
    if _sheared(result.shear, shear_floor):
        found.append("shear=" + known_triple(result.shear, part_uncertainties(result)[2],
                                             digits))
    if result.gimbal_lock:
        found.append("gimbal-lock")
    if result.kind == _kinds.DEGENERATE:
        found.append("degenerate")
    if result.projection is not None and result.projection["type"] == "homogeneous":
        found.append("w=" + distinct(result.projection["w"], digits, 1.0))
    return found


def distinct(value: float, digits: int, other: float) -> str:
    """``value`` with ``digits``, or with as many more as it takes not to read as ``other``.

    >>> distinct(1.5, 6, 1.0), distinct(1.0000001, 6, 1.0)
    ('1.5', '1.0000001')
    """
    text = number(value, digits)
    if value != other and float(text) == other:
        text = repr(value)
    return text


def _other_rotation(result, digits, zero_angle, degree):
    """The report's line with the rotation's other Euler triple (see ``euler``), none at
    gimbal lock, where the first angle is pinned."""
    if result.gimbal_lock:
        return []
    angles = [_into_range(angle, digits) for angle in other_angles(result.rotation, result.order)]
    return ["  or:          %s %s (the same rotation)" % (
        result.order, known_triple(angles, angle_uncertainties(result), digits, zero_angle,
                                   degree))]


def _rotation(result, digits, zero_angle, degree):
    """``(a°, b°, c°)``: a reading's Euler triple to the digits it carries."""
    angles = [_into_range(angle, digits) for angle in result.rotation]
    return known_triple(angles, angle_uncertainties(result), digits, zero_angle, degree)


def _quaternion_and_axis(result, label, digits, degree):
    """The report's quaternion and axis-angle lines, to the digits they carry."""
    noise = NOISE * result.precision.roundoff
    zero = result.precision.tolerance
    axis, angle = result.axis_angle
    axis_noise, angle_noise = axis_angle_uncertainties(result, angle)
    return ["  %sw=%s x=%s y=%s z=%s" % ((label,) + tuple(
                known(q, noise, digits, zero) for q in result.quaternion)),
            "  axis-angle:  %s%s about %s" % (
                known(angle, angle_noise, digits, zero * _DEGREES_PER_RADIAN), degree,
                known_triple(axis, (axis_noise,) * 3, digits, zero))]


def _into_range(angle, digits):
    return 180.0 if "%.*g" % (digits, angle) == "-180" else angle


def plain(value: float, digits: int) -> str:
    """``value`` rounded to ``digits`` significant digits, written without an exponent below
    1e16 (``20000``, not ``2e+04``).

    >>> plain(20000.0, 1), plain(123456.7, 3), plain(1.5e20, 3)
    ('20000', '123000', '1.5e+20')
    """
    if value in (math.inf, -math.inf) or value != value or value == 0.0:
        return number(value, digits)
    rounded = float("%.*e" % (max(digits, 1) - 1, value))
    exponent = int(math.floor(math.log10(abs(rounded))))
    if 0 <= exponent < 16:
        return "%.*g" % (max(digits, exponent + 1), rounded)
    return "%.*g" % (digits, rounded)


def _projective_summary(result, digits, degree):
    params = result.projection
    if params is None:
        bottom = result.matrix[3]
        text = triple(bottom, digits)
        if text == "(0, 0, 0, 1)":  # off by less than the printed digits show
            text = "(" + ", ".join(distinct(v, digits, float(i == 3))
                                   for i, v in enumerate(bottom)) + ")"
        return "projective: bottom row " + text + ", not (0, 0, 0, 1)"
    if params["type"] == "zero":
        return "zero matrix"
    if params["type"] == "view-times-projection":
        return "view x projection (swapped? projection x view is usual) fovy=%s%s aspect=%s" % (
            number(params["fovy"], digits), degree, number(params["aspect"], digits))
    text = "perspective %s (%s)" % (_perspective_parameters(params, digits, degree),
                                    ", ".join(_conventions(params)))
    if params["type"] == "inverse-perspective":
        text = "inverse of " + text
    if params["type"] == "view-projection":
        text = "view-projection eye=%s forward=%s %s" % (
            triple(params["eye"], digits, 2.0 * result.precision.roundoff * hypot(*params["eye"])),
            triple(params["forward"], digits, result.precision.tolerance), text)
    return text


def _orthographic_summary(params, digits):
    return "orthographic " + _orthographic_box(params, digits)


def _orthographic_box(params, digits):
    return "%s (%s-handed, %s assumed)" % (
        _window(params, digits), params["handedness"], DEPTH_RANGES[params["depth"]])


def _window(params, digits):
    return "left=%s right=%s bottom=%s top=%s %s" % (
        plain(params["left"], digits), plain(params["right"], digits),
        plain(params["bottom"], digits), plain(params["top"], digits), _planes(params, digits))


def _planes(params, digits):
    """near and far, each with only the digits it carries."""
    return "near=%s far=%s" % (plain(params["near"], min(digits, params["near_digits"])),
                               plain(params["far"], min(digits, params["far_digits"])))


def _conventions(params):
    found = [params["handedness"] + "-handed"]
    if params["reversed_z"]:
        found.append("reversed-z")
    if params["y_flipped"]:
        found.append("y-flipped")
    found.append(DEPTH_RANGES[params["depth"]] + (" assumed" if params["depth_assumed"] else ""))
    return found


def _perspective_parameters(params, digits, degree):
    """fovy=60° aspect=1.5 near=0.1 far=100 (or the window at the near plane when it is
    off-centre), near and far with only the digits they carry."""
    planes = _planes(params, digits)
    if params["aspect"] is not None:
        return "fovy=%s%s aspect=%s %s" % (number(params["fovy"], digits), degree,
                                           number(params["aspect"], digits), planes)
    window = "left=%s right=%s bottom=%s top=%s %s" % (
        number(params["left"], digits), number(params["right"], digits),
        number(params["bottom"], digits), number(params["top"], digits), planes)
    if params["fovy"] is not None:
        window += " fovy=%s%s" % (number(params["fovy"], digits), degree)
    return window


def json_number(value: Optional[float]) -> Union[float, str, None]:
    """``value`` as JSON can carry it: a float, or "nan", "inf", "-inf"; None stays None.

    >>> json_number(1.5), json_number(float("nan")), json_number(-float("inf")), json_number(None)
    (1.5, 'nan', '-inf', None)
    """
    if value is None:
        return None
    if value != value:
        return "nan"
    if value in (math.inf, -math.inf):
        return "inf" if value > 0 else "-inf"
    return value


def as_dict(result: Any) -> Dict[str, Any]:
    """A JSON-ready dict of a Decomposition (non-finite numbers as strings)."""
    def numbers(values):
        return None if values is None else [json_number(v) for v in values]

    axis_angle = result.axis_angle
    projection = None
    if result.projection is not None:
        projection = {key: json_number(value) if isinstance(value, float) else value
                      for key, value in result.projection.items()}
    bad = _kinds.first_bad_element(result)
    return {
        "kind": result.kind,
        "summary": summary(result),
        "layout": result.layout,
        "dtype": result.dtype,
        "read_as": result.read_as,
        "order": result.order,
        "matrix": [numbers(row) for row in result.matrix],
        "translation": numbers(result.translation),
        "rotation": numbers(result.rotation),
        "scale": numbers(result.scale),
        "quaternion": numbers(result.quaternion),
        "axis_angle": None if axis_angle is None else
        {"axis": list(axis_angle[0]), "angle": axis_angle[1]},
        "shear": numbers(result.shear),
        "mirrored": result.mirrored,
        "gimbal_lock": result.gimbal_lock,
        "determinant": json_number(result.determinant),
        "residual": json_number(result.residual),
        "projection": projection,
        "bad_element": None if bad is None else
        {"index": bad[0], "row": bad[1], "column": bad[2], "value": json_number(bad[3])},
        "warnings": list(result.warnings),
    }


def report(result: Any, precision: int = 6, ascii: bool = False) -> str:
    """The full multi-line report of the ``matrix`` command in either debugger."""
    digits = min(int(precision), result.precision.digits)
    degree = degree_sign(ascii)
    lines = _stored_lines(result, digits)
    lines.append("  summary:     " + summary(result, precision, ascii))
    if result.is_affine:
        lines += _part_lines(result, digits, degree)
    if result.determinant is not None:
        lines.append("  determinant: " + number(result.determinant, digits))
    residual = result.residual
    if residual is not None:
        lines.append("  residual:    %.3g" % residual)
    found = flags(result, digits)
    lines.append("  flags:       " + (", ".join(found) if found else "none"))
    if result.projection is not None:
        lines += _projection_lines(result, result.projection, digits, degree)
    for warning in result.warnings:
        lines.append("  note:        " + warning)
    return "\n".join(lines)


def _stored_lines(result, digits):
    """The report's head: shape, types, the numbers as stored and M's rows."""
    lines = ["matrix (%s, %s, stored %s)" % (
        "x".join(str(n) for n in result.shape), result.dtype, result.layout)]
    if result.read_as != result.dtype:
        lines.append("  read as:     %s (every number is exactly a %s)" % (result.read_as,
                                                                        result.read_as))
    lines.append("  stored:")
    per_line = 3 if result.shape != (4, 4) and result.layout == "column-major" else \
        (3 if result.shape == (3, 3) else 4)
    values = result.values
    for start in range(0, len(values), per_line):
        lines.append("    " + "  ".join("%12s" % number(v, digits) for v in values[start:start + per_line]))
    lines.append("  M (rows, acting on column vectors):")
    for row in result.matrix:
        lines.append("    " + "  ".join("%12s" % number(v, digits) for v in row))
    return lines


def _part_lines(result, digits, degree):
    """An affine reading's parts, each to the digits its data fixes."""
    zero_translation, _, zero_angle = display_tolerances(result)
    translation, scale, shear, _ = part_uncertainties(result)
    return [
        "  translation: " + known_triple(result.translation, translation, digits,
                                         zero_translation),
        "  rotation:    " + result.order + " " + _rotation(result, digits, zero_angle, degree),
    ] + _other_rotation(result, digits, zero_angle, degree) + [
        "  scale:       " + known_triple(result.scale, scale, digits),
    ] + _quaternion_and_axis(result, "quaternion:  ", digits, degree) + [
        "  shear:       " + known_triple(result.shear, shear, digits) + " (xy, xz, yz)",
    ]


def _projection_lines(result, params, digits, degree):
    """The lines of a projection's parameters: the orthographic box (and the other reading
    it equally is), the camera of a view-projection, a perspective's fovy, aspect, planes
    and conventions."""
    kind = params["type"]
    lines = []
    if kind == "orthographic":
        lines.append("  orthographic: " + _orthographic_box(params, digits))
        if params["also_translate_scale"]:
            lines.append("  readings:    both true: the orthographic projection above and "
                         "translate . scale %s; the summary shows the %s" % (
                             _translate_scale(result, digits),
                             "projection" if params["reading"] == "orthographic"
                             else "translate . scale"))
    if kind == "view-projection":
        tolerance = result.precision.tolerance
        lines.append("  camera:      eye=%s forward=%s up=%s" % (
            triple(params["eye"], digits), triple(params["forward"], digits, tolerance),
            triple(params["up"], digits, tolerance)))
    if kind in ("perspective", "view-projection", "inverse-perspective"):
        lines.append("  perspective: " + _perspective_parameters(params, digits, degree))
        conventions = _conventions(params)
        conventions.insert(-1, "infinite far plane" if params["infinite_far"]
                           else "finite far plane")
        lines.append("               " + ", ".join(conventions))
    return lines


# -- quaternions, TRS structs, rotators and 2D transforms (quaternion.py, planar.py) --

def children(result: Any) -> List[Tuple[str, Any]]:
    """[(name, numbers)] shown when a matrix is expanded: its parts, then the rows of M.

    ``rotation`` is in degrees in the result's order, ``quaternion`` is
    (w, x, y, z); rows are the canonical matrix's rows (column vectors), as
    stored.  In the parts, rounding noise is cleaned as in the summary: what
    the summary prints as 0 is 0.0 (never -0.0), a float64 part within a
    few units of roundoff of a shorter decimal is that decimal (10, not
    10.000000000000002), and float64 angles and quaternions are rounded to
    the digits the data carries (``known_digits``).  Float32 parts need no
    more: a debugger shows them as float32 with digits of its own (rounding
    them to fewer digits would only move the float32 it shows off the
    data's).  Projective and non-finite matrices have only their rows.
    """
    found = []
    if result.is_affine:
        zero_translation, zero_scale, zero_angle = display_tolerances(result)
        noise = 0.0 if result.dtype == "float32" else 8.0 * result.precision.roundoff
        if result.shape != (3, 3):
            found.append(("translation", cleaned(result.translation, zero_translation, noise)))
        rotation = cleaned(result.rotation, zero_angle, noise)
        quaternion = cleaned(result.quaternion, result.precision.tolerance, noise)
        if result.dtype != "float32":
            rotation = rounded_to_known(rotation, angle_uncertainties(result), 17)
            quaternion = rounded_to_known(quaternion, part_uncertainties(result)[3], 17)
        found += [("rotation", rotation), ("scale", cleaned(result.scale, zero_scale, noise)),
                  ("quaternion", quaternion)]
    found += [("row%d" % index, row) for index, row in enumerate(result.matrix)]
    return found


def cleaned(values: Iterable[float], zero_below: float, noise: float) -> Tuple[float, ...]:
    """``values`` with those within ``zero_below`` of 0 made 0.0, and each within ``noise``
    (relative) of a shorter decimal made that decimal.

    >>> cleaned((10.000000000000002, -1e-17, 0.5), 1e-15, 1e-15)
    (10.0, 0.0, 0.5)
    """
    result = []
    for value in values:
        if -zero_below <= value <= zero_below:
            value = 0.0
        elif noise:
            for digits in range(1, 17):
                shorter = float("%.*g" % (digits, value))
                if abs(shorter - value) <= noise * abs(value):
                    value = shorter
                    break
        result.append(value)
    return tuple(result)


def _quaternion_rotation(result, digits, degree):
    """``R[xyz]=(...)`` of a quaternion reading, or its zero marker."""
    if result.quaternion is None:
        return "zero quaternion: no rotation" if result.translation is None else "R=zero quaternion"
    zero_angle = result.precision.tolerance * _DEGREES_PER_RADIAN
    return "R[%s]=%s" % (result.order, _rotation(result, digits, zero_angle, degree))


def parts_tolerances(result: Any, translation: Sequence[float],
                     scale: Optional[Sequence[float]]) -> Tuple[float, float]:
    """(translation, scale) thresholds below which a TRS or 2D part prints as 0."""
    tolerance = result.precision.tolerance
    scale_reference = max(abs(value) for value in scale) if scale else 0.0
    translation_reference = max([scale_reference] + [abs(value) for value in translation])
    return tolerance * translation_reference, tolerance * scale_reference


def with_flags(text: str, found: Sequence[str]) -> str:
    """``text`` and then the flags ``found``, space-separated."""
    return text + (" " + " ".join(found) if found else "")


def quaternion_summary(result: Any, precision: int = 6, ascii: bool = False) -> str:
    """``R[xyz]=(10°, 20°, 30°)`` (``T=(…) R[…]=(…) S=(…)`` for a TRS struct), then flags."""
    digits = min(int(precision), result.precision.digits)
    if result.kind == "non-finite":
        name, value = result.bad_component
        return "non-finite: %s in %s" % (value, name)
    text = _quaternion_rotation(result, digits, degree_sign(ascii))
    if result.translation is not None:
        zero_translation, zero_scale = parts_tolerances(result, result.translation, result.scale)
        text = "T=%s %s S=%s" % (triple(result.translation, digits, zero_translation), text,
                                 triple(result.scale, digits, zero_scale))
    return with_flags(text, quaternion_flags(result, digits))


def quaternion_flags(result: Any, digits: int = 6) -> List[str]:
    found = []
    if result.mirrored:
        found.append("mirrored")
    if result.gimbal_lock:
        found.append("gimbal-lock")
    if result.quaternion is not None and not result.is_unit:
        found.append("norm=" + distinct(result.norm, digits, 1.0))  # never "norm=1"
    return found


def quaternion_report(result: Any, precision: int = 6, ascii: bool = False) -> str:
    """The ``matrix`` command's report of a quaternion or TRS struct."""
    digits = min(int(precision), result.precision.digits)
    degree = degree_sign(ascii)
    trs = result.translation is not None
    stored = result.values[3:7] if trs else result.values
    lines = ["%s (%s)" % ("translation, rotation, scale" if trs else "quaternion", result.dtype)]
    if trs:
        lines.append("  translation: " + triple(result.values[:3], digits))
    lines.append("  stored:      w=%s x=%s y=%s z=%s" % tuple(number(v, digits) for v in stored))
    if trs:
        lines.append("  scale:       " + triple(result.values[7:], digits))
    lines.append("  summary:     " + quaternion_summary(result, precision, ascii))
    if result.quaternion is not None:
        zero_angle = result.precision.tolerance * _DEGREES_PER_RADIAN
        lines += [
            "  rotation:    " + result.order + " " + _rotation(result, digits, zero_angle,
                                                             degree),
        ] + _other_rotation(result, digits, zero_angle, degree) + _quaternion_and_axis(
            result, "unit:        ", digits, degree)
    if result.norm is not None:
        lines.append("  norm:        %s%s" % (
            number(result.norm, digits) if result.is_unit else distinct(result.norm, digits, 1.0),
            "" if result.is_unit else " (not unit: normalised)"))
    found = quaternion_flags(result, digits)
    lines.append("  flags:       " + (", ".join(found) if found else "none"))
    return "\n".join(lines)


def quaternion_children(result: Any) -> List[Tuple[str, Any]]:
    """A quaternion's or TRS struct's parts: translation, rotation, quaternion, axis, angle,
    scale, norm -- those it has."""
    found = []
    if result.translation is not None:
        found.append(("translation", result.translation))
    if result.quaternion is not None:
        # angles come through trigonometry: clean them to the data's precision, as the
        # summary does (LLDB shows float32 children with nine digits: 9.99999809)
        zero_angle = math.degrees(result.precision.tolerance)
        noise = 16 * result.precision.roundoff
        axis, angle = result.axis_angle
        found += [("rotation", cleaned(result.rotation, zero_angle, noise)),
                  ("quaternion", result.quaternion), ("axis", axis),
                  ("angle", cleaned((angle,), zero_angle, noise))]
    if result.scale is not None:
        found.append(("scale", result.scale))
    if result.norm is not None:
        found.append(("norm", (result.norm,)))
    return found


def rotator_children(result: Any) -> List[Tuple[str, Any]]:
    return [("rotation", result.values)]


def rotator_report(result: Any, precision: int = 6, ascii: bool = False) -> str:
    return "rotator (%s)\n  summary:     %s" % (result.dtype,
                                                 rotator_summary(result, precision, ascii))


def rotator_summary(result: Any, precision: int = 6, ascii: bool = False) -> str:
    """Euler angles stored in degrees, in the library's own order: ``R[pitch,yaw,roll]=(…)``."""
    digits = min(int(precision), 6 if result.dtype == "float32" else 17)
    if not all(value - value == 0.0 for value in result.values):
        bad = next(index for index, value in enumerate(result.values) if value - value != 0.0)
        return "non-finite: %s in %s" % (result.values[bad], result.NAMES[bad])
    return "R[%s]=%s" % (",".join(result.NAMES), triple(result.values, digits, 0.0,
                                                         degree_sign(ascii)))


def planar_summary(result: Any, precision: int = 6, ascii: bool = False) -> str:
    """``T=(x, y) R=θ° S=(sx, sy)`` then ``mirrored``, ``shear=h``, ``degenerate``."""
    digits = min(int(precision), result.precision.digits)
    if result.kind == "non-finite":
        for row, values in enumerate(result.matrix):
            for column, value in enumerate(values):
                if value - value != 0.0:
                    return "non-finite: %s at row %d, column %d" % (value, row, column)
    if result.kind == "projective":
        return "projective 2D: bottom row %s, not (0, 0, 1)" % triple(result.matrix[2], digits)
    zero_translation, zero_scale = parts_tolerances(result, result.translation, result.scale)
    zero_angle = result.precision.tolerance * _DEGREES_PER_RADIAN
    text = "T=%s R=%s S=%s" % (triple(result.translation, digits, zero_translation),
                               known(result.rotation[0], _planar_noise(result, True), digits,
                                     zero_angle) + degree_sign(ascii),
                               triple(result.scale, digits, zero_scale))
    return with_flags(text, planar_flags(result, digits, result.precision.summary_shear))


def _planar_noise(result, angle):
    """What a 2D reading's angle (in degrees) or shear factor is known to."""
    noise = NOISE * result.precision.roundoff
    return noise * _DEGREES_PER_RADIAN if angle else noise


def planar_children(result: Any) -> List[Tuple[str, Any]]:
    """A 2D transform's parts (translation, rotation, scale, shear), then its rows."""
    found = []
    if result.is_affine:
        found = [("translation", result.translation), ("rotation", result.rotation),
                 ("scale", result.scale), ("shear", result.shear)]
    return found + [("row%d" % index, row) for index, row in enumerate(result.matrix)]


def planar_flags(result: Any, digits: int = 6, shear_floor: float = 0.0) -> List[str]:
    """A 2D transform's flags; a shear only above ``shear_floor`` (see ``flags``)."""
    found = []
    if result.mirrored:
        found.append("mirrored")
    if _sheared(result.shear, shear_floor):
        found.append("shear=" + known(result.shear[0], _planar_noise(result, False), digits))
    if result.kind == "degenerate":
        found.append("degenerate")
    return found


def planar_report(result: Any, precision: int = 6, ascii: bool = False) -> str:
    """The ``matrix`` command's report of a 2D transform."""
    digits = min(int(precision), result.precision.digits)
    lines = ["2D transform (%s)" % result.dtype, "  M (rows, acting on column vectors):"]
    for row in result.matrix:
        lines.append("    " + "  ".join("%12s" % number(v, digits) for v in row))
    lines.append("  summary:     " + planar_summary(result, precision, ascii))
    if result.is_affine:
        lines.append("  determinant: " + number(result.determinant, digits))
    found = planar_flags(result, digits)
    lines.append("  flags:       " + (", ".join(found) if found else "none"))
    return "\n".join(lines)
