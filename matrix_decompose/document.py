"""A reading as a JSON-ready dict: the machine-readable side of the reading protocol.

Every reading (Decomposition, QuaternionReading, PlanarDecomposition,
RotatorReading) answers ``document(precision, ascii)`` with the parts of
``schema/matrix-reading.schema.json`` that the reading itself knows; the
debuggers add the expression and the type (``debugger_common.readout``).

The rules, written once here:

* angles are degrees; matrices are lists of rows acting on column vectors;
* JSON has no NaN: a non-finite number is the string ``"nan"``, ``"inf"`` or
  ``"-inf"`` (``json_number``); ``None`` (null) means the part does not exist;
* ``values`` and ``matrix`` are the stored numbers exactly; the parts are given to the
  data's precision (``formatting.cleaned``): what the summary prints as 0 is 0.0, and
  rounding noise of the precision the numbers were read at is dropped.
"""

from __future__ import annotations

import json
import math

from . import formatting
from .euler import other_angles
from .formatting import json_number
from .kinds import DEGENERATE, NON_FINITE, kind_and_flags, first_bad_element

TYPE_CHECKING = False  # typing for the type checker only: the debuggers never import it for us
if TYPE_CHECKING:
    from typing import Any, Dict

    Document = Dict[str, Any]  # one JSON document (schema/matrix-reading.schema.json)

SCHEMA = "matrix-reading/1"
PART_KEYS = ("kind", "summary", "marker", "values", "matrix", "translation", "rotation",
             "scale", "shear", "flags", "determinant", "residual", "norm", "projection",
             "planar", "bad_element", "notes", "precision")
_PROJECTION_KEYS = ("type", "fovy", "aspect", "left", "right", "bottom", "top", "near", "far",
                    "near_digits", "far_digits", "handedness", "depth", "depth_assumed",
                    "reversed_z", "y_flipped", "infinite_far", "reading",
                    "also_translate_scale", "eye", "forward", "up", "view", "w")


def json_ready(found: Any) -> Any:
    """``found`` (dicts, lists, tuples, numbers; None stays None) as JSON can carry it: every
    float through ``json_number``, tuples as lists."""
    if isinstance(found, dict):
        return {key: json_ready(value) for key, value in found.items()}
    if isinstance(found, (list, tuple)):
        return [json_ready(value) for value in found]
    return json_number(found) if isinstance(found, float) else found


def _blank(result, precision, ascii):
    """The parts every reading has, the others None/empty: filled in by each kind."""
    found = dict.fromkeys(PART_KEYS)
    found.update(kind=result.kind, summary=result.summary(precision, ascii), flags=[], notes=[],
                 values=json_ready(result.values))
    if result.kind == NON_FINITE:
        found["marker"] = {"kind": "non-finite", "text": found["summary"]}
    return found


def _precision(result):
    return {"digits": result.precision.digits, "tolerance": result.precision.tolerance}


def _rotation(order, euler, quaternion, axis_angle, gimbal_lock, noise_of):
    """The rotation object: Euler triple and its order, the other triple, quaternion,
    axis-angle."""
    axis, angle = axis_angle if axis_angle is not None else (None, None)
    other = None if gimbal_lock else other_angles(euler, order)
    return {"order": order, "euler": json_ready(noise_of(euler, "angle")),
            "other_euler": json_ready(other if other is None else noise_of(other, "angle")),
            "quaternion": json_ready(noise_of(quaternion, "unit")),
            "axis": json_ready(None if axis is None else noise_of(axis, "unit")),
            "angle": None if angle is None else json_number(noise_of((angle,), "angle")[0])}


def _cleaner(result, zero_translation, zero_scale):
    """``clean(values, part)``: values to the data's precision, as the summary reads them --
    what it prints as 0 is 0.0, and a number within a few units of roundoff (of the precision
    the numbers were read at) of a shorter decimal is that decimal (2, not 1.9999999730776528
    from float32 data; see formatting.cleaned)."""
    noise = 8.0 * result.precision.roundoff
    zero = {"translation": zero_translation, "scale": zero_scale,
            "angle": math.degrees(result.precision.tolerance),
            "unit": result.precision.tolerance, "shear": 0.0, "plain": 0.0}

    def clean(values, part):
        return None if values is None else formatting.cleaned(values, zero[part], noise)
    return clean


_DEPTH_RANGES = {"gl": [-1.0, 1.0], "d3d": [0.0, 1.0]}


def _projection(params, clean, digits):
    """A projection's parameters: angles and sizes to the data's precision, near and far to
    the digits they carry (``near_digits``, ``far_digits``)."""
    if params is None:
        return None
    found = {key: params[key] for key in _PROJECTION_KEYS if key in params}
    for key, value in found.items():
        if key in ("near", "far") and "near_digits" in params and -math.inf < value < math.inf:
            found[key] = float(formatting.plain(value, min(digits, params[key + "_digits"])))
        elif isinstance(value, float):
            found[key] = json_number(clean((value,), "plain")[0])
        elif key == "view":
            found[key] = json_ready(value)
        elif isinstance(value, (list, tuple)):
            found[key] = json_ready(clean(value, "unit"))
    if "depth" in found:
        found["depth_range"] = _DEPTH_RANGES[found["depth"]]
    return found


def text(found: Document) -> str:
    """One document as it is printed: one line, keys sorted, ASCII, no NaN."""
    return json.dumps(found, sort_keys=True, allow_nan=False)


def standalone_document(result: Any, expression: str, precision: int = 6,
                        ascii: bool = False) -> Document:
    """The document of a reading made outside any debugger (the command line's ``--json``):
    ``expression`` is the numbers as given; the type has no name."""
    found = result.document(precision, ascii)
    found.update(schema=SCHEMA, expression=expression, type={
        "name": None, "kind": "matrix", "layout": result.layout, "scalar": result.dtype,
        "read_as": result.read_as, "shape": list(result.shape), "layout_assumed": False})
    return found


