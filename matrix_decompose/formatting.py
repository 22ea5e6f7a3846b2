"""The one summary format, shared by GDB, LLDB, IDE views and the CLI.

    T=(1, 2, 3) R[xyz]=(10°, 20°, 30°) S=(2, 3, 4)

In that order; up to ``precision`` significant digits (6 by default, and
never more than the data's own precision allows: float32 data prints at
most 6); -0 and values within the data's tolerance of 0 print as 0.  Flags
follow only when they apply: ``mirrored``, ``shear=(xy, xz, yz)``,
``gimbal-lock``, ``degenerate``.  A 3x3 matrix has no T.  Perspective
matrices read ``perspective fovy=60° aspect=1.5 near=0.1 far=100`` with the
conventions found and the one assumed; other projective matrices and
non-finite ones get a short message.  With ``ascii`` the degree sign is
written ``deg``.
"""

import math

from . import decomposition as _decomposition
from .projection import DEPTH_RANGES


def number(value, digits=6, zero_below=0.0):
    """``value`` with up to ``digits`` significant digits; 0 for -0 and |value| <= zero_below."""
    if -zero_below <= value <= zero_below:
        return "0"
    return "%.*g" % (digits, value)  # also "nan", "inf", "-inf"


def triple(values, digits=6, zero_below=0.0, unit=""):
    """``(a, b, c)`` with every number formatted by ``number`` and followed by ``unit``."""
    if len(values) != 3:
        return "(" + ", ".join(number(v, digits, zero_below) + unit for v in values) + ")"
    a, b, c = values
    return "(%s%s, %s%s, %s%s)" % (
        "0" if -zero_below <= a <= zero_below else "%.*g" % (digits, a), unit,
        "0" if -zero_below <= b <= zero_below else "%.*g" % (digits, b), unit,
        "0" if -zero_below <= c <= zero_below else "%.*g" % (digits, c), unit)


def degree_sign(ascii):
    return "deg" if ascii else "\N{DEGREE SIGN}"


def display_tolerances(result):
    """(translation, scale, angle in degrees) thresholds below which a part prints as 0."""
    tolerance = result.precision.tolerance
    scale_reference = 0.0
    for value in result.scale:
        if abs(value) > scale_reference:
            scale_reference = abs(value)
    translation_reference = scale_reference
    for value in result.translation:
        if abs(value) > translation_reference:
            translation_reference = abs(value)
    return (tolerance * translation_reference, tolerance * scale_reference,
            tolerance * _DEGREES_PER_RADIAN)


_DEGREES_PER_RADIAN = 180.0 / math.pi


_ROTATION_SCALE = "R[%s]=(%.*g%s, %.*g%s, %.*g%s) S=(%.*g, %.*g, %.*g)"
_TRANSLATION_ROTATION_SCALE = "T=(%.*g, %.*g, %.*g) " + _ROTATION_SCALE


def summary(result, precision=6, ascii=False):
    """The one-line summary of a Decomposition."""
    digits = result.precision.digits
    if precision < digits:
        digits = int(precision)
    degree = degree_sign(ascii)
    if result.kind == _decomposition.NON_FINITE:
        index, row, column, value = _decomposition.first_bad_element(result)
        return "non-finite: %s at [%d] (row %d, column %d)" % (value, index, row, column)
    if result.kind == _decomposition.PROJECTIVE:
        return _projective_summary(result, digits, degree)
    zero_translation, zero_scale, zero_angle = display_tolerances(result)
    # one format operation for the nine numbers: this line is printed for
    # every element of a 10 000-matrix vector; 0.0 also turns -0.0 into 0
    rx, ry, rz = result.rotation
    sx, sy, sz = result.scale
    numbers = (digits, 0.0 if -zero_angle <= rx <= zero_angle else rx, degree,
               digits, 0.0 if -zero_angle <= ry <= zero_angle else ry, degree,
               digits, 0.0 if -zero_angle <= rz <= zero_angle else rz, degree,
               digits, 0.0 if -zero_scale <= sx <= zero_scale else sx,
               digits, 0.0 if -zero_scale <= sy <= zero_scale else sy,
               digits, 0.0 if -zero_scale <= sz <= zero_scale else sz)
    if result.shape == (3, 3):
        text = _ROTATION_SCALE % ((result.order,) + numbers)
    else:
        tx, ty, tz = result.translation
        text = _TRANSLATION_ROTATION_SCALE % ((
            digits, 0.0 if -zero_translation <= tx <= zero_translation else tx,
            digits, 0.0 if -zero_translation <= ty <= zero_translation else ty,
            digits, 0.0 if -zero_translation <= tz <= zero_translation else tz,
            result.order) + numbers)
    shear_xy, shear_xz, shear_yz = result.shear
    if (result.mirrored or result.gimbal_lock or shear_xy or shear_xz or shear_yz
            or result.kind == _decomposition.DEGENERATE):
        text += " " + " ".join(flags(result, digits))
    return text


def flags(result, digits=6):
    """The short flags that apply, in summary order."""
    found = []
    if result.mirrored:
        found.append("mirrored")
    if result.shear is not None and any(result.shear):
        found.append("shear=" + triple(result.shear, digits))
    if result.gimbal_lock:
        found.append("gimbal-lock")
    if result.kind == _decomposition.DEGENERATE:
        found.append("degenerate")
    return found


def _projective_summary(result, digits, degree):
    params = result.projection
    if params is None:
        bottom = result.matrix[3]
        return "projective: bottom row " + triple(bottom, digits) + ", not (0, 0, 0, 1)"
    conventions = [params["handedness"] + "-handed"]
    if params["reversed_z"]:
        conventions.append("reversed-z")
    conventions.append(DEPTH_RANGES[params["depth"]] + " assumed")
    return "perspective %s (%s)" % (_perspective_parameters(params, digits, degree),
                                    ", ".join(conventions))


def _perspective_parameters(params, digits, degree):
    """fovy=60° aspect=1.5 near=0.1 far=100, near and far with only the digits they carry."""
    return "fovy=%s%s aspect=%s near=%s far=%s" % (
        number(params["fovy"], digits), degree, number(params["aspect"], digits),
        number(params["near"], min(digits, params["near_digits"])),
        number(params["far"], min(digits, params["far_digits"])))


def _json_number(value):
    if value is None:
        return None
    if value != value:
        return "nan"
    if value in (math.inf, -math.inf):
        return "inf" if value > 0 else "-inf"
    return value


def as_dict(result):
    """A JSON-ready dict of a Decomposition (non-finite numbers as strings)."""
    def numbers(values):
        return None if values is None else [_json_number(v) for v in values]

    axis_angle = result.axis_angle
    projection = None
    if result.projection is not None:
        projection = dict(result.projection)
        projection["far"] = _json_number(projection["far"])
    bad = _decomposition.first_bad_element(result)
    return {
        "kind": result.kind,
        "summary": summary(result),
        "layout": result.layout,
        "dtype": result.dtype,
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
        "determinant": _json_number(result.determinant),
        "residual": result.residual,
        "projection": projection,
        "bad_element": None if bad is None else
        {"index": bad[0], "row": bad[1], "column": bad[2], "value": _json_number(bad[3])},
        "warnings": list(result.warnings),
    }


def report(result, precision=6, ascii=False):
    """The full multi-line report of the ``matrix`` command in either debugger."""
    digits = min(int(precision), result.precision.digits)
    degree = degree_sign(ascii)
    lines = ["matrix (%s, %s, stored %s)" % (
        "x".join(str(n) for n in result.shape), result.dtype, result.layout)]
    lines.append("  stored:")
    per_line = 3 if result.shape != (4, 4) and result.layout == "column-major" else \
        (3 if result.shape == (3, 3) else 4)
    values = result.values
    for start in range(0, len(values), per_line):
        lines.append("    " + "  ".join("%12s" % number(v, digits) for v in values[start:start + per_line]))
    lines.append("  M (rows, acting on column vectors):")
    for row in result.matrix:
        lines.append("    " + "  ".join("%12s" % number(v, digits) for v in row))
    lines.append("  summary:     " + summary(result, precision, ascii))
    if result.is_affine:
        zero_translation, zero_scale, zero_angle = display_tolerances(result)
        quaternion = result.quaternion
        axis, angle = result.axis_angle
        lines += [
            "  translation: " + triple(result.translation, digits, zero_translation),
            "  rotation:    " + result.order + " " + triple(result.rotation, digits, zero_angle,
                                                           degree),
            "  scale:       " + triple(result.scale, digits, zero_scale),
            "  quaternion:  w=%s x=%s y=%s z=%s" % tuple(number(q, digits, result.precision.tolerance)
                                                     for q in quaternion),
            "  axis-angle:  %s%s about %s" % (number(angle, digits, zero_angle), degree,
                                             triple(axis, digits, result.precision.tolerance)),
            "  shear:       " + triple(result.shear, digits) + " (xy, xz, yz)",
        ]
    if result.determinant is not None:
        lines.append("  determinant: " + number(result.determinant, digits))
    residual = result.residual
    if residual is not None:
        lines.append("  residual:    %.3g" % residual)
    found = flags(result, digits)
    lines.append("  flags:       " + (", ".join(found) if found else "none"))
    if result.projection is not None:
        params = result.projection
        lines.append("  perspective: " + _perspective_parameters(params, digits, degree))
        lines.append("               %s-handed, %s%s, %s assumed" % (
            params["handedness"], "reversed-z, " if params["reversed_z"] else "",
            "infinite far plane" if params["infinite_far"] else "finite far plane",
            DEPTH_RANGES[params["depth"]]))
    for warning in result.warnings:
        lines.append("  note:        " + warning)
    return "\n".join(lines)