def matrix_document(result: Any, precision: int = 6, ascii: bool = False) -> Document:
    """A Decomposition's parts (the 4x4, 3x4 and 3x3 matrices)."""
    found = _blank(result, precision, ascii)
    zero_translation, zero_scale, _ = formatting.display_tolerances(result)
    clean = _cleaner(result, zero_translation, zero_scale)
    found.update(matrix=json_ready(result.matrix), precision=_precision(result),
                 determinant=json_number(result.determinant),
                 residual=json_number(result.residual),
                 projection=_projection(result.projection, clean, result.precision.digits),
                 notes=list(result.warnings))
    if result.kind != NON_FINITE:
        found["flags"] = kind_and_flags(result)[1]
    if result.kind == DEGENERATE:
        found["flags"].append("degenerate")
    if result.projection is not None and result.projection["type"] == "homogeneous":
        found["flags"].append("homogeneous")
    bad = first_bad_element(result)
    if bad is not None:
        found["bad_element"] = _bad_element(bad[0], bad[3], bad[1], bad[2])
    if result.is_affine:
        found.update(
            translation=None if result.shape == (3, 3) else
            json_ready(clean(result.translation, "translation")),
            scale=json_ready(clean(result.scale, "scale")),
            shear=json_ready(clean(result.shear, "shear")),
            rotation=_rotation(result.order, result.rotation, result.quaternion,
                               result.axis_angle, result.gimbal_lock, clean))
    return found


def quaternion_document(result: Any, precision: int = 6, ascii: bool = False) -> Document:
    """A QuaternionReading's parts (quaternions, TRS structs, dual quaternions)."""
    found = _blank(result, precision, ascii)
    found.update(precision=_precision(result), norm=json_number(result.norm),
                 determinant=json_number(result.determinant))
    bad = result.bad_component
    if bad is not None:
        found["bad_element"] = _bad_element(_first_non_finite(result.values), bad[1],
                                            name=bad[0])
        return found
    if result.mirrored:
        found["flags"].append("mirrored")
    if result.gimbal_lock:
        found["flags"].append("gimbal-lock")
    if result.quaternion is not None and not result.is_unit:
        found["flags"].append("not-unit")
    translation, scale = result.translation, result.scale
    if translation is not None:
        zero_translation, zero_scale = formatting.parts_tolerances(result, translation, scale)
    else:
        zero_translation = zero_scale = 0.0
    clean = _cleaner(result, zero_translation, zero_scale)
    found.update(translation=json_ready(clean(translation, "translation")),
                 scale=json_ready(clean(scale, "scale")))
    if result.quaternion is None:
        return found
    found["matrix"] = json_ready(result.matrix)
    found["rotation"] = _rotation(result.order, result.rotation, result.quaternion,
                                  result.axis_angle, result.gimbal_lock, clean)
    return found


def _first_non_finite(values):
    return next(index for index, value in enumerate(values) if value - value != 0.0)


def _bad_element(index, value, row=None, column=None, name=None):
    """The first non-finite number: its memory index, place and (a component's) name."""
    return {"index": index, "row": row, "column": column, "name": name,
            "value": json_number(value)}


def rotator_document(result: Any, precision: int = 6, ascii: bool = False) -> Document:
    """A RotatorReading's parts: its stored angles, in its own order; no matrix (the library's
    convention for building one is its own)."""
    found = _blank(result, precision, ascii)
    if not all(value - value == 0.0 for value in result.values):
        bad = _first_non_finite(result.values)
        found["kind"] = NON_FINITE
        found["marker"] = {"kind": "non-finite", "text": found["summary"]}
        found["bad_element"] = _bad_element(bad, result.values[bad], name=result.NAMES[bad])
        return found
    found["rotation"] = {"order": ",".join(result.NAMES), "euler": json_ready(result.values),
                         "other_euler": None, "quaternion": None, "axis": None, "angle": None}
    return found


def planar_document(result: Any, precision: int = 6, ascii: bool = False) -> Document:
    """A PlanarDecomposition's parts: ``planar`` holds the 2D reading, ``matrix`` the 3x3
    embedded in the xy plane of a 4x4."""
    found = _blank(result, precision, ascii)
    (a, c, tx), (b, d, ty), (p, q, w) = result.matrix
    found.update(precision=_precision(result),
                 matrix=json_ready([[a, c, 0.0, tx], [b, d, 0.0, ty], [0.0, 0.0, 1.0, 0.0],
                                    [p, q, 0.0, w]]),
                 flags=(["mirrored"] if result.mirrored else []) +
                 (["degenerate"] if result.kind == DEGENERATE else []))
    planar = {"matrix": json_ready(result.matrix), "translation": None, "rotation": None,
              "scale": None, "shear": None}
    if result.kind == NON_FINITE:
        bad = _first_non_finite(result.values)
        found["bad_element"] = _bad_element(bad, result.values[bad])
    if result.is_affine:
        found["determinant"] = json_number(result.determinant)
        zero_translation, zero_scale = formatting.parts_tolerances(
            result, result.translation, result.scale)
        clean = _cleaner(result, zero_translation, zero_scale)
        if result.shear[0]:
            found["flags"].append("sheared")
        planar.update(translation=json_ready(clean(result.translation, "translation")),
                      rotation=json_number(clean(result.rotation, "angle")[0]),
                      scale=json_ready(clean(result.scale, "scale")),
                      shear=json_number(result.shear[0]))
    found["planar"] = planar
    return found