# -- quaternions, TRS structs, rotators and 2D transforms (quaternion.py, planar.py) --

def _quaternion_rotation(result, digits, degree):
    """``R[xyz]=(...)`` of a quaternion reading, or its zero marker."""
    if result.quaternion is None:
        return "zero quaternion: no rotation" if result.translation is None else "R=zero quaternion"
    zero_angle = result.precision.tolerance * _DEGREES_PER_RADIAN
    return "R[%s]=%s" % (result.order, triple(result.rotation, digits, zero_angle, degree))


def _parts_tolerances(result, translation, scale):
    """(translation, scale) thresholds below which a TRS or 2D part prints as 0."""
    tolerance = result.precision.tolerance
    scale_reference = max(abs(value) for value in scale) if scale else 0.0
    translation_reference = max([scale_reference] + [abs(value) for value in translation])
    return tolerance * translation_reference, tolerance * scale_reference


def quaternion_summary(result, precision=6, ascii=False):
    """``R[xyz]=(10°, 20°, 30°)`` (``T=(…) R[…]=(…) S=(…)`` for a TRS struct), then flags."""
    digits = min(int(precision), result.precision.digits)
    if result.kind == "non-finite":
        name, value = result.bad_component
        return "non-finite: %s in %s" % (value, name)
    text = _quaternion_rotation(result, digits, degree_sign(ascii))
    if result.translation is not None:
        zero_translation, zero_scale = _parts_tolerances(result, result.translation, result.scale)
        text = "T=%s %s S=%s" % (triple(result.translation, digits, zero_translation), text,
                                 triple(result.scale, digits, zero_scale))
    found = quaternion_flags(result, digits)
    return text + (" " + " ".join(found) if found else "")


def quaternion_flags(result, digits=6):
    found = []
    if result.mirrored:
        found.append("mirrored")
    if result.gimbal_lock:
        found.append("gimbal-lock")
    if result.quaternion is not None and not result.is_unit:
        found.append("norm=" + number(result.norm, digits))
    return found


def quaternion_report(result, precision=6, ascii=False):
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
        axis, angle = result.axis_angle
        lines += [
            "  rotation:    " + result.order + " " + triple(result.rotation, digits, zero_angle,
                                                           degree),
            "  unit:        w=%s x=%s y=%s z=%s" % tuple(
                number(q, digits, result.precision.tolerance) for q in result.quaternion),
            "  axis-angle:  %s%s about %s" % (number(angle, digits, zero_angle), degree,
                                             triple(axis, digits, result.precision.tolerance)),
        ]
    if result.norm is not None:
        lines.append("  norm:        %s%s" % (number(result.norm, digits),
                                              "" if result.is_unit else " (not unit: normalised)"))
    found = quaternion_flags(result, digits)
    lines.append("  flags:       " + (", ".join(found) if found else "none"))
    return "\n".join(lines)


def rotator_summary(result, precision=6, ascii=False):
    """Euler angles stored in degrees, in the library's own order: ``R[pitch,yaw,roll]=(…)``."""
    digits = min(int(precision), 6 if result.dtype == "float32" else 17)
    if not all(value - value == 0.0 for value in result.values):
        bad = next(index for index, value in enumerate(result.values) if value - value != 0.0)
        return "non-finite: %s in %s" % (result.values[bad], result.NAMES[bad])
    return "R[%s]=%s" % (",".join(result.NAMES), triple(result.values, digits, 0.0,
                                                         degree_sign(ascii)))


def planar_summary(result, precision=6, ascii=False):
    """``T=(x, y) R=θ° S=(sx, sy)`` then ``mirrored``, ``shear=h``, ``degenerate``."""
    digits = min(int(precision), result.precision.digits)
    if result.kind == "non-finite":
        for row, values in enumerate(result.matrix):
            for column, value in enumerate(values):
                if value - value != 0.0:
                    return "non-finite: %s at row %d, column %d" % (value, row, column)
    if result.kind == "projective":
        return "projective 2D: bottom row %s, not (0, 0, 1)" % triple(result.matrix[2], digits)
    zero_translation, zero_scale = _parts_tolerances(result, result.translation, result.scale)
    zero_angle = result.precision.tolerance * _DEGREES_PER_RADIAN
    text = "T=%s R=%s S=%s" % (triple(result.translation, digits, zero_translation),
                               number(result.rotation[0], digits, zero_angle)
                               + degree_sign(ascii),
                               triple(result.scale, digits, zero_scale))
    found = planar_flags(result, digits)
    return text + (" " + " ".join(found) if found else "")


def planar_flags(result, digits=6):
    found = []
    if result.mirrored:
        found.append("mirrored")
    if result.shear is not None and result.shear[0]:
        found.append("shear=" + number(result.shear[0], digits))
    if result.kind == "degenerate":
        found.append("degenerate")
    return found


def planar_report(result, precision=6, ascii=False):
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
